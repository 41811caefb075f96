# Checks that a shared library exports exactly the expected symbols.
# cmake -DNM=<nm> -DLIBRARY=<librowguide.so> -DEXPECTED="a;b;c" -P check_exported_symbols.cmake
# Prints "<n> passed, <m> failed" like the other rowguide tests.
cmake_minimum_required(VERSION 3.22)
execute_process(
  COMMAND ${NM} -D --defined-only ${LIBRARY}
  OUTPUT_VARIABLE listing
  RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "${NM} -D --defined-only ${LIBRARY} failed (${status})")
endif()

# Lines are "<address> <type> <name>"; keep the names.
string(REGEX MATCHALL "[^\n]+" lines "${listing}")
set(exported "")
foreach(line IN LISTS lines)
  if(line MATCHES "^[0-9a-fA-F]* *[A-Za-z] ([^ ]+)$")
    list(APPEND exported ${CMAKE_MATCH_1})
  endif()
endforeach()
list(SORT exported)
set(expected ${EXPECTED})
list(SORT expected)

set(passed 0)
set(failed 0)
foreach(symbol IN LISTS expected)
  if(symbol IN_LIST exported)
    math(EXPR passed "${passed} + 1")
  else()
    math(EXPR failed "${failed} + 1")
    message("FAIL ${symbol} is not exported")
  endif()
endforeach()
foreach(symbol IN LISTS exported)
  if(NOT symbol IN_LIST expected)
    math(EXPR failed "${failed} + 1")
    message("FAIL ${symbol} is exported but is not part of rowguide.h")
  endif()
endforeach()
message("${passed} passed, ${failed} failed")
if(failed GREATER 0)
  message(FATAL_ERROR "librowguide.so exports the wrong symbol set")
endif()
