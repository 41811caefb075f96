# rowsim_world: the Bullet world (and the thread its laser rays may be cast
# on), the tractor, the implement and the rig's props. The terrain grid, the
# meshes and the URDF structs it is built from appear in its public headers.
add_library(rowsim_world physics_world.cpp ray_queue.cpp tractor.cpp tyre_footprint.cpp
  implement.cpp rig_models.cpp)
target_link_libraries(rowsim_world PUBLIC
  rowsim_core rowsim_field rowsim_geometry rowsim_model PkgConfig::BULLET Eigen3::Eigen
  Threads::Threads)
