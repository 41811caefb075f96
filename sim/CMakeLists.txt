# sim/: the physics world, its parts and the co-simulation loop.

# The repository root on the include path: "sim/...", "render/...".
add_library(rowsim_core INTERFACE)
target_include_directories(rowsim_core INTERFACE ${PROJECT_SOURCE_DIR})

foreach(part metrics geometry field model)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()

# Scenario files: the typed struct, its key table, YAML in, JSON out.
add_library(rowsim_scenario
  scenario/schema.cpp
  scenario/load.cpp
  core/csv_table.cpp
)
target_link_libraries(rowsim_scenario PUBLIC rowsim_core yaml-cpp nlohmann_json::nlohmann_json)
# Relative model and mesh paths resolve against the repository's root.
target_compile_definitions(rowsim_scenario PRIVATE ROWSIM_DATA_DIR="${PROJECT_SOURCE_DIR}")

# The simulator: parts (hydraulics, sensor, driver, world) and the loop.
add_library(rowsim_sim
  hydraulics/valve.cpp
  sensor/polygon_mirror.cpp
  sensor/laser_scanner.cpp
  driver/weave.cpp
  driver/driver.cpp
  world/physics_world.cpp
  world/tractor.cpp
  world/implement.cpp
  world/rig_models.cpp
  control/controller_plugin.cpp
  run/field_stage.cpp
  run/rig_stage.cpp
  run/simulation.cpp
  run/metrics.cpp
  run/outputs.cpp
)
target_link_libraries(rowsim_sim PUBLIC
  rowsim_core rowsim_scenario rowsim_field rowsim_geometry rowsim_model rowsim_metrics
  rowguide::rowguide PkgConfig::BULLET Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE ${CMAKE_DL_LIBS})
