# rowsim_driver: the human driver (weave, pure pursuit, throttle). Standard
# library only.
add_library(rowsim_driver weave.cpp driver.cpp throttle.cpp)
target_link_libraries(rowsim_driver PUBLIC rowsim_core)
