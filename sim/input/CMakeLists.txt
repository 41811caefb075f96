# rowsim_input: reading what a user hands rowsim: input files, CSV tables,
# seed text, lists in one value.
add_library(rowsim_input
  input_file.cpp
  csv_table.cpp
  seed_text.cpp
  name_list.cpp
)
target_link_libraries(rowsim_input PUBLIC rowsim_core rowsim_os)
