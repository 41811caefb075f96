# Closed-loop scenario tests (label `scenario`): the shipped scenarios run
# through the real command line and must meet their `expect` blocks (exit 0).
set(scenario_out ${CMAKE_CURRENT_BINARY_DIR}/out)
foreach(name line_marker_0.5 line_marker_1.0 line_marker_1.5 soybean_0.5 soybean_1.0 soybean_1.5)
  add_test(NAME scenario.field.${name}
           COMMAND rowsim run ${PROJECT_SOURCE_DIR}/scenarios/field/${name}.yaml
                   --out ${scenario_out}/${name} --quiet)
  set_tests_properties(scenario.field.${name} PROPERTIES LABELS scenario)
endforeach()
foreach(name step_60mm step_100mm step_140mm)
  add_test(NAME scenario.indoor.${name}
           COMMAND rowsim run ${PROJECT_SOURCE_DIR}/scenarios/indoor/${name}.yaml
                   --out ${scenario_out}/${name} --quiet)
  set_tests_properties(scenario.indoor.${name} PROPERTIES LABELS scenario)
endforeach()

# Whole runs compared: determinism, rendering changes nothing, sweeps are
# independent of the worker count, bad input is refused cleanly.
add_executable(scenario_cli_test cli_test.cpp run_helpers.cpp)
target_link_libraries(scenario_cli_test PRIVATE rowsim_core GTest::gtest_main
                                                 nlohmann_json::nlohmann_json)
target_compile_definitions(scenario_cli_test PRIVATE
  ROWSIM_EXE="$<TARGET_FILE:rowsim>"
  ROWSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SCENARIO_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
  SCENARIO_OUT_DIR="${scenario_out}"
  ROWGUIDE_SHARED="$<TARGET_FILE:rowguide_shared>")
add_dependencies(scenario_cli_test rowguide_shared)
add_dependencies(scenario_cli_test rowsim)
include(GoogleTest)
gtest_discover_tests(scenario_cli_test TEST_PREFIX scenario.cli. PROPERTIES LABELS scenario)

# Strict input: every bad scenario, sweep, model or track is exit 2 at once.
add_executable(scenario_strict_input_test strict_input_test.cpp run_helpers.cpp)
target_link_libraries(scenario_strict_input_test PRIVATE GTest::gtest_main
                                                         nlohmann_json::nlohmann_json)
target_compile_definitions(scenario_strict_input_test PRIVATE
  ROWSIM_EXE="$<TARGET_FILE:rowsim>"
  ROWSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SCENARIO_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
  SCENARIO_OUT_DIR="${scenario_out}")
add_dependencies(scenario_strict_input_test rowsim)
gtest_discover_tests(scenario_strict_input_test TEST_PREFIX scenario.strict.
                     PROPERTIES LABELS scenario)

# Nothing the user made is ever deleted; interrupted and failed runs leave
# nothing that looks complete; a misbehaving plugin cannot fake a result.
add_executable(scenario_safety_test output_safety_test.cpp run_helpers.cpp)
target_link_libraries(scenario_safety_test PRIVATE GTest::gtest_main nlohmann_json::nlohmann_json)
target_compile_definitions(scenario_safety_test PRIVATE
  ROWSIM_EXE="$<TARGET_FILE:rowsim>"
  ROWSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SCENARIO_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
  SCENARIO_OUT_DIR="${scenario_out}"
  FAULT_PLUGIN_NAN="${ROWSIM_FAULT_PLUGIN_DIR}/libfault_plugin_nan.so"
  FAULT_PLUGIN_EXIT="${ROWSIM_FAULT_PLUGIN_DIR}/libfault_plugin_exit.so"
  FAULT_PLUGIN_CRASH="${ROWSIM_FAULT_PLUGIN_DIR}/libfault_plugin_segfault.so"
  FAULT_PLUGIN_QUICK_EXIT="${ROWSIM_FAULT_PLUGIN_DIR}/libfault_plugin_quick_exit.so"
  FAULT_PLUGIN_CREATE_EXIT="${ROWSIM_FAULT_PLUGIN_DIR}/libfault_plugin_create_exit.so"
  FAULT_PLUGIN_DESTROY_CRASH="${ROWSIM_FAULT_PLUGIN_DIR}/libfault_plugin_destroy_crash.so")
add_dependencies(scenario_safety_test rowsim ${ROWSIM_FAULT_PLUGINS})
gtest_discover_tests(scenario_safety_test TEST_PREFIX scenario.safety.
                     PROPERTIES LABELS scenario TIMEOUT 120)

# The generated reference docs (docs/scenarios.md, docs/metrics.md) equal
# what `rowsim keys` and `rowsim metrics` print.
add_executable(scenario_generated_docs_test generated_docs_test.cpp run_helpers.cpp)
target_link_libraries(scenario_generated_docs_test PRIVATE GTest::gtest_main
                                                           nlohmann_json::nlohmann_json)
target_compile_definitions(scenario_generated_docs_test PRIVATE
  ROWSIM_EXE="$<TARGET_FILE:rowsim>"
  ROWSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SCENARIO_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
  SCENARIO_OUT_DIR="${scenario_out}")
add_dependencies(scenario_generated_docs_test rowsim)
gtest_discover_tests(scenario_generated_docs_test TEST_PREFIX scenario.cli.docs.
                     PROPERTIES LABELS scenario)

# sim/scenario itself (label unit): the built-in default, strict loading,
# `--set` overrides, the key table.
rowsim_room_test(scenario rowsim_scenario_tests scenario_test.cpp LIBS rowsim_scenario rowsim_input)
