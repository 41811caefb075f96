# sim/app/engines: a study's case plan.
rowsim_room_test(app rowsim_app_engines_tests case_plan_test.cpp LIBS rowsim_app_engines)
target_compile_definitions(rowsim_app_engines_tests PRIVATE ROWSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
