# sim/run: its parts (the scenario's values as part parameters, stations)
# and short in-process runs holding the loop to its contracts (each a few
# seconds: label unit); the scenarios are read from the source tree.
rowsim_room_test(run rowsim_run_tests part_params_test.cpp station_sampler_test.cpp
  valve_dead_time_test.cpp station_spacing_test.cpp rig_step_metrics_test.cpp
  field_tiles_run_test.cpp tyre_jitter_test.cpp surveyed_line_test.cpp
  surveyed_plants_test.cpp third_party_tractor_test.cpp measured_terrain_test.cpp
  station_detection_test.cpp crop_model_test.cpp plant_admission_test.cpp
  ray_thread_run_test.cpp outputs_test.cpp
  LIBS rowsim_run rowsim_metrics GDAL::GDAL)
target_compile_definitions(rowsim_run_tests PRIVATE ROWSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
