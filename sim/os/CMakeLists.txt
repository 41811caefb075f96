# rowsim_os: what rowsim asks of the operating system everywhere: interrupt
# handling, interruptible waits, how a child ended, a function run in a
# forked child, a forked copy that goes on as exec would start it, a worker
# thread, the CPUs this process may use, glibc's malloc tunables.
add_library(rowsim_os
  background_worker.cpp
  cpu_count.cpp
  interrupt.cpp
  malloc_tunables.cpp
  interruptible_wait.cpp
  exit_status.cpp
  forked_call.cpp
  forked_copy.cpp
)
target_link_libraries(rowsim_os PUBLIC rowsim_core Threads::Threads)

# rowsim_fault_report: last words for a crash or a stray exit() while a
# run's results are pending (signal handlers and atexit, nothing else).
add_library(rowsim_fault_report fault_report.cpp)
target_link_libraries(rowsim_fault_report PUBLIC rowsim_core)
