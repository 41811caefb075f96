# Co-simulation across processes (docs/cosim-protocol.md): the wire codec,
# shell words, child processes, TCP and rowguide-host (label unit), and whole
# runs through isolate:, exec: and connect:, their faults and the byte
# identity with in-process (label scenario). Every test is bounded in time;
# nothing listens anywhere but 127.0.0.1.
include(GoogleTest)

add_executable(cosim_unit_tests
  protocol_test.cpp
  shell_words_test.cpp
  child_process_test.cpp
  tcp_connection_test.cpp
  host_test.cpp
  c_client_test.cpp)
target_link_libraries(cosim_unit_tests PRIVATE
  rowsim_process rowguide::rowguide_cosim rowguide::rowguide GTest::gtest_main)
target_compile_definitions(cosim_unit_tests PRIVATE
  ROWGUIDE_HOST="$<TARGET_FILE:rowguide-host>"
  ROWGUIDE_C_CLIENT="$<TARGET_FILE:rowguide-c-client>"
  COSIM_NOT_A_PLUGIN="libm.so.6")
add_dependencies(cosim_unit_tests rowguide-host rowguide-c-client)
gtest_discover_tests(cosim_unit_tests TEST_PREFIX cosim. DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS unit TIMEOUT 60)

set(cosim_out ${CMAKE_CURRENT_BINARY_DIR}/out)
add_executable(cosim_run_tests
  fault_test.cpp
  transport_test.cpp
  identity_test.cpp
  ${PROJECT_SOURCE_DIR}/tests/scenario/run_helpers.cpp)
target_link_libraries(cosim_run_tests PRIVATE rowsim_process GTest::gtest_main
                                              nlohmann_json::nlohmann_json)
target_compile_definitions(cosim_run_tests PRIVATE
  ROWSIM_EXE="$<TARGET_FILE:rowsim>"
  ROWSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SCENARIO_OUT_DIR="${cosim_out}"
  COSIM_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
  FAULT_PLUGIN_DIR="${ROWSIM_FAULT_PLUGIN_DIR}"
  ROWGUIDE_SHARED="$<TARGET_FILE:rowguide_shared>"
  ROWGUIDE_C_CLIENT="$<TARGET_FILE:rowguide-c-client>")
add_dependencies(cosim_run_tests rowsim rowguide-host rowguide_shared rowguide-c-client
                 ${ROWSIM_FAULT_PLUGINS})
gtest_discover_tests(cosim_run_tests TEST_PREFIX cosim. DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS scenario TIMEOUT 180)
