# sim/app: the command-line tool's parts, their tests by folder as sim/app's;
# the shipped scenarios are read from the source tree.
foreach(part files engines studies)
  add_subdirectory(${part})
endforeach()

# GDAL and its hundred libraries load only for a run with field.terrain
# (sim/field/gdal_raster_module.cpp): the rowsim executable itself must not
# need them (docs/performance.md, "Start-up").
add_test(NAME app.RowsimDoesNotLoadGdalAtStart
         COMMAND sh -c "ldd \"$1\" > /dev/null && ! ldd \"$1\" | grep -q libgdal" sh
                 $<TARGET_FILE:rowsim>)
set_tests_properties(app.RowsimDoesNotLoadGdalAtStart PROPERTIES LABELS unit)

# Nor OSMesa (and its LLVM): the renderer opens it on the first frame it
# draws (render/drawing/gl/osmesa_library.cpp); OffscreenRenderer's tests
# draw through it.
add_test(NAME app.RowsimDoesNotLoadOsMesaAtStart
         COMMAND sh -c "ldd \"$1\" > /dev/null && ! ldd \"$1\" | grep -Eq 'libOSMesa|libLLVM'" sh
                 $<TARGET_FILE:rowsim>)
set_tests_properties(app.RowsimDoesNotLoadOsMesaAtStart PROPERTIES LABELS unit)

# `rowsim --version` prints the version summary.json records (rowsim_version),
# and only that, exit 0: the source's version as it is now.
find_package(Git QUIET)
add_test(NAME app.VersionIsWhatSummariesRecord
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/version_is_described.sh $<TARGET_FILE:rowsim>
                 ${PROJECT_SOURCE_DIR} ${PROJECT_VERSION} "${GIT_EXECUTABLE}")
set_tests_properties(app.VersionIsWhatSummariesRecord PROPERTIES LABELS unit)

# Debuggers, tracers and the loader run rowsim as it is: a short command
# never starts itself again, and a run does not under them
# (sim/os/malloc_tunables.hpp). gdb and valgrind where they are installed.
# Not in the sanitizer tree: valgrind cannot run an AddressSanitizer build,
# and LeakSanitizer refuses to run under ptrace (gdb).
if(NOT ROWSIM_SANITIZE)
  add_test(NAME app.RowsimRunsAsItIsUnderTheLoader
           COMMAND sh -c "\"$1\" \"$2\" keys > /dev/null && \"$1\" \"$2\" run --quiet --no-report \
  --set tractor.run_length_m=6 --out \"$3\" && grep -q '\"malloc_tunables\": \"none' \"$3/summary.json\"" sh
                   /lib64/ld-linux-x86-64.so.2 $<TARGET_FILE:rowsim>
                   ${CMAKE_CURRENT_BINARY_DIR}/out_under_loader)
  set_tests_properties(app.RowsimRunsAsItIsUnderTheLoader PROPERTIES LABELS unit)
  find_program(ROWSIM_GDB gdb)
  if(ROWSIM_GDB)
    add_test(NAME app.RowsimKeysRunsUnderGdb
             COMMAND sh -c "\"$1\" -batch -ex run --args \"$2\" keys 2>&1 | grep -q 'exited normally'" sh
                     ${ROWSIM_GDB} $<TARGET_FILE:rowsim>)
    set_tests_properties(app.RowsimKeysRunsUnderGdb PROPERTIES LABELS unit)
  endif()
  find_program(ROWSIM_VALGRIND valgrind)
  if(ROWSIM_VALGRIND)
    add_test(NAME app.RowsimKeysRunsUnderValgrind
             COMMAND ${ROWSIM_VALGRIND} -q --tool=none $<TARGET_FILE:rowsim> keys)
    set_tests_properties(app.RowsimKeysRunsUnderValgrind PROPERTIES LABELS unit)
  endif()
endif()
