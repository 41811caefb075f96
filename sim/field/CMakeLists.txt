# rowsim_field: the field the tractor drives over: target line, terrain
# heights (harrowed soil, line-marker groove, on a measured elevation model
# read with GDAL) and soybean plants with weeds.
add_library(rowsim_field
  target_line.cpp
  cubic_spline.cpp
  height_grid.cpp
  gaussian_random_field.cpp
  elevation_model.cpp
  elevation_raster.cpp
  terrain.cpp
  field_tiles.cpp
  plant_mesh.cpp
  plant_shapes.cpp
  soybean_plant.cpp
  plant_field.cpp
)
target_link_libraries(rowsim_field PUBLIC rowsim_core rowsim_os rowsim_geometry Eigen3::Eigen
  PRIVATE GDAL::GDAL)
