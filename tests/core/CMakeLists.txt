# sim/core: what rowsim asks of the operating system (label unit).
include(GoogleTest)

add_executable(core_test forked_call_test.cpp executable_search_test.cpp)
target_link_libraries(core_test PRIVATE rowsim_os rowsim_process GTest::gtest_main)
gtest_discover_tests(core_test TEST_PREFIX core. PROPERTIES LABELS unit TIMEOUT 60)
