// Draws a Figure to PNG and SVG files through gnuplot.
#pragma once

#include <filesystem>

#include "render/reports/plot/figure.hpp"
#include "render/reports/plot/gnuplot_run.hpp"

namespace rowsim::plot {

// Writes stem + ".png" (pngcairo) and stem + ".svg", creating the folder
// if needed and replacing older files of those names. Throws
// std::invalid_argument for a malformed figure (see validateFigure) and
// std::runtime_error naming the file when gnuplot is missing, fails (with
// its messages), or leaves a file empty.
void writeFigure(const Figure& figure, const std::filesystem::path& stem);

}  // namespace rowsim::plot
