include(GoogleTest)

add_executable(field_test
  target_line_test.cpp cubic_spline_test.cpp
  height_grid_test.cpp
  gaussian_random_field_test.cpp
  terrain_test.cpp
  elevation_raster_test.cpp
  plant_mesh_test.cpp
  plant_field_test.cpp
  soybean_plant_test.cpp
  field_tiles_test.cpp
  unevenness_test.cpp
)
# GDAL writes the GeoTIFFs the elevation tests read.
target_link_libraries(field_test PRIVATE rowsim_field GDAL::GDAL GTest::gtest_main)
target_compile_definitions(field_test PRIVATE ROWSIM_MODELS_DIR="${PROJECT_SOURCE_DIR}/models")
gtest_discover_tests(field_test PROPERTIES LABELS unit)

# Timing of field generation at the start of a run; run by hand, not by CTest.
add_executable(field_benchmark field_benchmark.cpp)
target_link_libraries(field_benchmark PRIVATE rowsim_field benchmark::benchmark)
target_compile_definitions(field_benchmark PRIVATE ROWSIM_MODELS_DIR="${PROJECT_SOURCE_DIR}/models")
