# The docs say what is (tests/docs/check_docs.py): every repository path a
# doc or a source comment names exists, and every `build/rowsim ...` line of
# README.md and docs/ names a command and options it has, and every default
# a doc states for a key is the key's. Label unit.
find_program(ROWSIM_DOCS_PYTHON python3 REQUIRED)
add_test(NAME docs.PathsTheDocsAndCommentsNameExist
         COMMAND ${ROWSIM_DOCS_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_docs.py ${PROJECT_SOURCE_DIR}
                 $<TARGET_FILE:rowsim> paths)
add_test(NAME docs.CommandLinesTheDocsShowParse
         COMMAND ${ROWSIM_DOCS_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_docs.py ${PROJECT_SOURCE_DIR}
                 $<TARGET_FILE:rowsim> commands)
# The defaults docs/models.md and docs/calibration.md state are the keys'.
add_test(NAME docs.DefaultsTheDocsStateAreTheKeys
         COMMAND ${ROWSIM_DOCS_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_docs.py ${PROJECT_SOURCE_DIR}
                 $<TARGET_FILE:rowsim> defaults)
set_tests_properties(docs.PathsTheDocsAndCommentsNameExist docs.CommandLinesTheDocsShowParse
                     docs.DefaultsTheDocsStateAreTheKeys PROPERTIES LABELS unit)
