# cmake -DROOT=<source dir> -DROOMS=<room>,... -DALLOWED_<room>=<room>,... -P check_room_includes.cmake
#
# Fails naming each file under sim/<room>/ that includes a header of a room
# (sim/<other>/, rowguide/, render/) its room's targets do not link: the
# room table's dependency column as the build states it. A room may be a
# folder inside another ("app/files"): an include belongs to the deepest
# room its folder names.
cmake_minimum_required(VERSION 3.22)
set(bad 0)
string(REPLACE "," ";" ROOMS "${ROOMS}")
foreach(room IN LISTS ROOMS)
  string(REPLACE "," ";" ALLOWED_${room} "${ALLOWED_${room}}")
  file(GLOB sources ${ROOT}/sim/${room}/*.hpp ${ROOT}/sim/${room}/*.cpp)
  foreach(source IN LISTS sources)
    file(STRINGS ${source} includes REGEX "^#include \"(sim/[a-z_]+|rowguide|render)/")
    foreach(line IN LISTS includes)
      string(REGEX REPLACE "^#include \"(sim/)?([a-z_]+)/.*" "\\2" other "${line}")
      string(REGEX REPLACE "^#include \"sim/([a-z_]+/[a-z_]+)/.*" "\\1" nested "${line}")
      if(NOT nested STREQUAL line AND nested IN_LIST ROOMS)
        set(other ${nested})
      endif()
      if(NOT other STREQUAL room AND NOT other IN_LIST ALLOWED_${room})
        file(RELATIVE_PATH name ${ROOT} ${source})
        message(SEND_ERROR "${name}: ${line}, but sim/${room}'s targets do not link ${other} "
                           "(they may include: ${ALLOWED_${room}})")
        set(bad 1)
      endif()
    endforeach()
  endforeach()
endforeach()
if(NOT bad)
  message(STATUS "every room includes only what it links")
endif()
