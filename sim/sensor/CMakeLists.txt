# rowsim_sensor: the polygon mirror and the laser scanner. It asks for its
# rays through a callback answering sim/core's RayAnswer, so it knows
# nothing of the world that casts them.
add_library(rowsim_sensor polygon_mirror.cpp laser_scanner.cpp laser_reach.cpp)
target_link_libraries(rowsim_sensor PUBLIC rowsim_core Eigen3::Eigen)
