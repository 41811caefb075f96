include(GoogleTest)

# rowsim_room_test(<room> <executable> <sources...> LIBS <targets...>): a
# room's unit-test executable, linking that room's target (and what the
# tests themselves use), its tests registered as <room>.<Suite>.<Test> with
# the label `unit`.
function(rowsim_room_test room executable)
  cmake_parse_arguments(arg "" "" "LIBS" ${ARGN})
  add_executable(${executable} ${arg_UNPARSED_ARGUMENTS})
  target_link_libraries(${executable} PRIVATE ${arg_LIBS} GTest::gmock GTest::gtest_main)
  # The machine running the build may be busy: listing the tests can be slow.
  gtest_discover_tests(${executable} TEST_PREFIX "${room}." PROPERTIES LABELS unit
                       DISCOVERY_TIMEOUT 60)
endfunction()

# Tests by room, as the rooms of docs/architecture.md.
foreach(part os input process fault_plugins drawing reports metrics geometry field model scenario
             hydraulics sensor driver world controller_link run app validation soak cosim cluster python golden docs)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()

include(room_includes.cmake)
