# Golden outputs (tests/golden/golden.sh): each short run's files, byte for
# byte, label `golden`.
foreach(name step_60mm groove_1.0 soybean_0.5)
  add_test(NAME golden.${name}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/golden.sh check $<TARGET_FILE:rowsim> ${name})
  set_tests_properties(golden.${name} PROPERTIES LABELS golden)
endforeach()
