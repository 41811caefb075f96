# find_package(rowguide) entry point: the installed targets
# rowguide::rowguide (static) and rowguide::rowguide_shared (librowguide.so).
include("${CMAKE_CURRENT_LIST_DIR}/rowguideTargets.cmake")
