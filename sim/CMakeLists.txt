# sim/: the physics world, its parts and the co-simulation loop.

# The repository root on the include path: "sim/...", "render/...".
add_library(rowsim_core INTERFACE)
target_include_directories(rowsim_core INTERFACE ${PROJECT_SOURCE_DIR})

# What rowsim asks of the operating system everywhere: interrupt handling,
# interruptible waits, how a child ended, a function run in a forked child.
add_library(rowsim_os
  core/interrupt.cpp
  core/interruptible_wait.cpp
  core/exit_status.cpp
  core/forked_call.cpp
)
target_link_libraries(rowsim_os PUBLIC rowsim_core Threads::Threads)

foreach(part metrics geometry field model)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()

# Scenario files: the typed struct, its key table, YAML in, JSON out.
add_library(rowsim_scenario
  scenario/schema.cpp
  scenario/load.cpp
  core/csv_table.cpp
  core/input_file.cpp
  core/seed_text.cpp
  core/fault_report.cpp
)
target_link_libraries(rowsim_scenario PUBLIC rowsim_core rowsim_os rowsim_metrics yaml-cpp
                                             nlohmann_json::nlohmann_json)
# Relative model and mesh paths resolve against the repository's root.
target_compile_definitions(rowsim_scenario PRIVATE ROWSIM_DATA_DIR="${PROJECT_SOURCE_DIR}")

# Child processes, byte streams (pipes, TCP) and interruptible waits: the
# co-simulation transports, and any program rowsim drives.
add_library(rowsim_process
  core/child_process.cpp
  core/executable_search.cpp
  core/shell_words.cpp
  core/tcp_connection.cpp
  core/realtime_pacer.cpp
)
target_link_libraries(rowsim_process PUBLIC rowsim_core rowsim_scenario Threads::Threads)

# The simulator: parts (hydraulics, sensor, driver, world) and the loop.
add_library(rowsim_sim
  hydraulics/valve.cpp
  sensor/polygon_mirror.cpp
  sensor/laser_scanner.cpp
  driver/weave.cpp
  driver/driver.cpp
  driver/throttle.cpp
  world/physics_world.cpp
  world/tractor.cpp
  world/implement.cpp
  world/rig_models.cpp
  control/controller_plugin.cpp
  control/controller_link.cpp
  control/round_trip_statistics.cpp
  control/in_process_link.cpp
  control/wire_link.cpp
  control/controller_spec.cpp
  control/controller_factory.cpp
  run/field_stage.cpp
  run/rig_stage.cpp
  run/simulation.cpp
  run/part_params.cpp
  run/metrics.cpp
  run/station_sampler.cpp
  run/outputs.cpp
)
target_link_libraries(rowsim_sim PUBLIC
  rowsim_core rowsim_scenario rowsim_field rowsim_geometry rowsim_model rowsim_metrics
  rowguide::rowguide PkgConfig::BULLET Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE ${CMAKE_DL_LIBS})
# isolate: hosts a controller library in rowguide-host, found next to rowsim
# (both in the build's root) or where this build put it.
target_link_libraries(rowsim_sim PUBLIC rowsim_process rowguide::rowguide_cosim)
target_compile_definitions(rowsim_sim PRIVATE ROWGUIDE_HOST_PATH="$<TARGET_FILE:rowguide-host>")
set_target_properties(rowguide-host PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# The command-line tool: run, sweep, validate, bench, keys.
find_package(Git QUIET)
set(ROWSIM_VERSION_STRING "${PROJECT_VERSION}")
if(GIT_FOUND)
  execute_process(COMMAND ${GIT_EXECUTABLE} -C ${PROJECT_SOURCE_DIR} describe --always --dirty
                  OUTPUT_VARIABLE rowsim_git OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  if(rowsim_git)
    set(ROWSIM_VERSION_STRING "${PROJECT_VERSION}+${rowsim_git}")
  endif()
endif()
add_library(rowsim_app
  app/run_command.cpp
  app/run_pipeline.cpp
  app/expectations.cpp
  app/output_folder.cpp
  app/progress.cpp
  app/metrics_table.cpp
  app/case_runner.cpp
  app/sweep.cpp
  app/sweep_command.cpp
  app/bench_command.cpp
  app/transport_bench.cpp
  app/validate_command.cpp
  app/validation_references.cpp
)
target_link_libraries(rowsim_app PUBLIC rowsim_sim rowsim_drawing rowsim_reports CLI11::CLI11)
target_compile_definitions(rowsim_app PRIVATE ROWSIM_VERSION="${ROWSIM_VERSION_STRING}"
                                              ROWSIM_DATA_DIR="${PROJECT_SOURCE_DIR}")
add_executable(rowsim app/main.cpp)
target_link_libraries(rowsim PRIVATE rowsim_app)
add_dependencies(rowsim rowguide-host)
set_target_properties(rowsim PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
