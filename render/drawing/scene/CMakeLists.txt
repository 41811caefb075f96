# rowsim_render_scene: the simulation's state as a renderable scene.
add_library(rowsim_render_scene camera_presets.cpp scene_renderer.cpp)
target_link_libraries(rowsim_render_scene PUBLIC rowsim_render_gl rowsim_run rowsim_model rowsim_geometry)
