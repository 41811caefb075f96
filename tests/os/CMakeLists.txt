# sim/os: what rowsim asks of the operating system (label unit).
include(GoogleTest)

add_executable(os_test forked_call_test.cpp background_worker_test.cpp malloc_tunables_test.cpp)
target_link_libraries(os_test PRIVATE rowsim_os GTest::gtest_main)
gtest_discover_tests(os_test TEST_PREFIX os. PROPERTIES LABELS unit TIMEOUT 60)
