# sim/app: the rowsim command line, one target per folder, each linking only
# the folders before it: files <- pipeline <- engines <- studies <- commands
# <- main.cpp (the subcommand table).

# The version summaries record: git describe where the source is a clone,
# worked out at every build (files/version_header.cmake), so a build tree
# configured at one commit and built at another names the one it built.
find_package(Git QUIET)
set(rowsim_version_dir ${CMAKE_CURRENT_BINARY_DIR}/generated)
add_custom_target(rowsim_version_header
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DGIT_EXECUTABLE=${GIT_EXECUTABLE}
          -DPROJECT_VERSION=${PROJECT_VERSION} -DOUT=${rowsim_version_dir}/rowsim_version.hpp
          -P ${CMAKE_CURRENT_SOURCE_DIR}/files/version_header.cmake
  BYPRODUCTS ${rowsim_version_dir}/rowsim_version.hpp
  VERBATIM)

# files/: what rowsim writes and reads of its own: the atomic output folder,
# the spec-file reader (sweep and tune files by key table), --set overrides
# on YAML, the version it stamps.
add_library(rowsim_app_files
  files/output_folder.cpp
  files/spec_file.cpp
  files/yaml_overrides.cpp
  files/version.cpp
)
target_link_libraries(rowsim_app_files PUBLIC rowsim_scenario rowsim_core yaml-cpp
                                              nlohmann_json::nlohmann_json)
add_dependencies(rowsim_app_files rowsim_version_header)
target_include_directories(rowsim_app_files PRIVATE ${rowsim_version_dir})

# pipeline/: one run from a scenario to its output folder: simulate, check
# the expectations, write the files, show progress; a plugin's run watched
# from a forked parent.
add_library(rowsim_app_pipeline
  pipeline/run_pipeline.cpp
  pipeline/watched_run.cpp
  pipeline/progress.cpp
  pipeline/expectations.cpp
)
target_link_libraries(rowsim_app_pipeline PUBLIC rowsim_app_files rowsim_run rowsim_scenario
                                                 rowsim_metrics rowsim_fault_report rowsim_os)

# engines/: where a study's cases run: the parallel local case runner and
# Slurm job arrays over a case plan (docs/cluster.md).
add_library(rowsim_app_engines
  engines/case_runner.cpp
  engines/case_inputs.cpp
  engines/case_plan.cpp
  engines/case_engine.cpp
  engines/slurm_engine.cpp
)
target_link_libraries(rowsim_app_engines PUBLIC rowsim_app_pipeline rowsim_app_files rowsim_process
                                                rowsim_os CLI11::CLI11)

# studies/: what a study is and how it runs: sweep and tune specs, the
# thesis's references, the benches' measurements; a sweep's, validate's and
# tune's run on an engine (the tune search through NLopt) and their outputs.
add_library(rowsim_app_studies
  studies/sweep.cpp
  studies/sweep_study.cpp
  studies/validation_study.cpp
  studies/tune_study.cpp
  studies/tune_spec.cpp
  studies/validation_references.cpp
  studies/startup_bench.cpp
  studies/length_bench.cpp
  studies/transport_bench.cpp
)
target_link_libraries(rowsim_app_studies PUBLIC
  rowsim_app_engines rowsim_app_files rowsim_run rowsim_scenario rowsim_metrics
  rowsim_controller_link rowsim_world rowsim_process rowsim_input rowsim_os rowsim_reports yaml-cpp
  PkgConfig::NLOPT)
target_compile_definitions(rowsim_app_studies PRIVATE ROWSIM_DATA_DIR="${PROJECT_SOURCE_DIR}")

# commands/: each subcommand, CLI11 options to a request to a call: run,
# sweep (and sweep-case), tune, validate, bench, model-check, keys and
# metrics (run, bench and model-check do their work here: one run each).
add_library(rowsim_app_commands
  commands/run_command.cpp
  commands/sweep_command.cpp
  commands/tune_command.cpp
  commands/validate_command.cpp
  commands/bench_command.cpp
  commands/model_check_command.cpp
  commands/metrics_table.cpp
)
target_link_libraries(rowsim_app_commands PUBLIC
  rowsim_app_studies rowsim_app_engines rowsim_app_pipeline rowsim_app_files
  rowsim_drawing rowsim_reports CLI11::CLI11
  rowsim_run rowsim_scenario rowsim_controller_link rowsim_sensor rowsim_world rowsim_metrics
  rowsim_model rowsim_input rowsim_fault_report rowsim_os rowsim_process yaml-cpp
  nlohmann_json::nlohmann_json)

# rowsim_app: the whole command line as one target (the Python package and
# the tests link it).
add_library(rowsim_app INTERFACE)
target_link_libraries(rowsim_app INTERFACE rowsim_app_commands)

add_executable(rowsim main.cpp)
target_link_libraries(rowsim PRIVATE rowsim_app)
add_dependencies(rowsim rowguide-host)
set_target_properties(rowsim PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
# Its own symbols bound at start (the libraries' too after the second
# start, malloc_tunables.hpp): a study's cases are forked copies of it
# (case_runner.hpp), and lazy binding made each copy look up, and write
# into its copy-on-write tables, every function the study itself had not
# called; the start pays under 0.5 ms more.
target_link_options(rowsim PRIVATE LINKER:-z,now)
