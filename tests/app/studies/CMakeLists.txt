# sim/app/studies: sweep files and the thesis's references, read from the
# shipped scenarios.
rowsim_room_test(app rowsim_app_studies_tests sweep_file_test.cpp thesis_references_test.cpp
  LIBS rowsim_app_studies)
target_compile_definitions(rowsim_app_studies_tests PRIVATE ROWSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
