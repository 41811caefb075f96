# rowsim_render_image: PNG files of rendered frames (libpng).
add_library(rowsim_render_image
  png_reader.cpp
  png_writer.cpp
)
target_include_directories(rowsim_render_image PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(rowsim_render_image PRIVATE PNG::PNG)
