# sim/process: child processes and the PATH search (label unit).
include(GoogleTest)

add_executable(process_test executable_search_test.cpp)
target_link_libraries(process_test PRIVATE rowsim_process GTest::gtest_main)
gtest_discover_tests(process_test TEST_PREFIX process. PROPERTIES LABELS unit TIMEOUT 60)
