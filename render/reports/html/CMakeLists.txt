# rowsim_render_report: one self-contained HTML page per report (inline
# style, images embedded as data: URIs). Standard library only.
add_library(rowsim_render_report
  base64.cpp
  html_escape.cpp
  report.cpp
)
target_include_directories(rowsim_render_report PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_compile_features(rowsim_render_report PUBLIC cxx_std_17)
