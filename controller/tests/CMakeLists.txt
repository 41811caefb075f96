# rowguide unit tests: one executable per area, plain CTest, no framework.
# The internal headers (src/) are visible to the tests only.

add_library(rowguide_test_support STATIC synthetic_scan.cpp)
rowguide_target_settings(rowguide_test_support)
target_include_directories(rowguide_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
                                                        ${PROJECT_SOURCE_DIR}/src)

# rowguide_unit_test(<area>): rowguide_<area>_test from <area>_test.cpp,
# registered as rowguide.<area> with the label `unit`.
function(rowguide_unit_test area)
  add_executable(rowguide_${area}_test ${area}_test.cpp)
  rowguide_target_settings(rowguide_${area}_test)
  target_link_libraries(rowguide_${area}_test PRIVATE rowguide rowguide_test_support)
  add_test(NAME rowguide.${area} COMMAND rowguide_${area}_test)
  set_tests_properties(rowguide.${area} PROPERTIES LABELS unit)
endfunction()

rowguide_unit_test(target_detection)
rowguide_unit_test(config)
rowguide_unit_test(profile)
rowguide_unit_test(soil_line)
rowguide_unit_test(moving_average)
rowguide_unit_test(valve_command)
rowguide_unit_test(controller)
rowguide_unit_test(c_api)

# The header from C, linked against the shared library.
add_executable(rowguide_c_header_test c_header_test.c)
rowguide_target_settings(rowguide_c_header_test)
target_link_libraries(rowguide_c_header_test PRIVATE rowguide_shared)
add_test(NAME rowguide.c_header COMMAND rowguide_c_header_test)
set_tests_properties(rowguide.c_header PROPERTIES LABELS unit)

# The shared library loaded with dlopen, as a host loads the plugin.
add_executable(rowguide_plugin_dlopen_test plugin_dlopen_test.cpp)
rowguide_target_settings(rowguide_plugin_dlopen_test)
target_compile_definitions(rowguide_plugin_dlopen_test
  PRIVATE ROWGUIDE_PLUGIN_PATH="$<TARGET_FILE:rowguide_shared>")
target_include_directories(rowguide_plugin_dlopen_test PRIVATE ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(rowguide_plugin_dlopen_test PRIVATE rowguide_test_support ${CMAKE_DL_LIBS})
add_dependencies(rowguide_plugin_dlopen_test rowguide_shared)
add_test(NAME rowguide.plugin_dlopen COMMAND rowguide_plugin_dlopen_test)
set_tests_properties(rowguide.plugin_dlopen PROPERTIES LABELS unit)

# librowguide.so exports the rg_* functions and nothing else (ELF platforms
# with an nm that reads the dynamic symbol table).
if(CMAKE_SYSTEM_NAME STREQUAL "Linux" AND CMAKE_NM)
  add_test(NAME rowguide.exported_symbols
    COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM} -DLIBRARY=$<TARGET_FILE:rowguide_shared>
            "-DEXPECTED=rg_abi_version;rg_create;rg_step;rg_destroy;rg_config_help"
            -P ${CMAKE_CURRENT_SOURCE_DIR}/check_exported_symbols.cmake)
  set_tests_properties(rowguide.exported_symbols PROPERTIES LABELS unit)
endif()
