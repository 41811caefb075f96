// Turns a Figure into a gnuplot script that writes it as PNG (pngcairo)
// and SVG. Data travel inline as data blocks ($name << EOD), so no
// temporary files are needed; every text is quoted so that no label can
// break the script.
#pragma once

#include <filesystem>
#include <string>

#include "render/reports/plot/figure.hpp"

namespace rowsim::plot {

// `text` as a gnuplot single-quoted string: gnuplot interprets no escapes
// inside single quotes, and a quote is written twice. Line breaks become
// spaces (a script line cannot hold them). Printed with the terminals'
// `noenhanced` option, so _ ^ { } @ & stay literal.
std::string gnuplotQuoted(const std::string& text);

// Pixel height of a figure: height_px, or the automatic height.
int figureHeightPx(const Figure& figure);

// Checks the figure (std::invalid_argument naming the panel and curve at
// fault): at least one panel, each with a curve and at least one finite y;
// x and y of equal, non-zero size; finite x, positive on a log axis;
// colours "#rrggbb"; a positive size, line width and point size.
void validateFigure(const Figure& figure);

// The whole script: data blocks, then the plot drawn once to png_path and
// once to svg_path. Validates the figure first.
std::string gnuplotScript(const Figure& figure, const std::filesystem::path& png_path,
                          const std::filesystem::path& svg_path);

}  // namespace rowsim::plot
