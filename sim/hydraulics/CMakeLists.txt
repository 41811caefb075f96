# rowsim_hydraulics: the valve and cylinder (dead time, spool lag, linear
# region, flow and force limits). Standard library only.
add_library(rowsim_hydraulics valve.cpp)
target_link_libraries(rowsim_hydraulics PUBLIC rowsim_core)
