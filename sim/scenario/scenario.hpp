#pragma once
// A scenario: everything that defines one rowsim run. Plain parameter structs
// with the defaults of the real system (docs/scenarios.md documents every key,
// docs/calibration.md the calibrated ones). The keys, units, ranges and docs
// are declared once, in schema.cpp; this header holds the values only.
//
// Frames: world W, x forward along the row, y to the left, z up; lateral
// positions are positive to the left of travel, as in the thesis.

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "sim/field/soybean_stage.hpp"
#include "sim/scenario/run_kinds.hpp"

namespace rowsim::scenario {

// The simulation itself.
struct SimParams {
  SimType type = SimType::kField;  // field: tractor drives a row; rig: indoor test rig
  std::uint64_t seed = 1;          // master seed; every random stream derives from it
  double physics_rate_hz = 500;    // fixed Bullet step rate [Hz] (docs/performance.md)
  int solver_iterations =
      5;  // Bullet's constraint-solver iterations per step [-] (docs/performance.md)
  double trace_rate_hz = 100;      // rate of trace.csv rows [Hz]
  double station_spacing_m = 0.2;  // metric stations along the travel [m] (the thesis's 0.2 m)
  bool realtime = false;           // pace simulated time to the wall clock (hardware in the loop)
};

// The columns of field.plants_csv: required, and optional.
inline const std::vector<std::string> kSurveyedPlantColumns = {"x_m", "y_m"};
inline const std::vector<std::string> kSurveyedPlantOptionalColumns = {"height_mm", "leaf_width_mm",
                                                                       "trifoliates"};

// The field: soil, the line-marker groove or the soybean rows.
struct FieldParams {
  FieldTarget target = FieldTarget::kRow;  // groove (line-marker trace) or row (soybean)
  double length_m = 30;                    // terrain length along x [m]
  double width_m = 2.4;                    // terrain width across y, centred on the target line [m]
  double grid_mm = 5;                      // terrain grid spacing in x and y [mm]
  // A measured digital elevation model (GeoTIFF or any GDAL raster, a
  // projected CRS in metres) the soil lies on; empty: flat. The world
  // origin's place in the raster's CRS, and the row's azimuth there.
  std::string terrain;
  double terrain_origin_x_m = 0;         // easting of world (0, 0) [m, raster CRS]
  double terrain_origin_y_m = 0;         // northing of world (0, 0) [m, raster CRS]
  double terrain_heading_deg = 0;        // azimuth of world +x, clockwise from grid north [deg]
  double roughness_rms_mm = 8;           // harrowed soil height RMS [mm]
  double roughness_correlation_mm = 60;  // harrowed soil correlation length [mm]
  double groove_width_mm = 60;           // V-groove opening [mm]
  double groove_depth_mm = 70;           // V-groove depth [mm]
  // The ragged groove (sim/field/terrain.hpp, docs/models.md): RMS of each
  // rim's break-off [mm] and its correlation along the row [mm]; RMS of the
  // cross-section's shift off the disc's path [mm] and its correlation [m];
  // RMS of the loose soil fallen to the bottom [mm].
  // Defaults: docs/calibration.md (crumble and fill class figures of
  // rotary-harrowed clods; the shift and its correlation fitted to table 6.3).
  double groove_crumble_mm = 8;
  double groove_crumble_correlation_mm = 60;
  double groove_shift_mm = 10;
  double groove_shift_correlation_m = 3.0;
  double groove_fill_mm = 5;
  double meander_amplitude_mm = 0;   // target line meander amplitude [mm]
  double meander_wavelength_m = 12;  // target line meander wavelength [m]
  std::string line_csv;  // surveyed target line: CSV (x_m, y_m) [m, world]; replaces the meander
  double row_spacing_mm = 600;          // soybean row spacing [mm]
  int row_count = 3;                    // rows: the target row and its neighbours
  double plant_spacing_mm = 100;        // along-row plant spacing [mm]
  double plant_scatter_along_mm = 20;   // std-dev of plant position along the row [mm]
  double plant_scatter_across_mm = 10;  // std-dev of plant position across the row [mm]
  double gap_probability = 0.05;        // fraction of missing plants [-]
  double plant_height_mm = 60;          // mean plant height [mm]
  double leaf_width_mm = 100;           // mean canopy (leaf span) width [mm]
  double plant_size_variation = 0.15;   // relative std-dev of plant size [-]
  field::SoybeanStage plant_stage = field::SoybeanStage::kV1;  // vegetative stage of the rows
  double plant_stage_spread = 0.4;  // share of plants a stage behind or ahead of it [-]
  double weeds_per_m2 = 0;          // weeds between the rows [1/m^2]
  std::string plants_csv;  // surveyed crop plants: CSV x_m, y_m [m, world], optionally height_mm,
                           // leaf_width_mm, trifoliates; replace the generated rows
  std::string leaflet_mesh = "models/plants/soybean_leaflet.obj";  // plant template mesh
};

// The tractor and how it is driven.
struct TractorParams {
  std::string urdf = "models/tractor/kubota_zl1_33.urdf";
  double speed_m_s = 1.0;        // travel speed [m/s]
  double run_length_m = 20;      // measured run length [m] (about 20 m in the thesis)
  double run_up_m = 3;           // distance driven before the measured run starts [m]
  double max_steer_deg = 35;     // front wheel steering limit [deg]
  double steer_rate_deg_s = 40;  // steering wheel speed limit as a front wheel rate [deg/s]
  // The URDF's links in rowsim's roles (docs/models.md); lists are ','-separated.
  std::string chassis_link = "chassis";  // the body: its inertial; frame x forward, y left, z up
  std::string wheel_links =              // front-left, front-right, rear-left, rear-right
      "wheel_front_left, wheel_front_right, wheel_rear_left, wheel_rear_right";
  std::string steered_wheels;        // of wheel_links; empty: the front pair
  std::string hitch_link = "hitch";  // the lower-link hitch point
  std::string hitch_xyz_m;  // "x, y, z" in the chassis link's frame [m]: instead of hitch_link
};

// The driver: a person steering along the row, weaving as people do.
struct DriverParams {
  DriverMode mode = DriverMode::kWeave;  // a seeded human weave, or replay track_csv
  double weave_rms_mm = 50;              // RMS of the intended lateral path about the row [mm]
  double weave_correlation_m = 4;        // correlation length of the weave along travel [m]
  double drift_fraction = 0.5;           // share of the weave's variance in the slow drift [-]
  double lookahead_m = 2.5;              // preview distance of the driver's aim point [m]
  double reaction_time_s = 0.3;          // delay between seeing and steering [s]
  std::string track_csv;                 // replay: CSV (distance_m, lateral_offset_m)
};

// The implement on the hydraulic side-shift slide.
struct ImplementParams {
  std::string urdf = "models/implement/side_shift_implement.urdf";
  double stroke_mm = 150;             // slide end stops at +-stroke [mm]
  double soil_drag_n_s_per_m = 2000;  // lateral drag of the tines in soil [N s/m]
  // Friction of the slide's guides and the cylinder's seals (docs/models.md).
  double slide_coulomb_n = 300;           // while sliding [N]
  double slide_static_n = 450;            // to break away from rest [N]
  double slide_viscous_n_s_per_m = 2000;  // seals' viscous drag [N s/m]
  // The URDF's joint and link in rowsim's roles (docs/models.md).
  std::string slide_joint = "side_shift";    // prismatic, from the root (hitch frame)
  std::string sensor_link = "laser_sensor";  // the crop-row sensor on the moving frame
};

// The hydraulic valve and cylinder.
struct HydraulicsParams {
  double dead_time_s = 0.057;  // command -> spool moving: amplifier, solenoid current rise [s]
  double spool_time_constant_s = 0.0;  // optional first-order spool lag [s]
  double spool_hysteresis_v = 0.4;     // width of the solenoid's hysteresis loop [V]
  double spool_slew_v_per_s = 130;     // fastest spool travel, as command voltage per second [V/s]
  double speed_per_volt_mm_s = 25;     // cylinder speed per volt in the linear region [mm/s/V]
  double v_min_v = 1.0;    // least |voltage| the controller outputs: the linear range's start [V]
  double opening_v = 1.0;  // a command from rest passes flow from this |voltage| on [V]
  double v_max_v = 8.0;    // linear region ends; speed saturates above [V]
  double rated_flow_l_min = 8.0;    // the valve's rated flow: caps the cylinder speed [L/min]
  double relief_pressure_mpa = 14;  // relief valve setting [MPa]
  double bore_mm = 40;              // cylinder bore [mm]
  double rod_mm = 22;               // piston rod diameter [mm]
  double bulk_modulus_mpa = 700;    // effective: oil, hose walls, entrained air [MPa]
  double line_volume_cm3 = 32;      // oil in the hose to each cylinder port [cm^3]
};

// The laser crop-row sensor: displacement sensor + rotating polygon mirror.
struct SensorParams {
  double mirror_rpm = 140;          // polygon mirror speed [rpm]
  int mirror_faces = 6;             // polygon mirror faces [-]
  double mirror_inradius_mm = 25;   // polygon mirror inradius (axis to face) [mm]
  double sample_rate_hz = 2000;     // laser displacement sensor sampling rate [Hz]
  double scan_half_angle_deg = 28;  // beam angle from vertical where the housing window ends [deg]
  double range_min_mm = 250;        // measuring range of the displacement sensor [mm]
  double range_max_mm = 750;
  double range_noise_mm = 1.0;   // range noise std-dev [mm]
  double mount_height_mm = 400;  // mirror axis above the soil [mm]
  std::optional<double>
      lateral_offset_mm;  // sensor left of the frame centre [mm]; default 0 groove, 300 row
};

// The controller: built-in rowguide or a plugin library, and its settings.
struct ControllerParams {
  std::string library;  // empty: built-in rowguide; else a .so implementing rowguide.h
  std::string transport =
      "in-process";               // in-process, isolate, exec or connect (docs/cosim-protocol.md)
  std::string command;            // exec: the controller's command line, split like a shell would
  std::string address;            // connect: HOST:PORT of a controller listening on TCP
  double reply_timeout_s = 5;     // wall time a wire controller has for any reply [s]
  double startup_timeout_s = 10;  // wall time it has to start (connect) and answer the hello [s]
  int moving_average = 3;         // faces averaged [-]
  double deadband_mm = 10;        // dead band half-width [mm]
  double gain_v_per_mm = 0.06;    // proportional gain [V/mm]
  std::string extra;              // further key=value;... config passed through to the controller
};

// The indoor test rig (type: rig).
struct RigParams {
  RigMotion motion = RigMotion::kStep;    // step, crank or trajectory
  RigTarget target = RigTarget::kVModel;  // what lies under the sensor: V-model or crop model
  double duration_s = 6;                  // simulated time [s]
  double step_mm = 60;                    // step distance (sliding plate) [mm]
  double step_time_s = 1.0;               // when the plate is pulled [s]
  double plate_speed_m_s = 0.4;           // speed of the sliding plate as pulled by hand [m/s]
  double crank_amplitude_mm = 75;         // half of the full 150 mm crank stroke [mm]
  double frequency_hz = 0.1;              // crank frequency [Hz]
  double settle_cycles = 1;               // crank cycles skipped before analysis [-]
  int cycles = 3;                         // crank cycles analysed [-]
  std::string trajectory_csv;             // trajectory: CSV (t_s, target_y_m)
  double v_model_width_mm = 60;           // V-model opening [mm]
  double v_model_depth_mm = 70;           // V-model depth [mm]
};

// Offscreen rendering, when asked for.
struct RenderParams {
  bool enabled = false;
  std::string camera = "chase";  // chase, top, sensor, side
  int width_px = 1280;
  int height_px = 720;
  int fps = 30;                  // video frames per simulated second [1/s]
  double still_interval_s = 2;   // a PNG still every this many simulated seconds
  bool every_frame_png = false;  // also write every video frame as PNG
  // Optional camera placement overriding the preset: eye and look-at point
  // relative to the laser sensor, along the machine's heading (x forward,
  // y left, z up) [m]; vertical field of view [deg].
  std::optional<double> eye_offset_x_m, eye_offset_y_m, eye_offset_z_m;
  std::optional<double> look_offset_x_m, look_offset_y_m, look_offset_z_m;
  std::optional<double> fov_deg;
};

// Where the models' files are found.
struct ModelsParams {
  // ROS-style package path: folders separated by ':', each resolved as a
  // scenario path; a URDF's package://NAME/REST mesh is REST in NAME under
  // the first folder holding a folder NAME.
  std::string package_path;
};

// A bound on a metric that the run must meet.
struct Expectation {
  std::optional<double> min;
  std::optional<double> max;
};

struct Scenario {
  std::string name = "default";
  std::string description;
  SimParams sim;
  FieldParams field;
  TractorParams tractor;
  DriverParams driver;
  ImplementParams implement;
  HydraulicsParams hydraulics;
  SensorParams sensor;
  ControllerParams controller;
  RigParams rig;
  RenderParams render;
  ModelsParams models;
  std::map<std::string, Expectation> expect;  // metric name -> bound
  std::filesystem::path source;               // file it came from (empty: built-in)
  std::filesystem::path base_dir;             // relative paths in the scenario resolve here

  // A path named in the scenario, resolved: absolute stays, relative is
  // tried against the scenario's folder, then the repository's root.
  std::filesystem::path resolve(const std::string& path) const;
  // models.package_path's folders, resolved as paths, absolute, in order.
  std::vector<std::filesystem::path> packageFolders() const;
  // Sensor offset left of the implement frame centre [m], with the
  // target-dependent default filled in.
  double sensorLateralOffset_m() const;
  // The run kind of the metric table: field, or the rig's motion.
  metrics::RunKind runKind() const { return scenario::runKind(sim.type, rig.motion); }
};

}  // namespace rowsim::scenario
