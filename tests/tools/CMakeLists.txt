# The tools run on every shipped config (smoke), and bad input gives exit status 2, a one-line
# error naming the key, and no output files.
file(GLOB _configs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/configs/*.yaml)
foreach(cfg IN LISTS _configs)
  get_filename_component(name ${cfg} NAME_WE)
  add_test(NAME tools.smoke.vawt-modal.${name}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/smoke_modal.sh $<TARGET_FILE:vawt-modal> ${cfg}
                   ${CMAKE_CURRENT_BINARY_DIR}/out/${name})
  set_tests_properties(tools.smoke.vawt-modal.${name} PROPERTIES LABELS "smoke;tools" TIMEOUT 300)
endforeach()

add_test(NAME tools.errors.vawt-modal
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bad_inputs_modal.sh $<TARGET_FILE:vawt-modal>
                 ${PROJECT_SOURCE_DIR}/configs/sandia-17m.yaml ${CMAKE_CURRENT_BINARY_DIR}/bad)
set_tests_properties(tools.errors.vawt-modal PROPERTIES LABELS "unit;tools" TIMEOUT 300)
