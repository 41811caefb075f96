# sim/sensor: the polygon mirror and the laser scanner, with the scenario's
# defaults.
rowsim_room_test(sensor rowsim_sensor_tests polygon_mirror_test.cpp laser_scanner_test.cpp
  laser_reach_test.cpp
  LIBS rowsim_sensor rowsim_part_params)
