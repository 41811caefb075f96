# The co-simulation wire protocol (include/rowguide/cosim_protocol.h,
# docs/cosim-protocol.md in rowsim): its codec, standard library only, and
# rowguide-host, which serves a rowguide.h ABI v1 library over it from its
# own process (stdin/stdout).

add_library(rowguide_cosim STATIC messages.cpp frame_reader.cpp)
add_library(rowguide::rowguide_cosim ALIAS rowguide_cosim)
rowguide_target_settings(rowguide_cosim)
set_target_properties(rowguide_cosim PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(rowguide_cosim PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)

add_executable(rowguide-host
  host/main.cpp
  host/controller_library.cpp
  host/fd_channel.cpp
  host/host_session.cpp)
rowguide_target_settings(rowguide-host)
target_link_libraries(rowguide-host PRIVATE rowguide rowguide_cosim ${CMAKE_DL_LIBS})
target_compile_definitions(rowguide-host PRIVATE ROWGUIDE_VERSION="${PROJECT_VERSION}")
