# rowsim_controller_link: the only door to a controller, a ControllerLink per
# transport (in process, a child process, TCP). The scenario's controller
# settings, rowguide.h, the protocol codec and the real-time pacer appear in
# its public headers; dlopen stays private.
add_library(rowsim_controller_link
  controller_plugin.cpp
  controller_link.cpp
  round_trip_statistics.cpp
  in_process_link.cpp
  wire_link.cpp
  controller_spec.cpp
  controller_factory.cpp
)
target_link_libraries(rowsim_controller_link
  PUBLIC rowsim_core rowsim_os rowsim_process rowsim_scenario rowguide::rowguide
         rowguide::rowguide_cosim nlohmann_json::nlohmann_json
  PRIVATE ${CMAKE_DL_LIBS})
# isolate: hosts a controller library in rowguide-host, found next to rowsim
# (both in the build's root) or where this build put it.
target_compile_definitions(rowsim_controller_link PRIVATE ROWGUIDE_HOST_PATH="$<TARGET_FILE:rowguide-host>")
set_target_properties(rowguide-host PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
