# rowsim_geometry: the triangle mesh type, its operations, mesh-file loading,
# the cache of mesh imports and measures of point sets.
add_library(rowsim_geometry
  triangle_mesh.cpp
  load_triangle_mesh.cpp
  mesh_cache.cpp
  point_set.cpp
)
target_link_libraries(rowsim_geometry
  PUBLIC rowsim_core rowsim_os Eigen3::Eigen
  PRIVATE assimp::assimp
)
