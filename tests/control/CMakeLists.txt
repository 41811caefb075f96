# sim/control: the controller plugin, loaded by path.
rowsim_room_test(control rowsim_control_tests controller_plugin_test.cpp
  LIBS rowsim_control)
target_compile_definitions(rowsim_control_tests PRIVATE
  ROWGUIDE_PLUGIN_PATH="$<TARGET_FILE:rowguide_shared>")
add_dependencies(rowsim_control_tests rowguide_shared)
