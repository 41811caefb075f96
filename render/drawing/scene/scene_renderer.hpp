#pragma once
// Draws a run's world at the current instant: terrain (a window around the
// sensor, decimated), plants as their meshes, the tractor and the implement
// from their URDF visuals (the slide's displacement shows as the implement's
// offset), the target line, and the laser's current face (beam and hits).
// It reads the simulation and never changes it.

#include <Eigen/Geometry>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "render/drawing/gl/offscreen_renderer.hpp"
#include "sim/model/robot_description.hpp"
#include "sim/run/simulation.hpp"

namespace rowsim::render {

// A scene frame's anti-aliasing: FXAA, at about a quarter of the cost of 4x
// multisampling on llvmpipe (docs/performance.md).
inline constexpr AntiAliasing kSceneAntiAliasing = AntiAliasing::kFxaa;

class SceneRenderer {
 public:
  SceneRenderer(const run::Simulation& sim, const scenario::RenderParams& params);

  // Renders the simulation's current state with the scenario's camera.
  void draw(const run::Simulation& sim);
  // The last draw's wall time for building the scene (the terrain window,
  // posing the parts) [s], and the renderer's own stages.
  double lastAssembly_s() const { return assembly_s_; }
  const FrameTimes& lastFrameTimes() const { return renderer_.lastFrameTimes(); }
  const std::vector<std::uint8_t>& rgb() const { return renderer_.rgb(); }
  int width() const { return renderer_.width(); }
  int height() const { return renderer_.height(); }

 private:
  struct Part {
    MeshId mesh;
    Eigen::Isometry3d X_LV;  // visual in its link's frame
    Rgb colour;
  };
  struct LinkVisual {
    std::string link;
    Eigen::Isometry3d X_Root_L;  // link in the model's root frame at zero joint positions
    bool on_implement = false;   // below the side-shift joint: moves with the implement frame
    Eigen::Isometry3d X_IL;      // link in the implement frame (when on_implement)
    std::vector<Part> parts;
  };

  // `moving_frame`: the link the implement's slide moves (its visuals and
  // those below it ride on it); empty for the tractor.
  std::vector<LinkVisual> loadVisuals(const model::RobotDescription& urdf,
                                      const std::string& moving_frame);
  void addTerrainWindow(const run::Simulation& sim, std::vector<DrawItem>& items);
  // Uploads the plant chunks of tiles the stage has made since the last
  // frame and frees those of tiles it has dropped (their meshes are reused).
  void syncPlantChunks(const run::FieldScene& field);
  void addMachine(const run::Simulation& sim, std::vector<DrawItem>& items) const;
  void addLaser(const run::Simulation& sim, std::vector<LineSegment>& lines,
                std::vector<Marker>& markers) const;

  scenario::RenderParams params_;
  OffscreenRenderer renderer_;
  std::vector<LinkVisual> tractor_;
  std::vector<LinkVisual> implement_;
  model::Joint slide_joint_;
  std::string sensor_link_;  // the implement's sensor link, drawn where the simulation mounts it
  struct PlantChunk {
    double x_centre_m;  // the chunk's x centre [m, world]
    DrawItem item;
  };
  std::map<std::int64_t, std::vector<PlantChunk>> plant_chunks_;  // by field tile index
  std::vector<MeshId> free_meshes_;  // meshes of dropped tiles' chunks, to be replaced
  // Rig props, posed by the rig stage's X_WM (the prop's frame M in the
  // world), and fixed scenery (null pose).
  std::vector<std::pair<DrawItem, const Eigen::Isometry3d*>> props_;
  std::vector<MeshId> terrain_meshes_;  // the terrain window's bands, near to far
  std::size_t terrain_bands_ = 0;       // how many of them the current window uses
  std::int64_t terrain_ix0_ = -1;       // first grid column of the current terrain window
  double assembly_s_ = 0;
};

}  // namespace rowsim::render
