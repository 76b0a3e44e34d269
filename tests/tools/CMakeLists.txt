# The tools run on every shipped config (smoke): vawt-modal on those with a section, vawt-transient
# --rigid on those with an aero section, vawt-optimize (then vawt-modal on its best design) on
# those with an optimize section. Bad input gives exit status 2, a one-line error naming
# the key, and no output files.
# Timeouts are hang guards. The sanitized tools run 3-10x slower (the optimize smoke run took 261 s
# under ASan on 2 cores on 2026-12-21, against 41 s in Release), so there they get 3x longer.
if(VAWT_ENABLE_SANITIZERS)
  set(_t300 900)
else()
  set(_t300 300)
endif()
file(GLOB _configs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/configs/*.yaml)
foreach(cfg IN LISTS _configs)
  get_filename_component(name ${cfg} NAME_WE)
  file(STRINGS ${cfg} _has_section REGEX "^section:")
  file(STRINGS ${cfg} _has_aero REGEX "^aero:")
  file(STRINGS ${cfg} _has_optimize REGEX "^optimize:")
  if(_has_section)
    add_test(NAME tools.smoke.vawt-modal.${name}
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/smoke_modal.sh $<TARGET_FILE:vawt-modal> ${cfg}
                     ${CMAKE_CURRENT_BINARY_DIR}/out/modal-${name})
    set_tests_properties(tools.smoke.vawt-modal.${name} PROPERTIES LABELS "smoke;tools" TIMEOUT ${_t300})
  endif()
  if(_has_aero)
    add_test(NAME tools.smoke.vawt-transient.${name}
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/smoke_transient.sh
                     $<TARGET_FILE:vawt-transient> ${cfg}
                     ${CMAKE_CURRENT_BINARY_DIR}/out/transient-${name})
    set_tests_properties(tools.smoke.vawt-transient.${name} PROPERTIES LABELS "smoke;tools"
                         TIMEOUT ${_t300})
  endif()
  if(_has_optimize)
    add_test(NAME tools.smoke.vawt-optimize.${name}
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/smoke_optimize.sh $<TARGET_FILE:vawt-optimize>
                     $<TARGET_FILE:vawt-modal> ${cfg} ${CMAKE_CURRENT_BINARY_DIR}/out/optimize-${name})
    set_tests_properties(tools.smoke.vawt-optimize.${name} PROPERTIES LABELS "smoke;tools"
                         TIMEOUT ${_t300})
  endif()
endforeach()

add_test(NAME tools.errors.vawt-modal
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bad_inputs_modal.sh $<TARGET_FILE:vawt-modal>
                 ${PROJECT_SOURCE_DIR}/configs/sandia-17m.yaml ${CMAKE_CURRENT_BINARY_DIR}/bad)
set_tests_properties(tools.errors.vawt-modal PROPERTIES LABELS "unit;tools" TIMEOUT ${_t300})
add_test(NAME tools.continuation.vawt-modal
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/continuation_modal.sh $<TARGET_FILE:vawt-modal>
                 ${PROJECT_SOURCE_DIR}/configs/sandia-17m.yaml
                 ${CMAKE_CURRENT_BINARY_DIR}/out/continuation)
set_tests_properties(tools.continuation.vawt-modal PROPERTIES LABELS "verification;tools"
                     TIMEOUT ${_t300})
add_test(NAME tools.errors.vawt-transient
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bad_inputs_transient.sh
                 $<TARGET_FILE:vawt-transient> ${PROJECT_SOURCE_DIR}/configs/sandia-17m.yaml
                 ${CMAKE_CURRENT_BINARY_DIR}/bad-transient)
set_tests_properties(tools.errors.vawt-transient PROPERTIES LABELS "unit;tools" TIMEOUT ${_t300})
add_test(NAME tools.errors.vawt-optimize
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bad_inputs_optimize.sh $<TARGET_FILE:vawt-optimize>
                 ${PROJECT_SOURCE_DIR}/configs/optimize-17m.yaml
                 ${CMAKE_CURRENT_BINARY_DIR}/bad-optimize)
set_tests_properties(tools.errors.vawt-optimize PROPERTIES LABELS "unit;tools" TIMEOUT ${_t300})

# The output regression tier: every shipped config at reduced size against the reference outputs
# in tests/regression/reference (numbers to a relative 1e-9; scripts/regression --exact for bytes).
# Under the sanitizers (RelWithDebInfo: -O2, other inlining) the numbers round differently and
# the free wake amplifies it: on 2026-12-21 four of 198 files differed, by 1.3e-9 (a stress), 1.3e-7
# (a performance row) and 1.2e-3 (a wake's interaction count, where a filament fell on the other
# side of the near/far test). The tier there checks that every tool path runs clean and writes the
# same files with numbers to 1e-2; the Release build checks them to 1e-9.
if(VAWT_ENABLE_SANITIZERS)
  set(_regression_rtol 1e-2)
else()
  set(_regression_rtol 1e-9)
endif()
add_test(NAME tools.regression.outputs
         COMMAND ${PROJECT_SOURCE_DIR}/scripts/regression --build ${PROJECT_BINARY_DIR} --rtol
                 ${_regression_rtol})
set_tests_properties(tools.regression.outputs PROPERTIES LABELS "regression;tools" TIMEOUT 600)

add_test(NAME tools.modal_ignores_missing_airfoil
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/modal_ignores_aero.sh $<TARGET_FILE:vawt-modal>
                 ${PROJECT_SOURCE_DIR}/configs/sandia-17m.yaml
                 ${CMAKE_CURRENT_BINARY_DIR}/modal-missing-airfoil)
set_tests_properties(tools.modal_ignores_missing_airfoil PROPERTIES LABELS "unit;tools" TIMEOUT 120)

# vawt-cases: a case list gathered equals the in-process sweep (local, GNU parallel, resumed).
add_test(NAME tools.cases.sweep
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cases_sweep.sh $<TARGET_FILE:vawt-cases>
                 $<TARGET_FILE:vawt-transient> ${PROJECT_SOURCE_DIR}/configs/sandia-17m.yaml
                 ${CMAKE_CURRENT_BINARY_DIR}/cases)
set_tests_properties(tools.cases.sweep PROPERTIES LABELS "verification;tools" TIMEOUT ${_t300})
add_test(NAME tools.fatigue.transient
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/fatigue_transient.sh $<TARGET_FILE:vawt-transient>
                 $<TARGET_FILE:vawt-cases> ${PROJECT_SOURCE_DIR}/configs/sandia-17m.yaml
                 ${CMAKE_CURRENT_BINARY_DIR}/fatigue)
set_tests_properties(tools.fatigue.transient PROPERTIES LABELS "verification;tools" TIMEOUT ${_t300})
# A private single-node Slurm on localhost (needs root, munge and slurm-wlm: scripts/setup
# --slurm; skipped, and passing, without them).
add_test(NAME tools.cases.slurm
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/slurm_localhost.sh $<TARGET_FILE:vawt-cases>
                 $<TARGET_FILE:vawt-transient> ${PROJECT_SOURCE_DIR}/configs/sandia-17m.yaml
                 ${CMAKE_CURRENT_BINARY_DIR}/slurm)
set_tests_properties(tools.cases.slurm PROPERTIES LABELS "verification;tools;slurm" TIMEOUT ${_t300}
                     RUN_SERIAL TRUE)
add_test(NAME tools.optimize.verify_top
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/verify_top.sh $<TARGET_FILE:vawt-optimize>
                 ${PROJECT_SOURCE_DIR}/configs/optimize-17m.yaml
                 ${CMAKE_CURRENT_BINARY_DIR}/verify-top)
set_tests_properties(tools.optimize.verify_top PROPERTIES LABELS "verification;tools" TIMEOUT ${_t300})
# README's commands run as written after scripts/quickstart (reduced size by appended options).
add_test(NAME tools.readme_commands
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/readme_commands.sh ${PROJECT_SOURCE_DIR}
                 ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/readme)
set_tests_properties(tools.readme_commands PROPERTIES LABELS "smoke;tools" TIMEOUT ${_t300})

add_test(NAME tools.errors.vawt-transient.shear
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bad_inputs_shear.sh $<TARGET_FILE:vawt-transient>
                 ${PROJECT_SOURCE_DIR}/configs/vdart3.yaml ${CMAKE_CURRENT_BINARY_DIR}/bad-shear)
set_tests_properties(tools.errors.vawt-transient.shear PROPERTIES LABELS "unit;tools" TIMEOUT 120)

# The labels reach every discovered test whole (kind, module, extra such as slow).
add_test(NAME tools.labels
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/labels.sh ${CMAKE_CTEST_COMMAND} ${PROJECT_BINARY_DIR})
set_tests_properties(tools.labels PROPERTIES LABELS "unit;tools" TIMEOUT 120)

# The Sandia 34-m whole rotor: its config's mesh within 0.1 % of the next refinement for the first
# 10 frequencies at 0 and 34 rpm (issue 15; scripts/convergence-34m, a few seconds).
add_test(NAME tools.convergence.sandia-34m
         COMMAND ${PROJECT_SOURCE_DIR}/scripts/convergence-34m ${PROJECT_BINARY_DIR})
set_tests_properties(tools.convergence.sandia-34m PROPERTIES LABELS "verification;tools"
                     TIMEOUT ${_t300})

# scripts/validation-power (issue 10, README "Validation against measured power") at a tiny size:
# its table against the runs' power curves, the interpolation at measured points, the
# differences and a bad MEASURED file (exit 2).
add_test(NAME tools.validation_power
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/validation_power.sh ${PROJECT_SOURCE_DIR}
                 $<TARGET_FILE:vawt-transient> ${CMAKE_CURRENT_BINARY_DIR}/validation-power)
set_tests_properties(tools.validation_power PROPERTIES LABELS "smoke;tools" TIMEOUT 120)
