# render/: reads the simulation's state and never changes it.
add_subdirectory(gl)
add_subdirectory(image)
add_subdirectory(video)
add_subdirectory(plot)
add_subdirectory(report)
add_subdirectory(scene)
add_subdirectory(outputs)
