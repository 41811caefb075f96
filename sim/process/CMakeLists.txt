# rowsim_process: child processes, byte streams (pipes, TCP) and the
# real-time pacer: the co-simulation transports, and any program rowsim
# drives.
add_library(rowsim_process
  child_process.cpp
  executable_search.cpp
  shell_words.cpp
  tcp_connection.cpp
  realtime_pacer.cpp
)
target_link_libraries(rowsim_process PUBLIC rowsim_core rowsim_os Threads::Threads)
