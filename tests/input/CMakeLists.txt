# sim/input: reading what a user hands rowsim: CSV tables.
rowsim_room_test(input rowsim_input_tests csv_table_test.cpp LIBS rowsim_input)
