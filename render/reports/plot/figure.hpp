// A report figure as plain data: panels stacked vertically, each with
// curves in the plot's own units (the builders in thesis_figures.hpp
// convert from SI). writeFigure (figure_writer.hpp) draws it.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace rowsim::plot {

struct Curve {
  enum class Style { Lines, Points, LinesPoints, Steps };  // Steps: hold each y until the next x
  // Filled markers, their open (outline) versions, and a cross.
  enum class Marker {
    Auto,
    Circle,
    Square,
    Triangle,
    Diamond,
    OpenCircle,
    OpenSquare,
    OpenTriangle,
    OpenDiamond,
    Cross
  };

  std::string label;        // legend entry; empty: not in the legend
  std::vector<double> x;    // in the panel's x unit; finite (and > 0 on a log axis)
  std::vector<double> y;    // in the panel's y (or y2) unit; a non-finite value leaves a gap
  double line_width = 1.5;  // relative to gnuplot's default line width
  Style style = Style::Lines;
  Marker marker = Marker::Auto;  // for Points and LinesPoints; Auto: gnuplot's choice
  double point_size = 1.2;       // relative to gnuplot's default point size
  bool dashed = false;
  bool right_axis = false;  // plot against the panel's y2 axis
  std::string colour;       // "#rrggbb"; empty: the next colour of the default palette
};

// A dashed horizontal reference line across the whole panel (0 mm, -3 dB).
struct HorizontalLine {
  double y;           // in the panel's y unit
  std::string label;  // legend entry; empty: not in the legend
};

struct Panel {
  std::string title;
  std::string x_label, y_label, y2_label;  // with units, e.g. "time [s]"
  bool log_x = false;
  std::vector<Curve> curves;  // at least one
  std::vector<HorizontalLine> horizontal_lines;
  std::optional<std::pair<double, double>> x_range;  // [min, max]; none: fit the data
  std::vector<double> x_tics;  // explicit tick positions (useful on a log axis); empty: automatic
};

struct Figure {
  std::string title;
  std::vector<Panel> panels;  // stacked top to bottom; at least one
  int width_px = 1200;
  int height_px = 0;  // 0: 300 px plus 400 px per panel
};

}  // namespace rowsim::plot
