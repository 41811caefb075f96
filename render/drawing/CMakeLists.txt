# render/drawing: the world drawn offscreen. The room's target is
# rowsim_drawing (recording/); gl, image, video and scene are its parts.
add_subdirectory(gl)
add_subdirectory(image)
add_subdirectory(video)
add_subdirectory(scene)
add_subdirectory(recording)
