# Tests of render/drawing: gl, image and video (CTest label "unit"),
# and the render_benchmark program (not a test: run it by hand).
include(GoogleTest)

add_executable(render_gl_test
  camera_matrices_test.cpp
  colour_test.cpp
  grid_mesh_test.cpp
  offscreen_renderer_test.cpp
  primitive_meshes_test.cpp
)
target_link_libraries(render_gl_test PRIVATE rowsim_render_gl rowsim_render_image GTest::gtest_main)
gtest_discover_tests(render_gl_test PROPERTIES LABELS unit)

add_executable(render_image_test png_io_test.cpp)
target_link_libraries(render_image_test PRIVATE rowsim_render_image GTest::gtest_main)
gtest_discover_tests(render_image_test PROPERTIES LABELS unit)

add_executable(render_video_test video_settings_test.cpp video_encoder_test.cpp)
target_link_libraries(render_video_test PRIVATE rowsim_render_video rowsim_process GTest::gtest_main)
gtest_discover_tests(render_video_test PROPERTIES LABELS unit)

add_executable(render_benchmark render_benchmark.cpp)
target_link_libraries(render_benchmark PRIVATE
  rowsim_render_gl rowsim_render_image rowsim_render_video benchmark::benchmark)
