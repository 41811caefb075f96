# Unit tests of sim/model/ and of the robot models under models/.
add_executable(rowsim_model_test
  robot_description_test.cpp
  console_log_capture_test.cpp
  load_robot_description_test.cpp
  kubota_zl1_33_urdf_test.cpp
  side_shift_implement_urdf_test.cpp)
# urdfdom for console_bridge, which console_log_capture_test drives directly.
target_link_libraries(rowsim_model_test PRIVATE
  rowsim_model urdfdom::urdfdom_model GTest::gmock GTest::gtest_main)
target_compile_definitions(rowsim_model_test PRIVATE
  ROWSIM_MODELS_DIR="${PROJECT_SOURCE_DIR}/models")
include(GoogleTest)
gtest_discover_tests(rowsim_model_test TEST_PREFIX "model." PROPERTIES LABELS unit)

# urdfdom's own checker over the committed models, where it is installed
# (Debian package liburdfdom-tools).
find_program(ROWSIM_CHECK_URDF check_urdf)
if(ROWSIM_CHECK_URDF)
  foreach(urdf tractor/kubota_zl1_33.urdf implement/side_shift_implement.urdf)
    add_test(NAME model.check_urdf.${urdf}
             COMMAND ${ROWSIM_CHECK_URDF} ${PROJECT_SOURCE_DIR}/models/${urdf})
    set_tests_properties(model.check_urdf.${urdf} PROPERTIES LABELS unit)
  endforeach()
else()
  message(STATUS "check_urdf not found (liburdfdom-tools): the models' check_urdf tests are skipped")
endif()
