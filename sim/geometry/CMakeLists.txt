# rowsim_geometry: the triangle mesh type, its operations, mesh-file loading
# and the cache of mesh imports.
add_library(rowsim_geometry
  triangle_mesh.cpp
  load_triangle_mesh.cpp
  mesh_cache.cpp
)
target_link_libraries(rowsim_geometry
  PUBLIC rowsim_core rowsim_os Eigen3::Eigen
  PRIVATE assimp::assimp
)
