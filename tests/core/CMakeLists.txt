# sim/core: what rowsim asks of the operating system (label unit).
include(GoogleTest)

add_executable(core_test forked_call_test.cpp executable_search_test.cpp
  background_worker_test.cpp malloc_tunables_test.cpp)
target_link_libraries(core_test PRIVATE rowsim_os rowsim_process GTest::gtest_main)
gtest_discover_tests(core_test TEST_PREFIX core. PROPERTIES LABELS unit TIMEOUT 60)

# Reading what a user hands rowsim: CSV tables.
rowsim_room_test(core rowsim_input_tests csv_table_test.cpp LIBS rowsim_input)
