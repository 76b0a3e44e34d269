# scripts/check-layering catches forbidden includes, cycles and unresolved includes (on fake trees;
# the real tree is checked by .ci/run).
add_test(NAME layering.check_catches_violations
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_layering.sh
                 ${PROJECT_SOURCE_DIR}/scripts/check-layering)
set_tests_properties(layering.check_catches_violations PROPERTIES LABELS "unit;layering" TIMEOUT 60)
