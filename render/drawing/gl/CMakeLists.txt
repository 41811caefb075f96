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
  osmesa_library.cpp
  overlay_vertices.cpp
  primitive_meshes.cpp
  shader_program.cpp
  shader_sources.cpp
)
target_include_directories(rowsim_render_gl PUBLIC ${PROJECT_SOURCE_DIR})
# OSMesa's headers only: the library is opened with dlopen when the first
# context is made (osmesa_library.cpp), so a command that draws nothing
# never loads it and its LLVM. Its soname is read from the library itself.
list(GET OSMESA_LINK_LIBRARIES 0 rowsim_osmesa_library)
file(REAL_PATH "${rowsim_osmesa_library}" rowsim_osmesa_file)
get_filename_component(rowsim_osmesa_file "${rowsim_osmesa_file}" NAME)
if(NOT rowsim_osmesa_file MATCHES "^(lib[^.]+\\.so\\.[0-9]+)")
  message(FATAL_ERROR "cannot read OSMesa's soname from ${rowsim_osmesa_library}")
endif()
target_compile_definitions(rowsim_render_gl PRIVATE
  ROWSIM_OSMESA_SONAME="${CMAKE_MATCH_1}")
target_include_directories(rowsim_render_gl PUBLIC ${OSMESA_INCLUDE_DIRS})
target_link_libraries(rowsim_render_gl
  PUBLIC Eigen3::Eigen
  PRIVATE ${CMAKE_DL_LIBS}
)
