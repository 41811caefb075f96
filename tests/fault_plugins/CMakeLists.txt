# ABI v1 controller plugins that misbehave at face 3 (or when made or
# destroyed), one per fault
# (fault_plugin.c): libfault_plugin_<fault>.so in this build folder. Built
# without sanitizers, so a null store is a real SIGSEGV in every build.
foreach(fault segfault abort hang exit nan quick_exit create_exit destroy_crash)
  add_library(fault_plugin_${fault} MODULE fault_plugin.c)
  string(TOUPPER ${fault} fault_upper)
  target_compile_definitions(fault_plugin_${fault} PRIVATE ROWSIM_FAULT=FAULT_${fault_upper})
  target_compile_options(fault_plugin_${fault} PRIVATE -fno-sanitize=all)
  target_include_directories(fault_plugin_${fault} PRIVATE ${PROJECT_SOURCE_DIR}/controller/include)
  target_link_libraries(fault_plugin_${fault} PRIVATE m)
  list(APPEND fault_plugins fault_plugin_${fault})
endforeach()
set(ROWSIM_FAULT_PLUGINS ${fault_plugins} PARENT_SCOPE)
set(ROWSIM_FAULT_PLUGIN_DIR ${CMAKE_CURRENT_BINARY_DIR} PARENT_SCOPE)
