# rowsim_render_outputs: what rendering adds to a run's folder.
add_library(rowsim_render_outputs video_recorder.cpp run_report.cpp)
target_link_libraries(rowsim_render_outputs PUBLIC
  rowsim_render_scene rowsim_render_image rowsim_render_video rowsim_render_plot rowsim_render_report
  rowsim_sim nlohmann_json::nlohmann_json)
