# rowsim_render_gl: headless OpenGL rendering with OSMesa (llvmpipe), mesh
# building helpers and camera maths. Knows nothing of tractors or fields.
add_library(rowsim_render_gl
  camera_matrices.cpp
  colour.cpp
  gpu_mesh.cpp
  grid_mesh.cpp
  mesh_data.cpp
  offscreen_framebuffer.cpp
  offscreen_renderer.cpp
  osmesa_context.cpp
  overlay_vertices.cpp
  primitive_meshes.cpp
  shader_program.cpp
  shader_sources.cpp
)
target_include_directories(rowsim_render_gl PUBLIC ${PROJECT_SOURCE_DIR})
# OSMesa only, never libGL: with libGL linked first every gl call goes to a
# library that has no current context (a black image).
target_link_libraries(rowsim_render_gl
  PUBLIC Eigen3::Eigen
  PRIVATE PkgConfig::OSMESA
)
