# render/: reads the simulation's state and never changes it. Two rooms:
# drawing/ draws the world (GL, images, video, the scene and its cameras);
# reports/ writes figures, HTML and each run's report, and may use drawing/,
# never the other way.
add_subdirectory(drawing)
add_subdirectory(reports)
