# rowsim_model: robot models (URDF) read into plain structs the simulator
# and the renderer use. urdfdom stays private: the public header has Eigen
# and the standard library only.
add_library(rowsim_model
  robot_description.cpp
  load_robot_description.cpp
  urdf_conversion.cpp
  mesh_path.cpp
  console_log_capture.cpp)
target_link_libraries(rowsim_model
  PUBLIC rowsim_core Eigen3::Eigen
  PRIVATE urdfdom::urdfdom_model rowsim_geometry)
