# sim/world: the Bullet world, the rig's props, the tyres' footprints and
# the implement on its slider; the implement's URDF is read from the source tree.
rowsim_room_test(world rowsim_world_tests physics_world_test.cpp ray_queue_test.cpp rig_models_test.cpp
  implement_test.cpp tyre_footprint_test.cpp
  LIBS rowsim_world)
target_compile_definitions(rowsim_world_tests PRIVATE ROWSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
