# sim/driver: the weave and the pure-pursuit driver.
rowsim_room_test(driver rowsim_driver_tests weave_test.cpp driver_test.cpp
  LIBS rowsim_driver)
