# Unit tests of the simulator's parts (sim/): one test file per source part,
# one executable per library under test. Every test checks behaviour against
# a hand calculation or an independent model written in the test.
include(GoogleTest)

# rowsim_sim_test(<executable> <sources...> LIBS <targets...>): the test
# executable, its tests registered as sim.<Suite>.<Test> with the label `unit`.
function(rowsim_sim_test executable)
  cmake_parse_arguments(arg "" "" "LIBS" ${ARGN})
  add_executable(${executable} ${arg_UNPARSED_ARGUMENTS})
  target_link_libraries(${executable} PRIVATE ${arg_LIBS} GTest::gmock GTest::gtest_main)
  # The machine running the build may be busy: listing the tests can be slow.
  gtest_discover_tests(${executable} TEST_PREFIX "sim." PROPERTIES LABELS unit
                       DISCOVERY_TIMEOUT 60)
endfunction()

# The simulator's parts: sensor, hydraulics, driver, stations, controller
# plugin, Bullet world and implement.
rowsim_sim_test(rowsim_sim_tests
  polygon_mirror_test.cpp
  laser_scanner_test.cpp
  valve_test.cpp
  part_params_test.cpp
  weave_test.cpp
  driver_test.cpp
  station_sampler_test.cpp
  controller_plugin_test.cpp
  physics_world_test.cpp
  rig_models_test.cpp
  implement_test.cpp
  LIBS rowsim_sim rowsim_field rowsim_metrics rowsim_model)
# The plugin is loaded by path; the URDF is read from the source tree.
target_compile_definitions(rowsim_sim_tests PRIVATE
  ROWGUIDE_PLUGIN_PATH="$<TARGET_FILE:rowguide_shared>"
  ROWSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(rowsim_sim_tests rowguide_shared)

# Scenario files and CSV tables.
rowsim_sim_test(rowsim_scenario_tests
  scenario_test.cpp
  csv_table_test.cpp
  LIBS rowsim_scenario)

# The command-line tool's parts; the shipped scenarios are read from the source tree.
rowsim_sim_test(rowsim_app_tests
  output_folder_test.cpp
  sweep_file_test.cpp
  thesis_references_test.cpp
  LIBS rowsim_app)
target_compile_definitions(rowsim_app_tests PRIVATE ROWSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
