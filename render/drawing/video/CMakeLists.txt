# rowsim_render_video: H.264 videos of rendered frames, through the ffmpeg
# executable (a rowsim::ChildProcess; no libav* linking).
add_library(rowsim_render_video
  video_encoder.cpp
  video_settings.cpp
)
target_include_directories(rowsim_render_video PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(rowsim_render_video PRIVATE rowsim_process)
