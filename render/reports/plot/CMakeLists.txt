# rowsim_render_plot: report figures drawn by Debian's gnuplot (a separate
# program, a rowsim::ChildProcess fed a script), written as PNG and SVG.
add_library(rowsim_render_plot
  decimation.cpp
  figure_writer.cpp
  gnuplot_run.cpp
  gnuplot_script.cpp
  thesis_figures.cpp
)
target_include_directories(rowsim_render_plot PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
# rowsim_metrics only for the Bode point types.
target_link_libraries(rowsim_render_plot PUBLIC rowsim_metrics PRIVATE rowsim_process)
target_compile_features(rowsim_render_plot PUBLIC cxx_std_17)
