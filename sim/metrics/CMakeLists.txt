# rowsim_metrics: pure functions that turn logged time series into the
# thesis's figures of merit (step response, frequency response, Bode
# bandwidth, tracking error statistics, spatial PSD). Standard library and
# Eigen only (its FFT module for the PSD).
add_library(rowsim_metrics
  bode.cpp
  dwell.cpp
  frequency_response.cpp
  input_checks.cpp
  metric_table.cpp
  line_fit.cpp
  series.cpp
  sine_fit.cpp
  spatial_psd.cpp
  step_response.cpp
)
# Sources and users include "sim/metrics/<name>.hpp" from the repository root.
target_include_directories(rowsim_metrics PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(rowsim_metrics PUBLIC Eigen3::Eigen)
target_compile_features(rowsim_metrics PUBLIC cxx_std_17)
