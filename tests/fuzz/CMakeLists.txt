# libFuzzer targets (cmake -DROWSIM_FUZZ=ON with clang; see README.md here).
# The top level compiles everything with the fuzzer's coverage and the
# sanitizers; the targets add libFuzzer's main.
#
# ctest (label `fuzz`): each target runs a fixed number of inputs, fresh from
# its seed corpus, and then every input under regressions/<name>/ once. New
# inputs go to a scratch folder in the build tree, never to the repository.

set(fuzz_scratch ${CMAKE_CURRENT_BINARY_DIR}/scratch)

# rowsim_fuzz_target(<name> LIBRARIES <libraries...> [SOURCES <files...>]
#                    [ENVIRONMENT <VAR=value...>] [RUNS <inputs>]):
# fuzz_<name> from <name>_fuzz.cpp (and SOURCES, for code that is no
# library's), its corpus corpus/<name>/, its crash inputs regressions/<name>/;
# ENVIRONMENT is set for both of its tests; RUNS inputs (default 2000) in the
# corpus test.
function(rowsim_fuzz_target name)
  cmake_parse_arguments(PARSE_ARGV 1 fuzz "" "RUNS" "LIBRARIES;SOURCES;ENVIRONMENT")
  if(NOT fuzz_RUNS)
    set(fuzz_RUNS 2000)
  endif()
  add_executable(fuzz_${name} ${name}_fuzz.cpp ${fuzz_SOURCES})
  target_link_libraries(fuzz_${name} PRIVATE ${fuzz_LIBRARIES})
  target_include_directories(fuzz_${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(fuzz_${name} PRIVATE ROWSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)

  set(scratch ${fuzz_scratch}/${name})
  add_test(NAME fuzz.${name}.clean COMMAND ${CMAKE_COMMAND} -E rm -rf ${scratch})
  set_tests_properties(fuzz.${name}.clean PROPERTIES FIXTURES_SETUP fuzz_${name}_scratch
                                                     LABELS fuzz)
  # -seed fixes the run; a single input running 10 s is a finding (a hang),
  # and max_total_time guards the whole run.
  add_test(NAME fuzz.${name}.corpus
           COMMAND fuzz_${name} -runs=${fuzz_RUNS} -seed=1 -timeout=10 -max_total_time=120
                   -rss_limit_mb=2048 -create_missing_dirs=1
                   -artifact_prefix=${scratch}/
                   ${scratch} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  set_tests_properties(fuzz.${name}.corpus PROPERTIES FIXTURES_REQUIRED fuzz_${name}_scratch
                                                      LABELS fuzz TIMEOUT 300
                                                      ENVIRONMENT "${fuzz_ENVIRONMENT}")

  file(GLOB regressions LIST_DIRECTORIES false CONFIGURE_DEPENDS
       ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name}/*)
  if(regressions)
    add_test(NAME fuzz.${name}.regressions
             COMMAND fuzz_${name} -timeout=10 -rss_limit_mb=2048 ${regressions})
    set_tests_properties(fuzz.${name}.regressions PROPERTIES LABELS fuzz
                                                             ENVIRONMENT "${fuzz_ENVIRONMENT}")
  endif()
endfunction()

rowsim_fuzz_target(scenario LIBRARIES rowsim_scenario)
rowsim_fuzz_target(sweep LIBRARIES rowsim_app)
rowsim_fuzz_target(rowguide_config LIBRARIES rowguide::rowguide)
rowsim_fuzz_target(rowguide_step LIBRARIES rowguide::rowguide)
rowsim_fuzz_target(cosim_frames LIBRARIES rowguide::rowguide_cosim)
rowsim_fuzz_target(urdf LIBRARIES rowsim_model)
# assimp's importers leak what they had parsed when they give up on a file:
# not rowsim's to fix, and LeakSanitizer would fail every run.
# Every mesh input forks assimp's import (about 60 ms under the sanitizers):
# 500 inputs keep the CI stage short.
# assimp itself, not the cache of imports (which would also keep every
# fuzzed file that imports).
rowsim_fuzz_target(mesh LIBRARIES rowsim_geometry ENVIRONMENT ASAN_OPTIONS=detect_leaks=0
                   ROWSIM_CACHE_DIR= RUNS 500)
rowsim_fuzz_target(surveyed_csv LIBRARIES rowsim_scenario)
# GDAL keeps driver state for the process's life: not leaks of rowsim's.
rowsim_fuzz_target(terrain LIBRARIES rowsim_field ENVIRONMENT ASAN_OPTIONS=detect_leaks=0)
# rowguide-host's session, built from its own sources (it is an executable).
set(host_dir ${PROJECT_SOURCE_DIR}/controller/cosim/host)
rowsim_fuzz_target(host_session LIBRARIES rowguide::rowguide rowguide::rowguide_cosim ${CMAKE_DL_LIBS}
                   SOURCES ${host_dir}/controller_library.cpp ${host_dir}/fd_channel.cpp
                           ${host_dir}/host_session.cpp)
# The C client's main() under another name, so that libFuzzer's main drives it.
add_library(fuzz_c_client_main OBJECT ${PROJECT_SOURCE_DIR}/controller/clients/c/rowguide_c_client.c)
target_compile_definitions(fuzz_c_client_main PRIVATE main=rowguide_c_client_main)
target_link_libraries(fuzz_c_client_main PRIVATE rowguide::rowguide)
rowsim_fuzz_target(c_client LIBRARIES fuzz_c_client_main rowguide::rowguide)
