# rowsim_reports: a finished run's plots and report.html, the reports room's
# one target for the command line.
add_library(rowsim_reports run_report.cpp)
target_link_libraries(rowsim_reports PUBLIC
  rowsim_render_plot rowsim_render_report rowsim_run rowsim_metrics nlohmann_json::nlohmann_json)
