cmake_minimum_required(VERSION 3.22)
project(rowguide VERSION 1.0.0 LANGUAGES C CXX)

# rowguide: the row-guidance controller (the software of the tractor's
# computer). It depends on the C++ standard library alone, builds on its own
# (cmake -S controller -B build) and as a subdirectory of rowsim. Its plugin
# ABI is the C header include/rowguide/rowguide.h.

option(ROWGUIDE_WERROR "Treat compiler warnings as errors" OFF)
option(ROWGUIDE_BUILD_TESTS "Build the rowguide unit tests" ON)
option(ROWGUIDE_INSTALL "Generate install rules for rowguide" ${PROJECT_IS_TOP_LEVEL})

# The parent project's ROWSIM_WERROR turns -Werror on here as well.
set(rowguide_werror ${ROWGUIDE_WERROR})
if(ROWSIM_WERROR)
  set(rowguide_werror ON)
endif()

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES AND PROJECT_IS_TOP_LEVEL)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Compiler settings every rowguide target (libraries and tests) shares.
function(rowguide_target_settings target)
  set_target_properties(${target} PROPERTIES
    C_STANDARD 99
    C_STANDARD_REQUIRED ON
    C_EXTENSIONS OFF
    CXX_STANDARD 17
    CXX_STANDARD_REQUIRED ON
    CXX_EXTENSIONS OFF)
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
    if(rowguide_werror)
      target_compile_options(${target} PRIVATE -Werror)
    endif()
  endif()
endfunction()

set(rowguide_sources
  src/c_api.cpp
  src/config.cpp
  src/config_help.cpp
  src/config_parser.cpp
  src/controller.cpp
  src/moving_average.cpp
  src/number_text.cpp
  src/profile.cpp
  src/soil_line.cpp
  src/target_detection.cpp
  src/valve_command.cpp)

# Both libraries compile the same sources with hidden visibility: only the
# RG_API functions of rowguide.h are visible, also when the static library
# ends up inside someone's shared object.
function(rowguide_library target type)
  add_library(${target} ${type} ${rowguide_sources})
  rowguide_target_settings(${target})
  set_target_properties(${target} PROPERTIES
    POSITION_INDEPENDENT_CODE ON
    C_VISIBILITY_PRESET hidden
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON)
  target_include_directories(${target}
    PUBLIC
      $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
      $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
    PRIVATE
      ${PROJECT_SOURCE_DIR}/src)
endfunction()

include(GNUInstallDirs)

rowguide_library(rowguide STATIC)
add_library(rowguide::rowguide ALIAS rowguide)

# librowguide.so, the plugin a host loads with dlopen. SOVERSION follows
# RG_ABI_VERSION. The version script exports exactly the rg_* functions.
rowguide_library(rowguide_shared SHARED)
add_library(rowguide::rowguide_shared ALIAS rowguide_shared)
set_target_properties(rowguide_shared PROPERTIES
  OUTPUT_NAME rowguide
  VERSION ${PROJECT_VERSION}
  SOVERSION 1)
if(CMAKE_SYSTEM_NAME STREQUAL "Linux")
  set(rowguide_version_script ${PROJECT_SOURCE_DIR}/src/rowguide.map)
  target_link_options(rowguide_shared PRIVATE "LINKER:--version-script=${rowguide_version_script}")
  # clang's sanitizer runtimes come with the executable, not with the library.
  if(NOT ROWSIM_FUZZ)
    target_link_options(rowguide_shared PRIVATE "LINKER:--no-undefined")
  endif()
  set_target_properties(rowguide_shared PROPERTIES LINK_DEPENDS ${rowguide_version_script})
endif()

# The co-simulation protocol's codec and rowguide-host (cosim/), and the
# protocol clients written without it (clients/).
add_subdirectory(cosim)
add_subdirectory(clients/c)

if(ROWGUIDE_BUILD_TESTS)
  if(PROJECT_IS_TOP_LEVEL)
    enable_testing()
  endif()
  add_subdirectory(tests)
endif()

if(ROWGUIDE_INSTALL)
  include(CMakePackageConfigHelpers)
  install(TARGETS rowguide rowguide_shared rowguide_cosim rowguide-host EXPORT rowguideTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
    RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(DIRECTORY include/rowguide DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(EXPORT rowguideTargets
    NAMESPACE rowguide::
    DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/rowguide)
  write_basic_package_version_file(${PROJECT_BINARY_DIR}/rowguideConfigVersion.cmake
    COMPATIBILITY SameMajorVersion)
  install(FILES cmake/rowguideConfig.cmake ${PROJECT_BINARY_DIR}/rowguideConfigVersion.cmake
    DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/rowguide)
endif()
