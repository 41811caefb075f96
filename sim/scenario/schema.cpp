#include "sim/scenario/schema.hpp"

namespace rowsim::scenario {
namespace {

#define ROWSIM_KEY(name, member, unit, lo, hi, doc)                                \
  KeySpec {                                                                        \
    name, unit, lo, hi, {}, doc, [](Scenario& s) -> ValueRef { return &s.member; } \
  }
#define ROWSIM_CHOICE(name, member, choices, doc)                                    \
  KeySpec {                                                                          \
    name, "-", 0, 0, choices, doc, [](Scenario& s) -> ValueRef { return &s.member; } \
  }

std::vector<KeySpec> makeKeys() {
  return {
      ROWSIM_KEY("name", name, "-", 0, 0, "scenario name, used in reports"),
      ROWSIM_KEY("description", description, "-", 0, 0, "free text"),
      ROWSIM_CHOICE("sim.type", sim.type, kSimTypeNames,
                    "field: the tractor drives a row; rig: the indoor test rig"),
      ROWSIM_KEY("sim.seed", sim.seed, "-", 0, 1.8e19, "master seed of every random stream"),
      ROWSIM_KEY("sim.physics_rate_hz", sim.physics_rate_hz, "Hz", 200, 10000,
                 "fixed Bullet step rate"),
      ROWSIM_KEY("sim.solver_iterations", sim.solver_iterations, "-", 4, 200,
                 "Bullet constraint-solver iterations per step (docs/performance.md)"),
      ROWSIM_KEY("sim.trace_rate_hz", sim.trace_rate_hz, "Hz", 1, 10000, "rate of trace.csv rows"),
      ROWSIM_KEY("sim.station_spacing_m", sim.station_spacing_m, "m", 0.01, 5,
                 "metric stations along the travel (thesis: 0.2 m)"),
      ROWSIM_KEY("sim.realtime", sim.realtime, "-", 0, 0,
                 "pace simulated time to the wall clock at every face (hardware in the loop); "
                 "replies later than the face period are reported"),

      ROWSIM_CHOICE("field.target", field.target, kFieldTargetNames,
                    "groove: line-marker V-groove; row: soybean rows"),
      ROWSIM_KEY("field.length_m", field.length_m, "m", 5, 5000,
                 "terrain length along x (generated in tiles as the tractor advances)"),
      ROWSIM_KEY("field.width_m", field.width_m, "m", 1.0, 10, "terrain width across y"),
      ROWSIM_KEY("field.grid_mm", field.grid_mm, "mm", 1, 20,
                 "terrain grid spacing (5 mm or finer resolves the groove)"),
      ROWSIM_KEY("field.terrain", field.terrain, "path", 0, 0,
                 "measured elevation model (GeoTIFF or another GDAL raster, projected CRS in "
                 "metres) the soil roughness and groove lie on; empty: flat"),
      ROWSIM_KEY("field.terrain_origin_x_m", field.terrain_origin_x_m, "m", -1e8, 1e8,
                 "easting of the world origin (the row's start) in field.terrain's CRS"),
      ROWSIM_KEY("field.terrain_origin_y_m", field.terrain_origin_y_m, "m", -1e8, 1e8,
                 "northing of the world origin in field.terrain's CRS"),
      ROWSIM_KEY("field.terrain_heading_deg", field.terrain_heading_deg, "deg", -360, 360,
                 "the row's direction (world +x) in field.terrain's CRS: degrees clockwise from "
                 "grid north"),
      ROWSIM_CHOICE("field.unevenness", field.unevenness, field::kUnevennessClassNames,
                    "unevenness at 0.5-20 m wavelengths by its ISO 8608 class (A smoothest), "
                    "rolling and pitching the machine; none: flat there. Not with field.terrain"),
      ROWSIM_KEY("field.roughness_rms_mm", field.roughness_rms_mm, "mm", 0, 50,
                 "harrowed soil height RMS"),
      ROWSIM_KEY("field.roughness_correlation_mm", field.roughness_correlation_mm, "mm", 5, 1000,
                 "harrowed soil correlation length"),
      ROWSIM_KEY("field.groove_width_mm", field.groove_width_mm, "mm", 10, 300, "V-groove opening"),
      ROWSIM_KEY("field.groove_depth_mm", field.groove_depth_mm, "mm", 5, 200, "V-groove depth"),
      ROWSIM_KEY("field.groove_crumble_mm", field.groove_crumble_mm, "mm", 0, 50,
                 "ragged groove: RMS of each rim's break-off (its half-width's change)"),
      ROWSIM_KEY("field.groove_crumble_correlation_mm", field.groove_crumble_correlation_mm, "mm",
                 5, 1000, "ragged groove: the rims' and the fill's correlation along the row"),
      ROWSIM_KEY("field.groove_shift_mm", field.groove_shift_mm, "mm", 0, 50,
                 "ragged groove: RMS of the cross-section's shift off the disc's path (slumped "
                 "soil, leaning walls)"),
      ROWSIM_KEY("field.groove_shift_correlation_m", field.groove_shift_correlation_m, "m", 0.05,
                 20, "ragged groove: the shift's correlation along the row"),
      ROWSIM_KEY("field.groove_fill_mm", field.groove_fill_mm, "mm", 0, 100,
                 "ragged groove: RMS of loose soil fallen to the bottom"),
      ROWSIM_KEY("field.meander_amplitude_mm", field.meander_amplitude_mm, "mm", 0, 500,
                 "target line meander amplitude"),
      ROWSIM_KEY("field.meander_wavelength_m", field.meander_wavelength_m, "m", 1, 1000,
                 "target line meander wavelength"),
      ROWSIM_KEY("field.line_csv", field.line_csv, "path", 0, 0,
                 "surveyed target line: CSV x_m, y_m (world), spline through the points; "
                 "replaces the meander"),
      ROWSIM_KEY("field.row_spacing_mm", field.row_spacing_mm, "mm", 200, 2000,
                 "soybean row spacing"),
      ROWSIM_KEY("field.row_count", field.row_count, "-", 1, 7,
                 "rows planted: the target row and its neighbours"),
      ROWSIM_KEY("field.plant_spacing_mm", field.plant_spacing_mm, "mm", 20, 1000,
                 "along-row plant spacing"),
      ROWSIM_KEY("field.plant_scatter_along_mm", field.plant_scatter_along_mm, "mm", 0, 200,
                 "std-dev of plant position along the row"),
      ROWSIM_KEY("field.plant_scatter_across_mm", field.plant_scatter_across_mm, "mm", 0, 100,
                 "std-dev of plant position across the row"),
      ROWSIM_KEY("field.gap_probability", field.gap_probability, "-", 0, 0.9,
                 "fraction of missing plants"),
      ROWSIM_KEY("field.plant_height_mm", field.plant_height_mm, "mm", 10, 500,
                 "mean plant height: the highest leaf point above the soil"),
      ROWSIM_KEY("field.leaf_width_mm", field.leaf_width_mm, "mm", 10, 500,
                 "mean canopy (leaf span) width: leaf tip to leaf tip, seen from above"),
      ROWSIM_KEY("field.plant_size_variation", field.plant_size_variation, "-", 0, 0.5,
                 "relative std-dev of plant size"),
      ROWSIM_CHOICE("field.plant_stage", field.plant_stage, field::kSoybeanStageNames,
                    "soybean vegetative stage (Fehr and Caviness): VE emerged, VC unifoliates "
                    "unrolled, Vn n trifoliates unfolded; height and leaf width keep the size"),
      ROWSIM_KEY("field.plant_stage_spread", field.plant_stage_spread, "-", 0, 1,
                 "share of plants one stage behind or ahead of field.plant_stage, half each"),
      ROWSIM_KEY("field.weeds_per_m2", field.weeds_per_m2, "1/m^2", 0, 100,
                 "weeds between the rows"),
      ROWSIM_KEY("field.plants_csv", field.plants_csv, "path", 0, 0,
                 "surveyed crop plants: CSV x_m, y_m (world), optionally height_mm, "
                 "leaf_width_mm, trifoliates; replace the generated rows"),
      ROWSIM_KEY("field.leaflet_mesh", field.leaflet_mesh, "path", 0, 0,
                 "template leaflet mesh (loaded with assimp)"),

      ROWSIM_KEY("tractor.urdf", tractor.urdf, "path", 0, 0, "tractor model"),
      ROWSIM_KEY("tractor.speed_m_s", tractor.speed_m_s, "m/s", 0.1, 3.5, "travel speed"),
      ROWSIM_KEY("tractor.run_length_m", tractor.run_length_m, "m", 1, 4990, "measured run length"),
      ROWSIM_KEY("tractor.run_up_m", tractor.run_up_m, "m", 0.5, 20,
                 "distance driven before the measured run starts"),
      ROWSIM_KEY("tractor.max_steer_deg", tractor.max_steer_deg, "deg", 5, 50,
                 "front wheel steering limit"),
      ROWSIM_KEY("tractor.steer_rate_deg_s", tractor.steer_rate_deg_s, "deg/s", 1, 200,
                 "front wheel steering rate limit"),
      ROWSIM_KEY("tractor.chassis_link", tractor.chassis_link, "-", 0, 0,
                 "URDF link that is the tractor's body (its inertial; x forward, z up)"),
      ROWSIM_KEY("tractor.wheel_links", tractor.wheel_links, "-", 0, 0,
                 "the four wheel links, front-left, front-right, rear-left, rear-right "
                 "(',' between)"),
      ROWSIM_KEY("tractor.steered_wheels", tractor.steered_wheels, "-", 0, 0,
                 "the steered wheel links, of wheel_links (empty: the front pair)"),
      ROWSIM_KEY("tractor.hitch_link", tractor.hitch_link, "-", 0, 0,
                 "URDF link at the lower-link hitch point"),
      ROWSIM_KEY("tractor.hitch_xyz_m", tractor.hitch_xyz_m, "m", 0, 0,
                 "hitch point 'x, y, z' in the chassis link's frame, for a model without a "
                 "hitch link (replaces hitch_link)"),

      ROWSIM_CHOICE("driver.mode", driver.mode, kDriverModeNames,
                    "weave: seeded human weave; replay: follow driver.track_csv"),
      ROWSIM_KEY("driver.weave_rms_mm", driver.weave_rms_mm, "mm", 0, 500,
                 "RMS of the driver's intended path about the row"),
      ROWSIM_KEY("driver.weave_correlation_m", driver.weave_correlation_m, "m", 0.5, 100,
                 "correlation length of the weave along travel"),
      ROWSIM_KEY("driver.drift_fraction", driver.drift_fraction, "-", 0, 1,
                 "share of the weave's variance in the slow drift"),
      ROWSIM_KEY("driver.lookahead_m", driver.lookahead_m, "m", 0.5, 20,
                 "preview distance of the driver's aim point"),
      ROWSIM_KEY("driver.reaction_time_s", driver.reaction_time_s, "s", 0, 2,
                 "delay between seeing and steering"),
      ROWSIM_KEY("driver.track_csv", driver.track_csv, "path", 0, 0,
                 "replay track: CSV distance_m, lateral_offset_m"),

      ROWSIM_KEY("implement.urdf", implement.urdf, "path", 0, 0, "implement and slide model"),
      ROWSIM_KEY("implement.stroke_mm", implement.stroke_mm, "mm", 10, 500,
                 "slide end stops at +-stroke"),
      ROWSIM_KEY("implement.soil_drag_n_s_per_m", implement.soil_drag_n_s_per_m, "N s/m", 0, 1e6,
                 "lateral drag of the tines in the soil"),
      ROWSIM_KEY("implement.slide_coulomb_n", implement.slide_coulomb_n, "N", 0, 10000,
                 "friction of the slide's guides and the cylinder's seals while sliding"),
      ROWSIM_KEY("implement.slide_static_n", implement.slide_static_n, "N", 0, 10000,
                 "friction to break the slide away from rest (at least slide_coulomb_n)"),
      ROWSIM_KEY("implement.slide_viscous_n_s_per_m", implement.slide_viscous_n_s_per_m, "N s/m", 0,
                 1e5, "viscous drag of the cylinder's seals"),
      ROWSIM_KEY("implement.slide_joint", implement.slide_joint, "-", 0, 0,
                 "URDF prismatic joint of the side-shift slide, from the root (hitch frame)"),
      ROWSIM_KEY("implement.sensor_link", implement.sensor_link, "-", 0, 0,
                 "URDF link of the crop-row sensor (its optical centre)"),

      ROWSIM_KEY("hydraulics.dead_time_s", hydraulics.dead_time_s, "s", 0, 1,
                 "command-to-spool dead time (amplifier, solenoid current rise)"),
      ROWSIM_KEY("hydraulics.spool_time_constant_s", hydraulics.spool_time_constant_s, "s", 0, 1,
                 "first-order spool lag"),
      ROWSIM_KEY("hydraulics.spool_hysteresis_v", hydraulics.spool_hysteresis_v, "V", 0, 4,
                 "width of the solenoid's hysteresis loop, as command voltage"),
      ROWSIM_KEY("hydraulics.spool_slew_v_per_s", hydraulics.spool_slew_v_per_s, "V/s", 1, 1e5,
                 "fastest spool travel, as command voltage per second"),
      ROWSIM_KEY("hydraulics.speed_per_volt_mm_s", hydraulics.speed_per_volt_mm_s, "mm/s/V", 1, 200,
                 "cylinder speed per volt in the linear region"),
      ROWSIM_KEY("hydraulics.v_min_v", hydraulics.v_min_v, "V", 0, 5,
                 "least |voltage| the controller outputs: where the valve's linear range starts"),
      ROWSIM_KEY("hydraulics.opening_v", hydraulics.opening_v, "V", 0, 5,
                 "a command from rest passes flow from this |voltage| on (the rising branch)"),
      ROWSIM_KEY("hydraulics.v_max_v", hydraulics.v_max_v, "V", 1, 24,
                 "end of the linear region; speed saturates above"),
      ROWSIM_KEY("hydraulics.rated_flow_l_min", hydraulics.rated_flow_l_min, "L/min", 0.1, 200,
                 "valve rated flow; caps the cylinder speed at flow / annulus area"),
      ROWSIM_KEY("hydraulics.relief_pressure_mpa", hydraulics.relief_pressure_mpa, "MPa", 1, 35,
                 "relief valve setting"),
      ROWSIM_KEY("hydraulics.bore_mm", hydraulics.bore_mm, "mm", 10, 200, "cylinder bore"),
      ROWSIM_KEY("hydraulics.rod_mm", hydraulics.rod_mm, "mm", 5, 150, "piston rod diameter"),
      ROWSIM_KEY("hydraulics.bulk_modulus_mpa", hydraulics.bulk_modulus_mpa, "MPa", 50, 2000,
                 "effective bulk modulus of the oil column (oil, hose walls, air)"),
      ROWSIM_KEY("hydraulics.line_volume_cm3", hydraulics.line_volume_cm3, "cm^3", 0, 2000,
                 "oil in the hose from the valve to each cylinder port"),

      ROWSIM_KEY("sensor.mirror_rpm", sensor.mirror_rpm, "rpm", 10, 3000, "polygon mirror speed"),
      ROWSIM_KEY("sensor.mirror_faces", sensor.mirror_faces, "-", 3, 24, "polygon mirror faces"),
      ROWSIM_KEY("sensor.mirror_inradius_mm", sensor.mirror_inradius_mm, "mm", 1, 200,
                 "polygon mirror inradius (axis to face)"),
      ROWSIM_KEY("sensor.sample_rate_hz", sensor.sample_rate_hz, "Hz", 50, 200000,
                 "laser displacement sensor sampling rate"),
      ROWSIM_KEY("sensor.scan_half_angle_deg", sensor.scan_half_angle_deg, "deg", 5, 45,
                 "beam angle from vertical where the housing window ends"),
      ROWSIM_KEY("sensor.range_min_mm", sensor.range_min_mm, "mm", 10, 5000,
                 "measuring range start"),
      ROWSIM_KEY("sensor.range_max_mm", sensor.range_max_mm, "mm", 10, 5000, "measuring range end"),
      ROWSIM_KEY("sensor.range_noise_mm", sensor.range_noise_mm, "mm", 0, 50,
                 "range noise std-dev"),
      ROWSIM_KEY("sensor.mount_height_mm", sensor.mount_height_mm, "mm", 250, 750,
                 "mirror axis above the soil"),
      ROWSIM_KEY("sensor.lateral_offset_mm", sensor.lateral_offset_mm, "mm", -1000, 1000,
                 "sensor left of the frame centre (default 0 groove, 300 row)"),

      ROWSIM_KEY("controller.library", controller.library, "path", 0, 0,
                 "controller plugin .so (empty: built-in rowguide)"),
      ROWSIM_CHOICE("controller.transport", controller.transport,
                    (std::vector<std::string>{"in-process", "isolate", "exec", "connect"}),
                    "in-process: the library in rowsim; isolate: the library in a rowguide-host "
                    "child process; exec: controller.command; connect: controller.address "
                    "(docs/cosim-protocol.md)"),
      ROWSIM_KEY("controller.command", controller.command, "-", 0, 0,
                 "exec: the controller's command line, split like a shell would (no shell), "
                 "run in rowsim's working directory"),
      ROWSIM_KEY("controller.address", controller.address, "-", 0, 0,
                 "connect: HOST:PORT of a controller listening on TCP"),
      ROWSIM_KEY("controller.reply_timeout_s", controller.reply_timeout_s, "s", 0.01, 3600,
                 "wall time an isolate/exec/connect controller has for any reply; then exit 2"),
      ROWSIM_KEY("controller.startup_timeout_s", controller.startup_timeout_s, "s", 0.01, 3600,
                 "wall time it has to start (or accept the connection) and answer the hello"),
      ROWSIM_KEY("controller.moving_average", controller.moving_average, "-", 1, 9,
                 "faces in the moving average"),
      ROWSIM_KEY("controller.deadband_mm", controller.deadband_mm, "mm", 0, 100,
                 "dead band half-width"),
      ROWSIM_KEY("controller.gain_v_per_mm", controller.gain_v_per_mm, "V/mm", 1e-4, 1,
                 "proportional gain"),
      ROWSIM_KEY("controller.extra", controller.extra, "-", 0, 0,
                 "further key=value;... passed to the controller as they are"),

      ROWSIM_CHOICE("rig.target", rig.target, kRigTargetNames,
                    "under the sensor: v_model (the cardboard V) or crop_model (a replica soybean "
                    "plant made with the field.* plant keys, chapter 4)"),
      ROWSIM_CHOICE("rig.motion", rig.motion, kRigMotionNames,
                    "step: sliding plate; crank: sinusoid; trajectory: rig.trajectory_csv"),
      ROWSIM_KEY("rig.duration_s", rig.duration_s, "s", 0.5, 3600,
                 "simulated time of a step or trajectory run"),
      ROWSIM_KEY("rig.step_mm", rig.step_mm, "mm", -200, 200, "step distance"),
      ROWSIM_KEY("rig.step_time_s", rig.step_time_s, "s", 0.2, 100, "when the plate is pulled"),
      ROWSIM_KEY("rig.plate_speed_m_s", rig.plate_speed_m_s, "m/s", 0.05, 20,
                 "speed of the sliding plate"),
      ROWSIM_KEY("rig.crank_amplitude_mm", rig.crank_amplitude_mm, "mm", 1, 150,
                 "crank half amplitude (thesis: 75 mm)"),
      ROWSIM_KEY("rig.frequency_hz", rig.frequency_hz, "Hz", 0.005, 5, "crank frequency"),
      ROWSIM_KEY("rig.settle_cycles", rig.settle_cycles, "-", 0, 20,
                 "crank cycles skipped before analysis"),
      ROWSIM_KEY("rig.cycles", rig.cycles, "-", 1, 50, "crank cycles analysed"),
      ROWSIM_KEY("rig.trajectory_csv", rig.trajectory_csv, "path", 0, 0,
                 "trajectory: CSV t_s, target_y_m"),
      ROWSIM_KEY("rig.v_model_width_mm", rig.v_model_width_mm, "mm", 10, 300, "V-model opening"),
      ROWSIM_KEY("rig.v_model_depth_mm", rig.v_model_depth_mm, "mm", 5, 200, "V-model depth"),
      ROWSIM_KEY("rig.crop_model_leaf_scatter", rig.crop_model_leaf_scatter, "-", 0, 2,
                 "crop model's leaf-to-leaf scatter of size and angle, share of a field "
                 "seedling's: 0 a made replica (the stage's nominal plant), 1 a potted seedling"),

      ROWSIM_KEY("render.enabled", render.enabled, "-", 0, 0, "render video and stills"),
      ROWSIM_CHOICE("render.camera", render.camera,
                    (std::vector<std::string>{"chase", "top", "sensor", "side"}), "camera preset"),
      ROWSIM_KEY("render.width_px", render.width_px, "px", 16, 7680, "frame width (even)"),
      ROWSIM_KEY("render.height_px", render.height_px, "px", 16, 4320, "frame height (even)"),
      ROWSIM_KEY("render.fps", render.fps, "1/s", 1, 240, "video frames per simulated second"),
      ROWSIM_KEY("render.still_interval_s", render.still_interval_s, "s", 0.01, 3600,
                 "a PNG still every this many simulated seconds"),
      ROWSIM_KEY("render.every_frame_png", render.every_frame_png, "-", 0, 0,
                 "also write every video frame as PNG"),
      ROWSIM_KEY("render.eye_offset_x_m", render.eye_offset_x_m, "m", -50, 50,
                 "camera eye ahead of the sensor (null: the preset's)"),
      ROWSIM_KEY("render.eye_offset_y_m", render.eye_offset_y_m, "m", -50, 50,
                 "camera eye left of the sensor (null: the preset's)"),
      ROWSIM_KEY("render.eye_offset_z_m", render.eye_offset_z_m, "m", -50, 50,
                 "camera eye above the sensor (null: the preset's)"),
      ROWSIM_KEY("render.look_offset_x_m", render.look_offset_x_m, "m", -50, 50,
                 "camera look-at point ahead of the sensor (null: the preset's)"),
      ROWSIM_KEY("render.look_offset_y_m", render.look_offset_y_m, "m", -50, 50,
                 "camera look-at point left of the sensor (null: the preset's)"),
      ROWSIM_KEY("render.look_offset_z_m", render.look_offset_z_m, "m", -50, 50,
                 "camera look-at point above the sensor (null: the preset's)"),
      ROWSIM_KEY("render.fov_deg", render.fov_deg, "deg", 5, 150,
                 "vertical field of view (null: the preset's)"),

      ROWSIM_KEY("models.package_path", models.package_path, "path", 0, 0,
                 "ROS-style package path for package:// meshes: folders separated by ':'"),
  };
}

#undef ROWSIM_KEY
#undef ROWSIM_CHOICE

}  // namespace

const std::vector<KeySpec>& scenarioKeys() {
  static const std::vector<KeySpec> keys = makeKeys();
  return keys;
}

const KeySpec* findKey(const std::string& key) {
  for (const KeySpec& spec : scenarioKeys()) {
    if (key == spec.key) return &spec;
  }
  return nullptr;
}

}  // namespace rowsim::scenario
