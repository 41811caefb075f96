# libFuzzer targets (cmake -DROWSIM_FUZZ=ON with clang; see README.md here).
# The top level compiles everything with the fuzzer's coverage and the
# sanitizers; the targets add libFuzzer's main.
#
# ctest (label `fuzz`): each target runs a fixed number of inputs, fresh from
# its seed corpus, and then every input under regressions/<name>/ once. New
# inputs go to a scratch folder in the build tree, never to the repository.

set(fuzz_scratch ${CMAKE_CURRENT_BINARY_DIR}/scratch)

# rowsim_fuzz_target(<name> LIBRARIES <libraries...> [ENVIRONMENT <VAR=value...>]
#                    [RUNS <inputs>]):
# fuzz_<name> from <name>_fuzz.cpp, its corpus corpus/<name>/, its crash
# inputs regressions/<name>/; ENVIRONMENT is set for both of its tests; RUNS
# inputs (default 2000) in the corpus test.
function(rowsim_fuzz_target name)
  cmake_parse_arguments(PARSE_ARGV 1 fuzz "" "RUNS" "LIBRARIES;ENVIRONMENT")
  if(NOT fuzz_RUNS)
    set(fuzz_RUNS 2000)
  endif()
  add_executable(fuzz_${name} ${name}_fuzz.cpp)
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
rowsim_fuzz_target(mesh LIBRARIES rowsim_geometry ENVIRONMENT ASAN_OPTIONS=detect_leaks=0 RUNS 500)
