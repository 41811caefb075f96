# rowsim_drawing: what drawing adds to a run's folder while it runs (video
# and stills), the drawing room's one target for the command line.
add_library(rowsim_drawing video_recorder.cpp)
target_link_libraries(rowsim_drawing PUBLIC
  rowsim_render_scene rowsim_render_image rowsim_render_video rowsim_run)
