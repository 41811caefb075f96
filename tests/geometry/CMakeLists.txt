include(GoogleTest)

add_executable(geometry_test
  triangle_mesh_test.cpp
  load_triangle_mesh_test.cpp
  mesh_cache_test.cpp
  point_set_test.cpp
)
target_link_libraries(geometry_test PRIVATE rowsim_geometry GTest::gtest_main)
target_compile_definitions(geometry_test PRIVATE ROWSIM_MODELS_DIR="${PROJECT_SOURCE_DIR}/models"
                                                 ROWSIM_TESTS_DIR="${PROJECT_SOURCE_DIR}/tests")
gtest_discover_tests(geometry_test PROPERTIES LABELS unit)
