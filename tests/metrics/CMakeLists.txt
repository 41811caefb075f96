# Unit tests of rowsim_metrics on synthetic signals with known answers.
include(GoogleTest)
add_executable(rowsim_metrics_tests
  bode_test.cpp
  dwell_test.cpp
  frequency_response_test.cpp
  line_fit_test.cpp
  series_test.cpp
  sine_fit_test.cpp
  step_response_test.cpp
  spatial_psd_test.cpp
)
target_link_libraries(rowsim_metrics_tests PRIVATE rowsim_metrics GTest::gtest_main)
# The prefix keeps these names apart from other folders' tests in CTest.
gtest_discover_tests(rowsim_metrics_tests TEST_PREFIX "metrics." PROPERTIES LABELS unit)
