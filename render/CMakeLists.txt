# render/: reads the simulation's state and never changes it.
foreach(part gl image video plot report scene)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
