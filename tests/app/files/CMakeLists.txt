# sim/app/files: the output folder's rules and the spec-file reader.
rowsim_room_test(app rowsim_app_files_tests output_folder_test.cpp spec_file_test.cpp
  LIBS rowsim_app_files)
target_compile_definitions(rowsim_app_files_tests PRIVATE ROWSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
