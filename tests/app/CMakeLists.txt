# sim/app: the command-line tool's parts; the shipped scenarios are read from
# the source tree.
rowsim_room_test(app rowsim_app_tests output_folder_test.cpp sweep_file_test.cpp case_plan_test.cpp
  thesis_references_test.cpp
  LIBS rowsim_app)
target_compile_definitions(rowsim_app_tests PRIVATE ROWSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# GDAL and its hundred libraries load only for a run with field.terrain
# (sim/field/gdal_raster_module.cpp): the rowsim executable itself must not
# need them (docs/performance.md, "Start-up").
add_test(NAME app.RowsimDoesNotLoadGdalAtStart
         COMMAND sh -c "ldd \"$1\" > /dev/null && ! ldd \"$1\" | grep -q libgdal" sh
                 $<TARGET_FILE:rowsim>)
set_tests_properties(app.RowsimDoesNotLoadGdalAtStart PROPERTIES LABELS unit)

# `rowsim --version` prints the version summary.json records (rowsim_version),
# and only that, exit 0.
add_test(NAME app.VersionIsWhatSummariesRecord
         COMMAND sh -c "test \"$($1 --version)\" = \"$2\"" sh $<TARGET_FILE:rowsim>
                 ${ROWSIM_VERSION_STRING})
set_tests_properties(app.VersionIsWhatSummariesRecord PROPERTIES LABELS unit)
