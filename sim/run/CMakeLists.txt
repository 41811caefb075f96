# sim/run: the simulation loop and what it hands out.

# The scenario's values turned into the parts' parameters: a target of its
# own, so that the parts' tests take their defaults from the scenario
# without linking the loop.
add_library(rowsim_part_params part_params.cpp)
target_link_libraries(rowsim_part_params
  PUBLIC rowsim_core rowsim_scenario rowsim_hydraulics rowsim_sensor rowsim_world
  PRIVATE rowsim_input)

# rowsim_run: the loop, the field and rig stages, records, stations, metrics
# and output files: the one room that puts the others together.
add_library(rowsim_run
  field_scene.cpp
  field_scenery.cpp
  field_specs.cpp
  field_stage.cpp
  rig_stage.cpp
  simulation.cpp
  metrics.cpp
  lateral_spectra.cpp
  station_sampler.cpp
  outputs.cpp
)
target_link_libraries(rowsim_run
  PUBLIC rowsim_core rowsim_scenario rowsim_part_params rowsim_hydraulics rowsim_sensor
         rowsim_driver rowsim_world rowsim_controller_link rowsim_field rowsim_geometry rowsim_model
         PkgConfig::BULLET Eigen3::Eigen nlohmann_json::nlohmann_json rowsim_metrics
  PRIVATE rowsim_input rowsim_fault_report rowsim_os)
