# sim/: the physics world, its parts and the co-simulation loop.

# The repository root on the include path: "sim/...", "render/...".
# sim/core: the header-only vocabulary every room shares (units, seeds,
# input errors, a path's kind, the ray answer).
add_library(rowsim_core INTERFACE)
target_include_directories(rowsim_core INTERFACE ${PROJECT_SOURCE_DIR})

# One folder per room, its targets linking what docs/architecture.md's room table states.
foreach(room os input process metrics geometry field model scenario hydraulics sensor driver world
             controller_link run app)
  add_subdirectory(${room})
endforeach()

# The Python package (pybind11). Not in the sanitizer and fuzz builds: an
# instrumented module cannot load into the uninstrumented interpreter.
option(ROWSIM_PYTHON "Build the Python package rowsim (sim/python)" ON)
if(ROWSIM_PYTHON AND NOT ROWSIM_SANITIZE AND NOT ROWSIM_FUZZ)
  add_subdirectory(python)
endif()
