# Unit tests of render/reports: rowsim_render_plot and rowsim_render_report. The drawing
# tests skip themselves where gnuplot is not installed.
include(GoogleTest)
add_executable(rowsim_plot_tests
  decimation_test.cpp
  figure_writer_test.cpp
  gnuplot_script_test.cpp
  thesis_figures_test.cpp
)
target_link_libraries(rowsim_plot_tests PRIVATE rowsim_render_plot GTest::gtest_main)
# The prefixes keep these names apart from other folders' tests in CTest.
gtest_discover_tests(rowsim_plot_tests TEST_PREFIX "plot." PROPERTIES LABELS unit)

add_executable(rowsim_report_tests report_test.cpp)
target_link_libraries(rowsim_report_tests PRIVATE rowsim_render_report GTest::gtest_main)
gtest_discover_tests(rowsim_report_tests TEST_PREFIX "report." PROPERTIES LABELS unit)
