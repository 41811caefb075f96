cmake_minimum_required(VERSION 3.22)
project(rowsim VERSION 0.1.0 LANGUAGES C CXX)

# rowsim: co-simulation testbed for automatic row guidance of tractor-mounted
# implements. See README.md and docs/architecture.md.

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(ROWSIM_WERROR "Treat compiler warnings as errors (on in CI)" OFF)
option(ROWSIM_FUZZ "Build the libFuzzer targets of tests/fuzz (clang; ASan and UBSan on all code)" OFF)
# The fuzz build is for fuzzing: the normal test tree is built without it.
include(CMakeDependentOption)
cmake_dependent_option(ROWSIM_BUILD_TESTS "Build the tests and benchmarks" ON "NOT ROWSIM_FUZZ" OFF)
add_compile_options(-Wall -Wextra -Wpedantic)
if(ROWSIM_WERROR)
  add_compile_options(-Werror)
endif()
if(ROWSIM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "ROWSIM_FUZZ needs clang's libFuzzer: CC=clang CXX=clang++ cmake ...")
  endif()
  # Everything is instrumented for coverage and checked; UB stops the run so
  # that the fuzzer sees it. The targets link -fsanitize=fuzzer (tests/fuzz).
  # No vptr check: it needs the C++ runtime in C programs that link
  # librowguide.so.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize=vptr
                      -fno-sanitize-recover=undefined -fno-omit-frame-pointer -D_GLIBCXX_ASSERTIONS)
  add_link_options(-fsanitize=address,undefined)
  add_compile_definitions(ROWSIM_SANITIZED)
endif()
# AddressSanitizer and UndefinedBehaviorSanitizer on everything rowsim
# builds (the Debian libraries stay uninstrumented); the first report ends
# the process, so a test cannot pass over one.
option(ROWSIM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(ROWSIM_SANITIZE)
  # GCC 12's -Wmaybe-uninitialized reports false positives inside libstdc++
  # (std::regex, std::function) under the sanitizers' instrumentation; the
  # release build keeps the warning.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer
                      -Wno-maybe-uninitialized)
  add_link_options(-fsanitize=address,undefined)
  add_compile_definitions(ROWSIM_SANITIZED)
endif()

# Debian 12 packages, listed in .ci/debian-packages.txt. Bullet and OSMesa
# are found through their pkg-config files: OSMesa has no CMake package
# configuration, Bullet's BulletConfig.cmake gives relative paths that do not
# build, and CMake's own FindBullet is single precision only.
find_package(PkgConfig REQUIRED)
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
# NLopt's C++ build (libnlopt-cxx-dev): its pkg-config file names it alone;
# its two CMake packages share one name.
pkg_check_modules(NLOPT REQUIRED IMPORTED_TARGET nlopt_cxx)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(urdfdom REQUIRED)
find_package(assimp REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(spdlog REQUIRED)
find_package(PNG REQUIRED)
find_package(GDAL 3.6 REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
find_package(Threads REQUIRED)

enable_testing()

# The controller is its own CMake project (it builds alone with the standard
# library only); here it is built as part of the whole.
add_subdirectory(controller)
add_subdirectory(sim)
add_subdirectory(render)
if(ROWSIM_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(ROWSIM_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
