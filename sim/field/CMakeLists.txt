# rowsim_field: the field the tractor drives over: target line, terrain
# heights (harrowed soil, line-marker groove, on a measured elevation model
# read with GDAL or on an ISO 8608 unevenness) and soybean plants with weeds.

# The measured elevation model's reader, with GDAL and its hundred libraries,
# in a module of its own: rowsim opens it (elevation_raster.cpp) only when a
# scenario names field.terrain, so no other run pays GDAL's start-up. It sits
# next to the rowsim executable.
add_library(rowsim_terrain_gdal MODULE gdal_raster_module.cpp elevation_model.cpp)
target_link_libraries(rowsim_terrain_gdal PRIVATE rowsim_core GDAL::GDAL)
set_target_properties(rowsim_terrain_gdal PROPERTIES PREFIX "" LIBRARY_OUTPUT_DIRECTORY
                                                              ${CMAKE_BINARY_DIR})

add_library(rowsim_field
  target_line.cpp
  cubic_spline.cpp
  height_grid.cpp
  gaussian_random_field.cpp
  elevation_model.cpp
  elevation_raster.cpp
  unevenness.cpp
  terrain.cpp
  field_tiles.cpp
  plant_mesh.cpp
  plant_shapes.cpp
  soybean_plant.cpp
  plant_field.cpp
)
target_link_libraries(rowsim_field PUBLIC rowsim_core rowsim_os rowsim_geometry Eigen3::Eigen
  PRIVATE ${CMAKE_DL_LIBS})
target_compile_definitions(rowsim_field PRIVATE
  ROWSIM_TERRAIN_MODULE_NAME="$<TARGET_FILE_NAME:rowsim_terrain_gdal>"
  ROWSIM_TERRAIN_MODULE_PATH="$<TARGET_FILE:rowsim_terrain_gdal>")
add_dependencies(rowsim_field rowsim_terrain_gdal)
