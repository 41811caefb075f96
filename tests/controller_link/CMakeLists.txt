# sim/controller_link: the controller plugin, loaded by path.
rowsim_room_test(controller_link rowsim_controller_link_tests controller_plugin_test.cpp
  LIBS rowsim_controller_link)
target_compile_definitions(rowsim_controller_link_tests PRIVATE
  ROWGUIDE_PLUGIN_PATH="$<TARGET_FILE:rowguide_shared>")
add_dependencies(rowsim_controller_link_tests rowguide_shared)
