# rowsim_geometry: the triangle mesh type, its operations and mesh-file loading.
add_library(rowsim_geometry
  triangle_mesh.cpp
  load_triangle_mesh.cpp
)
target_link_libraries(rowsim_geometry
  PUBLIC rowsim_core rowsim_os Eigen3::Eigen
  PRIVATE assimp::assimp
)
