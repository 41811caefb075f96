# The rooms' includes against their targets' links (docs/architecture.md,
# "The build follows the rooms"): a room may include the rooms of the
# targets it links and of what those export (their INTERFACE links), never
# another room's private dependencies.

# Each room's targets.
# A room is a folder under sim/: sim/app's folders are rooms of their own
# ("app/files", ...), sim/app itself holds main.cpp.
set(room_targets_core rowsim_core)
set(room_targets_os rowsim_os rowsim_fault_report)
set(room_targets_run rowsim_part_params rowsim_run)
set(room_targets_app rowsim_app)
set(rooms core os run app)
foreach(part files pipeline engines studies commands)
  set(room_targets_app/${part} rowsim_app_${part})
  list(APPEND rooms app/${part})
endforeach()
foreach(room input process scenario field geometry model world hydraulics sensor driver
             controller_link metrics)
  set(room_targets_${room} rowsim_${room})
  list(APPEND rooms ${room})
endforeach()
# The Python binding, where it is built.
if(TARGET _rowsim)
  set(room_targets_python _rowsim)
  list(APPEND rooms python)
endif()

# The room a target belongs to, or empty for a library outside the rooms.
function(rowsim_room_of target out)
  set(room "")
  foreach(candidate IN LISTS rooms)
    if(target IN_LIST room_targets_${candidate})
      set(room ${candidate})
    endif()
  endforeach()
  if(target MATCHES "^rowsim_(render_.*|drawing|reports)$")
    set(room render)
  elseif(target MATCHES "^rowguide(_cosim)?$")
    set(room rowguide)
  endif()
  set(${out} ${room} PARENT_SCOPE)
endfunction()

# Appends to `out` the rooms of `target` and of everything it exports.
function(rowsim_exported_rooms target out)
  set(found ${${out}})
  if(NOT TARGET ${target})
    set(${out} ${found} PARENT_SCOPE)
    return()
  endif()
  get_target_property(aliased ${target} ALIASED_TARGET)
  if(aliased)
    set(target ${aliased})
  endif()
  rowsim_room_of(${target} room)
  if(room)
    list(APPEND found ${room})
  endif()
  get_target_property(exported ${target} INTERFACE_LINK_LIBRARIES)
  foreach(dependency IN LISTS exported)
    # $<LINK_ONLY:...> is a static library's private dependency: linked, not included.
    if(NOT dependency MATCHES "^\\$<")
      rowsim_exported_rooms(${dependency} found)
    endif()
  endforeach()
  list(REMOVE_DUPLICATES found)
  set(${out} ${found} PARENT_SCOPE)
endfunction()

set(room_check_arguments)
foreach(room IN LISTS rooms)
  # sim/core's header-only vocabulary (rowsim_core) is every room's.
  set(allowed core)
  foreach(target IN LISTS room_targets_${room})
    get_target_property(links ${target} LINK_LIBRARIES)
    get_target_property(type ${target} TYPE)
    if(type STREQUAL "INTERFACE_LIBRARY")
      get_target_property(links ${target} INTERFACE_LINK_LIBRARIES)
    endif()
    foreach(dependency IN LISTS links)
      rowsim_exported_rooms(${dependency} allowed)
    endforeach()
  endforeach()
  list(JOIN allowed "," allowed_text)
  list(APPEND room_check_arguments "-DALLOWED_${room}=${allowed_text}")
endforeach()
list(JOIN rooms "," rooms_text)
add_test(NAME rooms.IncludeOnlyWhatTheyLink
         COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -DROOMS=${rooms_text}
                 ${room_check_arguments} -P ${CMAKE_CURRENT_SOURCE_DIR}/support/check_room_includes.cmake)
set_tests_properties(rooms.IncludeOnlyWhatTheyLink PROPERTIES LABELS unit)
