# sim/: the physics world, its parts and the co-simulation loop.

# The repository root on the include path: "sim/...", "render/...".
add_library(rowsim_core INTERFACE)
target_include_directories(rowsim_core INTERFACE ${PROJECT_SOURCE_DIR})

# What rowsim asks of the operating system everywhere: interrupt handling,
# interruptible waits, how a child ended, a function run in a forked child,
# a worker thread, the CPUs this process may use, glibc's malloc tunables.
add_library(rowsim_os
  core/background_worker.cpp
  core/cpu_count.cpp
  core/interrupt.cpp
  core/malloc_tunables.cpp
  core/interruptible_wait.cpp
  core/exit_status.cpp
  core/forked_call.cpp
)
target_link_libraries(rowsim_os PUBLIC rowsim_core Threads::Threads)

# Reading what a user hands rowsim: input files, CSV tables, seed text,
# lists in one value.
add_library(rowsim_input
  core/input_file.cpp
  core/csv_table.cpp
  core/seed_text.cpp
  core/name_list.cpp
)
target_link_libraries(rowsim_input PUBLIC rowsim_core rowsim_os)

# Last words for a crash or a stray exit() while a run's results are pending.
add_library(rowsim_fault_report core/fault_report.cpp)
target_link_libraries(rowsim_fault_report PUBLIC rowsim_core)

# Child processes, byte streams (pipes, TCP) and the real-time pacer: the
# co-simulation transports, and any program rowsim drives.
add_library(rowsim_process
  core/child_process.cpp
  core/executable_search.cpp
  core/shell_words.cpp
  core/tcp_connection.cpp
  core/realtime_pacer.cpp
)
target_link_libraries(rowsim_process PUBLIC rowsim_core rowsim_os Threads::Threads)

# One target per room, linking what docs/architecture.md's room table states.
foreach(room metrics geometry field model scenario hydraulics sensor driver world control run)
  add_subdirectory(${room})
endforeach()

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
  app/watched_run.cpp
  app/expectations.cpp
  app/output_folder.cpp
  app/progress.cpp
  app/metrics_table.cpp
  app/case_runner.cpp
  app/case_plan.cpp
  app/slurm_engine.cpp
  app/case_engine.cpp
  app/yaml_overrides.cpp
  app/sweep.cpp
  app/spec_file.cpp
  app/sweep_command.cpp
  app/tune_spec.cpp
  app/tune_command.cpp
  app/bench_command.cpp
  app/transport_bench.cpp
  app/startup_bench.cpp
  app/length_bench.cpp
  app/model_check_command.cpp
  app/validate_command.cpp
  app/validation_references.cpp
)
target_link_libraries(rowsim_app PUBLIC rowsim_drawing rowsim_reports CLI11::CLI11)
# What the commands use themselves.
target_link_libraries(rowsim_app PUBLIC
  rowsim_run rowsim_scenario rowsim_control rowsim_sensor rowsim_world rowsim_metrics rowsim_input
  rowsim_fault_report rowsim_os rowsim_process yaml-cpp nlohmann_json::nlohmann_json
  PkgConfig::NLOPT)
# The tests check `rowsim --version` against it.
set(ROWSIM_VERSION_STRING "${ROWSIM_VERSION_STRING}" CACHE INTERNAL "the version rowsim reports")
target_compile_definitions(rowsim_app PRIVATE ROWSIM_VERSION="${ROWSIM_VERSION_STRING}"
                                              ROWSIM_DATA_DIR="${PROJECT_SOURCE_DIR}")
add_executable(rowsim app/main.cpp)
target_link_libraries(rowsim PRIVATE rowsim_app)
add_dependencies(rowsim rowguide-host)
set_target_properties(rowsim PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# The Python package (pybind11). Not in the sanitizer and fuzz builds: an
# instrumented module cannot load into the uninstrumented interpreter.
option(ROWSIM_PYTHON "Build the Python package rowsim (sim/python)" ON)
if(ROWSIM_PYTHON AND NOT ROWSIM_SANITIZE AND NOT ROWSIM_FUZZ)
  add_subdirectory(python)
endif()
