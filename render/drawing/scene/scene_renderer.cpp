#include "render/drawing/scene/scene_renderer.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>

#include "render/drawing/gl/grid_mesh.hpp"
#include "render/drawing/gl/primitive_meshes.hpp"
#include "render/drawing/scene/camera_presets.hpp"
#include "sim/geometry/triangle_mesh.hpp"

namespace rowsim::render {
namespace {

constexpr Rgb kSoil{0.36f, 0.26f, 0.17f};
constexpr Rgb kSurroundingSoil{0.30f, 0.22f, 0.15f};
constexpr Rgb kCrop{0.22f, 0.50f, 0.14f};
constexpr Rgb kWeed{0.50f, 0.58f, 0.16f};
constexpr Rgb kCardboard{0.78f, 0.66f, 0.46f};
constexpr Rgb kPlate{0.88f, 0.88f, 0.84f};
constexpr Rgb kBeam{1.0f, 0.05f, 0.05f};
constexpr Rgb kBeamFan{0.75f, 0.25f, 0.25f};
constexpr Rgb kHit{1.0f, 0.85f, 0.1f};
constexpr Rgb kTargetLine{0.95f, 0.95f, 0.2f};
constexpr double kChunk_m = 1.0;        // plant render chunks along the row
constexpr double kBehind_m = 3.0;       // terrain and plants drawn this far behind the sensor
constexpr double kAhead_m = 7.0;        // and this far ahead (the chase camera sees the tractor)
constexpr double kCloseBehind_m = 0.6;  // the sensor camera's window, drawn at full resolution
constexpr double kCloseAhead_m = 0.8;
constexpr double kRebuild_m = 1.0;  // the window moves in steps of this
// The terrain window keeps every kNearDecimation-th grid sample; for the
// chase camera, from kFineAhead_m ahead of the sensor on, every
// kFarDecimation-th (a multiple of it): two thirds of the frame's triangles
// were terrain the camera sees from 5-10 m away.
constexpr int kNearDecimation = 4;
constexpr int kFarDecimation = 8;
constexpr double kFineAhead_m = 2.0;

MeshData toMeshData(const geometry::TriangleMesh& mesh) {
  MeshData out;
  out.positions_m.reserve(mesh.vertices_m.size());
  for (const auto& v : mesh.vertices_m) out.positions_m.push_back(v.cast<float>());
  for (const auto& t : mesh.triangles) out.indices.insert(out.indices.end(), {t[0], t[1], t[2]});
  computeVertexNormals(out);
  return out;
}

Eigen::Isometry3f toFloat(const Eigen::Isometry3d& X) { return X.cast<float>(); }

}  // namespace

SceneRenderer::SceneRenderer(const run::Simulation& sim, const scenario::RenderParams& params)
    : params_(params), renderer_(params.width_px, params.height_px, kSceneAntiAliasing) {
  const scenario::Scenario& s = sim.scenario();
  const model::RobotDescription implement_urdf =
      model::loadRobotDescription(s.resolve(s.implement.urdf), s.packageFolders());
  slide_joint_ = implement_urdf.joint(s.implement.slide_joint);
  sensor_link_ = s.implement.sensor_link;
  implement_ = loadVisuals(implement_urdf, slide_joint_.child);
  if (sim.stage().tractor() != nullptr) {
    tractor_ =
        loadVisuals(model::loadRobotDescription(s.resolve(s.tractor.urdf), s.packageFolders()), "");
  }

  if (const run::FieldScene* field = sim.stage().fieldScene()) {
    // The simulated strip sits in a wider field: flat soil around it, just
    // below the strip's lowest point so it never shows through.
    const field::TerrainSpec& terrain = field->terrain;
    const auto length_m = static_cast<float>(terrain.x_max_m - terrain.x_min_m);
    DrawItem surround{
        renderer_.uploadMesh(boxMesh(Eigen::Vector3f(length_m + 40.0f, 30.0f, 0.02f))),
        Eigen::Isometry3f::Identity(), kSurroundingSoil};
    surround.X_WM.translation() =
        Eigen::Vector3f(static_cast<float>(terrain.x_min_m) + 0.5f * length_m, 0.0f,
                        static_cast<float>(field->lowestSurface_m()) - 0.011f);
    props_.emplace_back(surround, nullptr);
  }
  if (const run::RigScene* rig = sim.stage().rigScene()) {
    for (const run::RigScene::Prop& prop : rig->props) {
      DrawItem item{renderer_.uploadMesh(toMeshData(prop.mesh_M)), Eigen::Isometry3f::Identity(),
                    prop.plate ? kPlate : kCardboard};
      props_.emplace_back(item, &prop.X_WM);
    }
    // A floor under the rig's board, for a sense of place.
    MeshData floor = boxMesh(Eigen::Vector3f(3.0f, 3.0f, 0.02f));
    DrawItem item{renderer_.uploadMesh(floor), Eigen::Isometry3f::Identity(),
                  Rgb{0.45f, 0.45f, 0.47f}};
    item.X_WM.translation() = Eigen::Vector3f(0.0f, 0.0f, -0.12f);
    props_.emplace_back(item, nullptr);
  }
}

std::vector<SceneRenderer::LinkVisual> SceneRenderer::loadVisuals(
    const model::RobotDescription& urdf, const std::string& moving_frame) {
  // Links below the side-shift joint ride on the implement frame.
  std::vector<std::string> riding{moving_frame};
  for (const model::Joint& joint : urdf.joints) {
    if (std::find(riding.begin(), riding.end(), joint.parent) != riding.end())
      riding.push_back(joint.child);
  }
  const bool has_implement =
      !moving_frame.empty() &&
      std::find_if(urdf.links.begin(), urdf.links.end(), [&](const model::Link& l) {
        return l.name == moving_frame;
      }) != urdf.links.end();
  std::vector<LinkVisual> out;
  for (const model::Link& link : urdf.links) {
    LinkVisual visual;
    visual.link = link.name;
    visual.X_Root_L = urdf.X_RootLink(link.name);
    visual.on_implement =
        has_implement && std::find(riding.begin(), riding.end(), link.name) != riding.end();
    visual.X_IL = visual.on_implement
                      ? Eigen::Isometry3d(urdf.X_RootLink(moving_frame).inverse() * visual.X_Root_L)
                      : Eigen::Isometry3d::Identity();
    for (const model::Shape& shape : link.visuals) {
      MeshData mesh;
      switch (shape.kind) {
        case model::Shape::Kind::Box:
          mesh = boxMesh(shape.box_size_m.cast<float>());
          break;
        case model::Shape::Kind::Cylinder:
          mesh =
              cylinderMesh(static_cast<float>(shape.radius_m), static_cast<float>(shape.length_m));
          break;
        case model::Shape::Kind::Sphere:
          mesh = sphereMesh(static_cast<float>(shape.radius_m));
          break;
        case model::Shape::Kind::Mesh: {
          geometry::TriangleMesh loaded = geometry::loadTriangleMesh(shape.mesh_file);
          for (auto& v : loaded.vertices_m) v = v.cwiseProduct(shape.mesh_scale);
          mesh = toMeshData(loaded);
          break;
        }
      }
      const Rgb colour{static_cast<float>(shape.colour.r), static_cast<float>(shape.colour.g),
                       static_cast<float>(shape.colour.b)};
      visual.parts.push_back({renderer_.uploadMesh(mesh), shape.X_LS, colour});
    }
    if (!visual.parts.empty()) out.push_back(std::move(visual));
  }
  return out;
}

void SceneRenderer::syncPlantChunks(const run::FieldScene& field) {
  for (auto it = plant_chunks_.begin(); it != plant_chunks_.end();) {
    const bool live = std::any_of(field.tiles.begin(), field.tiles.end(),
                                  [&](const field::FieldTile& t) { return t.index == it->first; });
    if (live) {
      ++it;
      continue;
    }
    for (const PlantChunk& chunk : it->second) free_meshes_.push_back(chunk.item.mesh);
    it = plant_chunks_.erase(it);
  }
  for (const field::FieldTile& tile : field.tiles) {
    if (plant_chunks_.count(tile.index) != 0) continue;
    std::map<std::pair<long, bool>, geometry::TriangleMesh> meshes;
    for (const field::Plant& plant : tile.plants) {
      const long cx = static_cast<long>(std::floor(plant.base_W.x() / kChunk_m));
      geometry::appendMesh(meshes[{cx, plant.weed}], plant.mesh_W);
    }
    std::vector<PlantChunk>& chunks = plant_chunks_[tile.index];
    for (const auto& [key, mesh] : meshes) {
      if (mesh.triangles.empty()) continue;
      const MeshData data = toMeshData(mesh);
      MeshId id;
      if (free_meshes_.empty()) {
        id = renderer_.uploadMesh(data);
      } else {
        id = free_meshes_.back();
        free_meshes_.pop_back();
        renderer_.replaceMesh(id, data);
      }
      chunks.push_back({(static_cast<double>(key.first) + 0.5) * kChunk_m,
                        DrawItem{id, Eigen::Isometry3f::Identity(), key.second ? kWeed : kCrop}});
    }
  }
}

void SceneRenderer::addTerrainWindow(const run::Simulation& sim, std::vector<DrawItem>& items) {
  const run::FieldScene* field = sim.stage().fieldScene();
  if (field == nullptr || field->tiles.empty()) return;
  const field::TerrainSpec& terrain = field->terrain;
  const bool close = params_.camera == "sensor";
  // Only the chase camera looks along the window, so that its far end is
  // small on screen: it alone gets a coarser far band.
  const bool far_band = params_.camera == "chase";
  const int decimation = close ? 1 : kNearDecimation;
  const double x_s = sim.implement().X_WS().translation().x();
  const double behind = close ? kCloseBehind_m : kBehind_m;
  const double ahead = close ? kCloseAhead_m : kAhead_m;
  // The window starts on a whole metre and a multiple of the coarsest
  // decimation (in the whole field's columns), so its samples do not
  // shimmer as it moves.
  const int alignment = far_band ? kFarDecimation : decimation;
  const double start_x = std::floor((x_s - behind) / kRebuild_m) * kRebuild_m;
  auto ix0 = static_cast<std::int64_t>(std::floor((start_x - terrain.x_min_m) / terrain.spacing_m));
  ix0 = std::max<std::int64_t>(ix0 - ix0 % alignment, 0);
  if (terrain_meshes_.empty() || ix0 != terrain_ix0_) {
    const double window_x0_m = terrain.x_min_m + static_cast<double>(ix0) * terrain.spacing_m;
    const field::HeightGrid grid =
        field->terrainBetween(window_x0_m, window_x0_m + behind + ahead + kRebuild_m);
    // The live tiles may start after the aligned column: keep the bands on
    // the alignment by skipping to the next aligned column.
    const auto grid_ix0 =
        static_cast<std::int64_t>(std::llround((grid.x0_m - terrain.x_min_m) / terrain.spacing_m));
    const int skip = static_cast<int>((alignment - grid_ix0 % alignment) % alignment);
    const int nx = grid.nx - skip;
    if (nx < 2 || grid.ny < 2) return;
    int iy0 = 0;
    int ny = grid.ny;
    if (close) {
      const double y_s = sim.implement().X_WS().translation().y();
      iy0 = std::clamp(static_cast<int>(std::floor((y_s - 0.5 - grid.y0_m) / grid.spacing_m)), 0,
                       grid.ny - 2);
      ny = std::min(static_cast<int>(1.0 / grid.spacing_m), grid.ny - iy0);
    }
    // Columns [first, first + count) of the window, as a grid view.
    const auto columns = [&](int first, int count) {
      HeightGridView<float> view;
      view.heights_m = grid.z_m.data() + static_cast<std::size_t>(iy0) * grid.nx + skip + first;
      view.nx = count;
      view.ny = ny;
      view.row_stride = grid.nx;
      view.origin_m = Eigen::Vector2d(grid.x0_m + (skip + first) * grid.spacing_m,
                                      grid.y0_m + iy0 * grid.spacing_m);
      view.spacing_x_m = grid.spacing_m;
      view.spacing_y_m = grid.spacing_m;
      return view;
    };
    std::vector<MeshData> bands;
    // The near band ends kFineAhead_m ahead of the window's sensor position,
    // on a far-band sample; the far band starts one coarse cell earlier, so
    // the two overlap and no crack between their edges can show.
    int near_count = nx;
    if (far_band) {
      const int split =
          (static_cast<int>((behind + kFineAhead_m) / grid.spacing_m) / kFarDecimation) *
          kFarDecimation;
      if (split + kFarDecimation < nx) near_count = split + 1;
    }
    bands.push_back(gridMesh(columns(0, near_count), decimation));
    if (near_count < nx) {
      const int far_first = near_count - 1 - kFarDecimation;
      bands.push_back(gridMesh(columns(far_first, nx - far_first), kFarDecimation));
    }
    for (std::size_t i = 0; i < bands.size(); ++i) {
      if (i < terrain_meshes_.size()) {
        renderer_.replaceMesh(terrain_meshes_[i], bands[i]);
      } else {
        terrain_meshes_.push_back(renderer_.uploadMesh(bands[i]));
      }
    }
    terrain_bands_ = bands.size();
    terrain_ix0_ = ix0;
  }
  for (std::size_t i = 0; i < terrain_bands_; ++i) {
    items.push_back({terrain_meshes_[i], Eigen::Isometry3f::Identity(), kSoil});
  }
  syncPlantChunks(*field);
  for (const auto& [index, chunks] : plant_chunks_) {
    for (const PlantChunk& chunk : chunks) {
      if (chunk.x_centre_m > x_s - behind - kChunk_m && chunk.x_centre_m < x_s + ahead + kChunk_m)
        items.push_back(chunk.item);
    }
  }
}

void SceneRenderer::addMachine(const run::Simulation& sim, std::vector<DrawItem>& items) const {
  auto add = [&items](const LinkVisual& link, const Eigen::Isometry3d& X_WL) {
    for (const Part& part : link.parts)
      items.push_back({part.mesh, toFloat(X_WL * part.X_LV), part.colour});
  };
  if (const world::Tractor* tractor = sim.stage().tractor()) {
    const Eigen::Isometry3d X_W_Root = tractor->X_WC() * tractor->X_C_Root();
    for (const LinkVisual& link : tractor_) {
      Eigen::Isometry3d X_WL = X_W_Root * link.X_Root_L;
      for (int i = 0; i < 4; ++i) {
        if (link.link == tractor->wheelLink(i)) X_WL = tractor->X_W_wheel(i);
      }
      add(link, X_WL);
    }
  }
  // Implement: links under the slide move with the implement frame; the
  // slide frame (the root) stays with the carrier; the sensor is where the
  // simulation mounted it.
  const world::Implement& implement = sim.implement();
  const Eigen::Isometry3d X_WI = implement.X_WI();
  const Eigen::Isometry3d X_IF =
      Eigen::Translation3d(-slide_joint_.axis_J * implement.slidePosition_m()) *
      slide_joint_.X_PJ.inverse();
  const Eigen::Isometry3d X_WF = X_WI * X_IF;
  for (const LinkVisual& link : implement_) {
    if (link.link == sensor_link_) {
      add(link, implement.X_WS());
    } else if (link.on_implement) {
      add(link, X_WI * link.X_IL);
    } else {
      add(link, X_WF * link.X_Root_L);
    }
  }
}

void SceneRenderer::addLaser(const run::Simulation& sim, std::vector<LineSegment>& lines,
                             std::vector<Marker>& markers) const {
  // The face being swept: its hits so far, a faint fan of its beams, and
  // the beam of this instant in full colour.
  const auto& samples = sim.scanner().current().samples;
  for (const auto& sample : samples) {
    if (sample.valid) markers.push_back({sample.hit_W.cast<float>(), kHit});
    lines.push_back({sample.origin_W.cast<float>(), sample.hit_W.cast<float>(), kBeamFan});
  }
  if (!samples.empty()) {
    lines.push_back(
        {samples.back().origin_W.cast<float>(), samples.back().hit_W.cast<float>(), kBeam});
  }
  if (const run::FieldScene* field = sim.stage().fieldScene()) {
    // The target line on the soil, a few metres each way.
    const double x_s = sim.implement().X_WS().translation().x();
    for (double x = x_s - 2.0; x < x_s + 4.0; x += 0.25) {
      const double z0 = field->heightAt(x, field->line.y_m(x)) + 0.004;
      const double z1 = field->heightAt(x + 0.25, field->line.y_m(x + 0.25)) + 0.004;
      // The groove itself is the line.
      if (sim.scenario().field.target == scenario::FieldTarget::kGroove) break;
      lines.push_back(
          {Eigen::Vector3f(float(x), float(field->line.y_m(x)), float(z0)),
           Eigen::Vector3f(float(x + 0.25), float(field->line.y_m(x + 0.25)), float(z1)),
           kTargetLine});
    }
  }
}

void SceneRenderer::draw(const run::Simulation& sim) {
  const auto start = std::chrono::steady_clock::now();
  std::vector<DrawItem> items;
  std::vector<LineSegment> lines;
  std::vector<Marker> markers;
  addTerrainWindow(sim, items);
  for (const auto& [item, X_WM] : props_) {
    DrawItem posed = item;
    if (X_WM != nullptr) posed.X_WM = toFloat(*X_WM);
    items.push_back(posed);
  }
  addMachine(sim, items);
  addLaser(sim, lines, markers);
  Lighting lighting;
  // A low sun from the front left brings out the soil's relief and the groove.
  lighting.sun_direction_W = Eigen::Vector3f(0.5f, 0.6f, 0.6f).normalized();
  const Camera camera = presetCamera(params_, sim.implement().X_WS());
  assembly_s_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  renderer_.render(items, lines, markers, camera, lighting);
}

}  // namespace rowsim::render
