# Soak test (label `soak`, left out of the default CI run with -LE soak): the
# longest field run the key ranges allow, through the real command line, with
# memory and cost per metre compared between its first and last fifth.
add_executable(soak_test soak_test.cpp)
target_link_libraries(soak_test PRIVATE GTest::gtest_main util)
target_compile_definitions(soak_test PRIVATE ROWSIM_EXE="$<TARGET_FILE:rowsim>")
add_dependencies(soak_test rowsim)
include(GoogleTest)
gtest_discover_tests(soak_test TEST_PREFIX soak. PROPERTIES LABELS soak TIMEOUT 1800)
