#include "sim/world/rig_models.hpp"

#include <algorithm>
#include <stdexcept>

namespace rowsim::world {
namespace {

void addQuad(geometry::TriangleMesh& mesh, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
             const Eigen::Vector3d& c, const Eigen::Vector3d& d) {
  const auto base = static_cast<std::uint32_t>(mesh.vertices_m.size());
  mesh.vertices_m.insert(mesh.vertices_m.end(), {a, b, c, d});
  mesh.triangles.push_back({base, base + 1, base + 2});
  mesh.triangles.push_back({base, base + 2, base + 3});
}

}  // namespace

geometry::TriangleMesh vModelBoard(const std::vector<double>& v_centres_y_m, double v_width_m,
                                   double v_depth_m, const Rect& outline) {
  // The board's cross-section as a polyline in (y, z), extruded along x.
  std::vector<double> centres = v_centres_y_m;
  std::sort(centres.begin(), centres.end());
  std::vector<std::pair<double, double>> section{{outline.y_min_m, 0.0}};
  for (const double c : centres) {
    const double left = c - 0.5 * v_width_m;
    if (left < section.back().first - 1e-9) {
      throw std::invalid_argument("V-models overlap or leave the board");
    }
    if (left > section.back().first) section.emplace_back(left, 0.0);
    section.emplace_back(c, -v_depth_m);
    section.emplace_back(c + 0.5 * v_width_m, 0.0);
  }
  if (section.back().first > outline.y_max_m)
    throw std::invalid_argument("V-model leaves the board");
  section.emplace_back(outline.y_max_m, 0.0);

  geometry::TriangleMesh mesh;
  for (std::size_t i = 0; i + 1 < section.size(); ++i) {
    const auto [y0, z0] = section[i];
    const auto [y1, z1] = section[i + 1];
    addQuad(mesh, {outline.x_min_m, y0, z0}, {outline.x_max_m, y0, z0}, {outline.x_max_m, y1, z1},
            {outline.x_min_m, y1, z1});
  }
  return mesh;
}

geometry::TriangleMesh plateWithWindows(const Rect& outline, const std::vector<Rect>& windows,
                                        double z_m) {
  // Sweep along x: between consecutive window edges, the plate is the
  // outline's y span minus the windows open in that band.
  std::vector<double> xs{outline.x_min_m, outline.x_max_m};
  for (const Rect& w : windows) {
    xs.push_back(std::clamp(w.x_min_m, outline.x_min_m, outline.x_max_m));
    xs.push_back(std::clamp(w.x_max_m, outline.x_min_m, outline.x_max_m));
  }
  std::sort(xs.begin(), xs.end());
  xs.erase(std::unique(xs.begin(), xs.end()), xs.end());

  geometry::TriangleMesh mesh;
  for (std::size_t i = 0; i + 1 < xs.size(); ++i) {
    const double x0 = xs[i];
    const double x1 = xs[i + 1];
    const double mid = 0.5 * (x0 + x1);
    std::vector<std::pair<double, double>> holes;
    for (const Rect& w : windows) {
      if (w.x_min_m <= mid && mid <= w.x_max_m) holes.emplace_back(w.y_min_m, w.y_max_m);
    }
    std::sort(holes.begin(), holes.end());
    double y = outline.y_min_m;
    auto solid = [&](double y_to) {
      if (y_to > y) addQuad(mesh, {x0, y, z_m}, {x1, y, z_m}, {x1, y_to, z_m}, {x0, y_to, z_m});
    };
    for (const auto& [h0, h1] : holes) {
      solid(std::min(h0, outline.y_max_m));
      y = std::max(y, h1);
    }
    solid(outline.y_max_m);
  }
  return mesh;
}

}  // namespace rowsim::world
