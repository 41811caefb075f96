# sim/app: the command-line tool's parts; the shipped scenarios are read from
# the source tree.
rowsim_room_test(app rowsim_app_tests output_folder_test.cpp sweep_file_test.cpp case_plan_test.cpp
  thesis_references_test.cpp
  LIBS rowsim_app)
target_compile_definitions(rowsim_app_tests PRIVATE ROWSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
