#include "render/reports/plot/gnuplot_script.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "render/reports/plot/decimation.hpp"

namespace rowsim::plot {
namespace {

// Colour-blind-safe default colours (Okabe and Ito), darkest first so that
// the first curve of a panel reads well as a thin line.
constexpr std::array<const char*, 7> kPalette{"#0072b2", "#d55e00", "#009e73", "#cc79a7",
                                              "#e69f00", "#56b4e9", "#000000"};
constexpr const char* kReferenceLineColour = "#555555";
constexpr const char* kFont = "DejaVu Sans,12";
constexpr int kAutoHeightBasePx = 300;
constexpr int kAutoHeightPerPanelPx = 400;

std::string where(std::size_t panel, std::size_t curve) {
  return "rowsim::plot: panel " + std::to_string(panel) + ", curve " + std::to_string(curve);
}

bool isHexColour(const std::string& colour) {
  if (colour.size() != 7 || colour[0] != '#') return false;
  for (std::size_t i = 1; i < colour.size(); ++i) {
    if (!std::isxdigit(static_cast<unsigned char>(colour[i]))) return false;
  }
  return true;
}

// Shortest text that reads back as the same double; gnuplot reads "NaN" as
// a missing point, which breaks the line there.
std::string number(double value) {
  if (!std::isfinite(value)) return "NaN";
  std::array<char, 32> buffer{};
  std::snprintf(buffer.data(), buffer.size(), "%.10g", value);
  return buffer.data();
}

std::string blockName(std::size_t panel, std::size_t curve) {
  return "$p" + std::to_string(panel) + "c" + std::to_string(curve);
}

int pointType(Curve::Marker marker) {
  switch (marker) {
    case Curve::Marker::Circle:
      return 7;  // filled circle
    case Curve::Marker::Square:
      return 5;  // filled square
    case Curve::Marker::Triangle:
      return 9;  // filled triangle
    case Curve::Marker::Diamond:
      return 13;  // filled diamond
    case Curve::Marker::OpenCircle:
      return 6;
    case Curve::Marker::OpenSquare:
      return 4;
    case Curve::Marker::OpenTriangle:
      return 8;
    case Curve::Marker::OpenDiamond:
      return 12;
    case Curve::Marker::Cross:
      return 2;  // x
    case Curve::Marker::Auto:
      break;
  }
  return 0;
}

std::string withClause(const Curve& curve, std::size_t index) {
  std::ostringstream out;
  switch (curve.style) {
    case Curve::Style::Lines:
      out << "with lines";
      break;
    case Curve::Style::Points:
      out << "with points";
      break;
    case Curve::Style::LinesPoints:
      out << "with linespoints";
      break;
    case Curve::Style::Steps:
      out << "with steps";
      break;
  }
  const std::string colour =
      curve.colour.empty() ? kPalette[index % kPalette.size()] : curve.colour;
  out << " lw " << number(curve.line_width) << " lc rgb '" << colour << "'";
  if (curve.dashed) out << " dt 2";
  const bool has_points =
      curve.style == Curve::Style::Points || curve.style == Curve::Style::LinesPoints;
  if (has_points) {
    if (curve.marker != Curve::Marker::Auto) out << " pt " << pointType(curve.marker);
    out << " ps " << number(curve.point_size);
  }
  return out.str();
}

// The samples of a curve worth sending: long lines on a linear axis are
// thinned to their envelope at twice the figure's pixel resolution (see
// envelopeIndices); markers and log axes are sent whole.
std::vector<std::size_t> drawnIndices(const Figure& figure, const Panel& panel,
                                      const Curve& curve) {
  const bool thinnable =
      !panel.log_x && (curve.style == Curve::Style::Lines || curve.style == Curve::Style::Steps);
  const auto [lo, hi] = std::minmax_element(curve.x.begin(), curve.x.end());
  const double extent = panel.x_range ? panel.x_range->second - panel.x_range->first : *hi - *lo;
  const double bucket_width = thinnable ? extent / (2.0 * figure.width_px) : 0.0;
  return envelopeIndices(curve.x, curve.y, bucket_width);
}

void writeDataBlocks(const Figure& figure, std::ostringstream& script) {
  for (std::size_t p = 0; p < figure.panels.size(); ++p) {
    const Panel& panel = figure.panels[p];
    for (std::size_t c = 0; c < panel.curves.size(); ++c) {
      const Curve& curve = panel.curves[c];
      script << blockName(p, c) << " << EOD\n";
      for (const std::size_t i : drawnIndices(figure, panel, curve)) {
        script << number(curve.x[i]) << ' ' << number(curve.y[i]) << '\n';
      }
      script << "EOD\n";
    }
  }
}

bool hasLegendEntries(const Panel& panel) {
  for (const Curve& curve : panel.curves) {
    if (!curve.label.empty()) return true;
  }
  for (const HorizontalLine& line : panel.horizontal_lines) {
    if (!line.label.empty()) return true;
  }
  return false;
}

bool anyRightAxis(const Figure& figure) {
  for (const Panel& panel : figure.panels) {
    for (const Curve& curve : panel.curves) {
      if (curve.right_axis) return true;
    }
  }
  return false;
}

void writePanel(const Panel& panel, std::size_t p, std::ostringstream& script) {
  // Below the plot the legend hides no data; without entries gnuplot would
  // still draw an empty box.
  if (hasLegendEntries(panel)) {
    // `height 1` leaves a line between the x label and the box, which
    // gnuplot otherwise lets touch.
    script << "set key bmargin center horizontal Left reverse box lc rgb '#bbbbbb' "
              "samplen 3 width 1 height 1\n";
  } else {
    script << "unset key\n";
  }
  script << "set title " << gnuplotQuoted(panel.title) << "\n"
         << "set xlabel " << gnuplotQuoted(panel.x_label)
         << (hasLegendEntries(panel) ? " . \"\\n\"" : "") << "\n"
         << "set ylabel " << gnuplotQuoted(panel.y_label) << "\n";
  if (panel.log_x) {
    script << "set logscale x 10\n";
  } else {
    script << "unset logscale x\n";
  }
  if (panel.x_range) {
    script << "set xrange [" << number(panel.x_range->first) << ":" << number(panel.x_range->second)
           << "]\n";
  } else {
    script << "set xrange [*:*]\n";
  }
  if (panel.x_tics.empty()) {
    script << "set xtics autofreq\n";
  } else {
    script << "set xtics (";
    for (std::size_t i = 0; i < panel.x_tics.size(); ++i) {
      script << (i ? ", " : "") << number(panel.x_tics[i]);
    }
    script << ")\n";
  }
  bool right_axis = false;
  for (const Curve& curve : panel.curves) right_axis = right_axis || curve.right_axis;
  if (right_axis) {
    script << "set ytics nomirror\nset y2tics\nset y2label " << gnuplotQuoted(panel.y2_label)
           << "\n";
  } else {
    script << "set ytics mirror\nunset y2tics\nunset y2label\n";
  }

  script << "plot ";
  for (std::size_t c = 0; c < panel.curves.size(); ++c) {
    const Curve& curve = panel.curves[c];
    script << (c ? ", \\\n     " : "") << blockName(p, c) << " using 1:2 "
           << (curve.right_axis ? "axes x1y2 " : "axes x1y1 ") << withClause(curve, c)
           << (curve.label.empty() ? " notitle" : " title " + gnuplotQuoted(curve.label));
  }
  for (const HorizontalLine& line : panel.horizontal_lines) {
    script << ", \\\n     " << number(line.y) << " axes x1y1 with lines lw 1.2 dt 3 lc rgb '"
           << kReferenceLineColour << "'"
           << (line.label.empty() ? " notitle" : " title " + gnuplotQuoted(line.label));
  }
  script << "\n";
}

void writePlot(const Figure& figure, std::ostringstream& script) {
  // Equal margins in every panel keep the stacked x axes aligned.
  script << "set lmargin 12\nset rmargin " << (anyRightAxis(figure) ? 12 : 4) << "\n"
         << "set multiplot layout " << figure.panels.size() << ",1 title "
         << gnuplotQuoted(figure.title) << " font ',15'\n";
  for (std::size_t p = 0; p < figure.panels.size(); ++p) {
    writePanel(figure.panels[p], p, script);
  }
  script << "unset multiplot\nset output\n";
}

}  // namespace

std::string gnuplotQuoted(const std::string& text) {
  std::string quoted = "'";
  for (const char ch : text) {
    if (ch == '\'') {
      quoted += "''";
    } else if (ch == '\n' || ch == '\r') {
      quoted += ' ';
    } else {
      quoted += ch;
    }
  }
  return quoted + "'";
}

int figureHeightPx(const Figure& figure) {
  if (figure.height_px > 0) return figure.height_px;
  return kAutoHeightBasePx + kAutoHeightPerPanelPx * static_cast<int>(figure.panels.size());
}

void validateFigure(const Figure& figure) {
  if (figure.panels.empty()) throw std::invalid_argument("rowsim::plot: a figure needs a panel");
  if (figure.width_px <= 0 || figure.height_px < 0) {
    throw std::invalid_argument("rowsim::plot: figure size must be positive (height 0: automatic)");
  }
  for (std::size_t p = 0; p < figure.panels.size(); ++p) {
    const Panel& panel = figure.panels[p];
    if (panel.curves.empty()) {
      throw std::invalid_argument("rowsim::plot: panel " + std::to_string(p) + " (" + panel.title +
                                  ") has no curves");
    }
    if (panel.x_range &&
        !(std::isfinite(panel.x_range->first) && std::isfinite(panel.x_range->second) &&
          panel.x_range->first < panel.x_range->second)) {
      throw std::invalid_argument("rowsim::plot: panel " + std::to_string(p) +
                                  " has an empty or non-finite x range");
    }
    for (const HorizontalLine& line : panel.horizontal_lines) {
      if (!std::isfinite(line.y)) {
        throw std::invalid_argument("rowsim::plot: panel " + std::to_string(p) +
                                    " has a non-finite horizontal line");
      }
    }
    // gnuplot gives up on a plot in which no point is defined.
    const bool drawable = std::any_of(panel.curves.begin(), panel.curves.end(), [](const Curve& c) {
      return std::any_of(c.y.begin(), c.y.end(), [](double y) { return std::isfinite(y); });
    });
    if (!drawable) {
      throw std::invalid_argument("rowsim::plot: panel " + std::to_string(p) + " (" + panel.title +
                                  ") has no finite y value to draw");
    }
    for (std::size_t c = 0; c < panel.curves.size(); ++c) {
      const Curve& curve = panel.curves[c];
      const std::string at = where(p, c) + " (" + curve.label + ")";
      if (curve.x.empty() || curve.x.size() != curve.y.size()) {
        throw std::invalid_argument(at + ": x and y need the same, non-zero number of values (" +
                                    std::to_string(curve.x.size()) + " and " +
                                    std::to_string(curve.y.size()) + ")");
      }
      for (const double x : curve.x) {
        if (!std::isfinite(x) || (panel.log_x && !(x > 0.0))) {
          throw std::invalid_argument(
              at + ": x values must be finite" +
              std::string(panel.log_x ? " and positive on a log axis" : ""));
        }
      }
      if (!curve.colour.empty() && !isHexColour(curve.colour)) {
        throw std::invalid_argument(at + ": colour must be \"#rrggbb\", got \"" + curve.colour +
                                    "\"");
      }
      if (!(curve.line_width > 0.0) || !(curve.point_size > 0.0)) {
        throw std::invalid_argument(at + ": line width and point size must be positive");
      }
    }
  }
}

std::string gnuplotScript(const Figure& figure, const std::filesystem::path& png_path,
                          const std::filesystem::path& svg_path) {
  validateFigure(figure);
  const std::string size =
      std::to_string(figure.width_px) + "," + std::to_string(figureHeightPx(figure));
  std::ostringstream script;
  script << "set encoding utf8\n";
  writeDataBlocks(figure, script);
  // The offsets keep a curve that runs along its extreme (a target held at
  // 100 mm, a voltage of 0 V) off the frame, where it could not be seen.
  script << "set grid xtics ytics mxtics lc rgb '#dddddd'\n"
         << "set offsets 0, 0, graph 0.05, graph 0.05\n";
  script << "set terminal pngcairo size " << size << " noenhanced font '" << kFont
         << "' background '#ffffff'\n"
         << "set output " << gnuplotQuoted(png_path.string()) << "\n";
  writePlot(figure, script);
  script << "set terminal svg size " << size << " dynamic noenhanced font '" << kFont
         << "' background '#ffffff'\n"
         << "set output " << gnuplotQuoted(svg_path.string()) << "\n";
  writePlot(figure, script);
  return script.str();
}

}  // namespace rowsim::plot
