# The Python package's tests (pytest), its documentation's examples and the
# tour notebook, label `python`; run where the package is built (not in the
# sanitizer and fuzz trees).
if(NOT TARGET _rowsim)
  return()
endif()

set(python_environment
    "PYTHONPATH=${CMAKE_BINARY_DIR}/python"
    "ROWSIM_EXECUTABLE=$<TARGET_FILE:rowsim>"
    "PYDEVD_DISABLE_FILE_VALIDATION=1")
set(pytest ${ROWSIM_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider)

# One ctest entry a group of test files, so that ctest -j runs them side by side.
add_test(NAME python.runs
         COMMAND ${pytest} test_scenario.py test_run.py test_controller.py test_stepping.py
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
add_test(NAME python.signals COMMAND ${pytest} test_signals.py
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
add_test(NAME python.studies COMMAND ${pytest} test_studies.py
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
add_test(NAME python.docs COMMAND ${pytest} test_docs.py
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
add_test(NAME python.notebook
         COMMAND ${ROWSIM_PYTHON_EXECUTABLE} -Xfrozen_modules=off
                 ${CMAKE_CURRENT_SOURCE_DIR}/run_notebook.py
                 ${PROJECT_SOURCE_DIR}/docs/notebooks/tour.ipynb)
set_tests_properties(python.runs python.signals python.studies python.docs python.notebook
                     PROPERTIES LABELS python ENVIRONMENT "${python_environment}" TIMEOUT 600)
