# The validation gate (label `validation`): a reduced `rowsim validate`
# (2 seeds, no runs beyond the thesis) whose bands must hold, apart from the
# deviations documented in docs/validation.md.
add_executable(validation_gate_test validation_gate_test.cpp)
target_link_libraries(validation_gate_test PRIVATE GTest::gtest_main nlohmann_json::nlohmann_json)
target_compile_definitions(validation_gate_test PRIVATE
  ROWSIM_EXE="$<TARGET_FILE:rowsim>"
  KNOWN_DEVIATIONS="${CMAKE_CURRENT_SOURCE_DIR}/known_deviations.txt"
  VALIDATION_OUT="${CMAKE_CURRENT_BINARY_DIR}/out")
add_dependencies(validation_gate_test rowsim)
add_test(NAME validation.gate COMMAND validation_gate_test)
# Uses both cores itself (-j 2), so it runs alone.
set_tests_properties(validation.gate PROPERTIES LABELS validation RUN_SERIAL TRUE TIMEOUT 900)
