# rowsim_scenario: the typed scenario, its key table, YAML in, JSON out.
# The metric table gives the allowed `expect` keys, and a measured terrain
# is read to check that it covers the field; neither appears in the public
# headers.
add_library(rowsim_scenario schema.cpp load.cpp)
target_link_libraries(rowsim_scenario
  PUBLIC rowsim_core yaml-cpp nlohmann_json::nlohmann_json
  PRIVATE rowsim_input rowsim_metrics rowsim_field)
# Relative model and mesh paths resolve against the repository's root.
target_compile_definitions(rowsim_scenario PRIVATE ROWSIM_DATA_DIR="${PROJECT_SOURCE_DIR}")
