# The thesis's reference values that `rowsim validate` checks: one row of
# the validation table each, in the table's order. Read by
# sim/app/studies/validation_references.cpp; nothing here is repeated in C++.
#
# Every row:
#   id          stable name (tests/validation/known_deviations.txt uses it)
#   experiment  the table's first column
#   source      where the thesis gives the value (table, figure, chapter)
#   quantity    the table's second column, with the unit in brackets
#   check       how the row is evaluated (`evaluate` in sim/app/commands/validate_command.cpp):
#                 band        mean over seeds of `metric` of run `run` in the band
#                 report      that mean shown, no band
#                 increasing  the means of `runs` rise in order
#                 greater     the mean of the second of `runs` above the first
#                 ratio_band  second over first of `runs` in the band
#                 and the frequency-response and grid checks named after
#                 what they test
#   run / runs  run keys: one of `runs` below, a case of a sweep file
#               (grid_..., crank_...) or a run beyond the thesis
#               (beyond_<target>_<speed>)
#   metric      a name from `rowsim metrics` (docs/metrics.md)
#   thesis      the thesis's number, in the metric's unit, or
#   thesis_text what the thesis says where it gives no single number
#   thesis_note shown after the number in brackets
#   band        [min, max] in the metric's unit; or band_plus_minus: d
#               (thesis +- d) or band_times: [a, b] (a x thesis, b x thesis);
#               band_text where the check is not a range
#
# A scenario file's own `expect` bound on the same metric must contain this
# band (tests/app/studies/thesis_references_test.cpp): one seed scatters more than
# the mean over seeds, so a scenario's bound may be wider, never narrower.

# The runs the rows name (under scenarios/), each repeated over validate's
# seeds; the report plots of those without overrides are copied in this order. The figure 6.5 grid and table 6.1's crank runs are the sweep files'
# cases: grid_N<moving_average>_D<deadband_mm>_<step_mm> and
# crank_D<deadband_mm>_<frequency_hz>.
runs:
  step_60: {scenario: indoor/step_60mm.yaml}
  step_100: {scenario: indoor/step_100mm.yaml}
  step_140: {scenario: indoor/step_140mm.yaml}
  static_h300: {scenario: indoor/static_detection.yaml, set: [sensor.mount_height_mm=300]}
  static_h400: {scenario: indoor/static_detection.yaml, set: [sensor.mount_height_mm=400]}
  static_h500: {scenario: indoor/static_detection.yaml, set: [sensor.mount_height_mm=500]}
  crop_h300: {scenario: indoor/static_detection.yaml,
              set: [rig.target=crop_model, sensor.mount_height_mm=300]}
  crop_h400: {scenario: indoor/static_detection.yaml,
              set: [rig.target=crop_model, sensor.mount_height_mm=400]}
  crop_h500: {scenario: indoor/static_detection.yaml,
              set: [rig.target=crop_model, sensor.mount_height_mm=500]}
  groove_0.5: {scenario: field/line_marker_0.5.yaml}
  groove_1.0: {scenario: field/line_marker_1.0.yaml}
  groove_1.5: {scenario: field/line_marker_1.5.yaml}
  soybean_0.5: {scenario: field/soybean_0.5.yaml}
  soybean_1.0: {scenario: field/soybean_1.0.yaml}
  soybean_1.5: {scenario: field/soybean_1.5.yaml}
step_grid: indoor/step_grid.yaml
frequency_response: indoor/frequency_response.yaml

# Runs beyond the thesis (skipped with `--no-beyond`): each target's
# reference run driven faster, over at most `seeds_at_most` of validate's
# seeds, as run keys beyond_<target>_<speed> (beyond_groove_2.0). The table
# "Beyond the thesis" shows the reference run first, then these.
beyond:
  seeds_at_most: 3
  speeds_m_s: [2.0, 2.5, 3.0]
  targets: {groove: groove_1.5, soybean: soybean_1.5}

# Chapter 2's requirements, checked against the beyond runs at `speed_m_s`
# (one of beyond.speeds_m_s) and the frequency response: the actuator
# speed the survey asks for (text: the thesis column) and the band of
# lateral variation the loop must track, shown at its ends and middle.
requirements:
  speed_m_s: 2.0
  actuator_speed_text: "66 (seeding, transplanting), 100 (cultivation)"
  tracking_band_hz: [0.12, 0.18]

rows:
  # Table 6.2 (N = 3, D = 10 mm); the controller delay and dead time are
  # figure 6.6's.
  - {id: step_60mm.controller_delay, experiment: "step 60 mm (table 6.2, N=3, D=10)",
     source: figure 6.6, quantity: "controller delay [s]", check: band, run: step_60,
     metric: controller_delay_s, thesis: 0.22, band: [0.17, 0.27]}
  - {id: step_60mm.dead_time, experiment: "step 60 mm (table 6.2, N=3, D=10)",
     source: figure 6.6, quantity: "valve dead time [s]", check: band, run: step_60,
     metric: dead_time_s, thesis: 0.07, band: [0.05, 0.09]}
  - {id: step_60mm.settling_time, experiment: "step 60 mm (table 6.2, N=3, D=10)",
     source: table 6.2, quantity: "settling time [s]", check: band, run: step_60,
     metric: settling_time_s, thesis: 1.0, band_plus_minus: 0.3}
  - {id: step_60mm.cylinder_speed, experiment: "step 60 mm (table 6.2, N=3, D=10)",
     source: table 6.2, quantity: "cylinder speed [mm/s]", check: band, run: step_60,
     metric: cylinder_speed_mm_s, thesis: 60, band_times: [0.75, 1.25]}
  - {id: step_100mm.controller_delay, experiment: "step 100 mm (table 6.2, N=3, D=10)",
     source: figure 6.6, quantity: "controller delay [s]", check: band, run: step_100,
     metric: controller_delay_s, thesis: 0.22, band: [0.17, 0.27]}
  - {id: step_100mm.dead_time, experiment: "step 100 mm (table 6.2, N=3, D=10)",
     source: figure 6.6, quantity: "valve dead time [s]", check: band, run: step_100,
     metric: dead_time_s, thesis: 0.07, band: [0.05, 0.09]}
  - {id: step_100mm.settling_time, experiment: "step 100 mm (table 6.2, N=3, D=10)",
     source: table 6.2, quantity: "settling time [s]", check: band, run: step_100,
     metric: settling_time_s, thesis: 1.4, band_plus_minus: 0.3}
  - {id: step_100mm.cylinder_speed, experiment: "step 100 mm (table 6.2, N=3, D=10)",
     source: table 6.2, quantity: "cylinder speed [mm/s]", check: band, run: step_100,
     metric: cylinder_speed_mm_s, thesis: 74, band_times: [0.75, 1.25]}
  - {id: step_140mm.controller_delay, experiment: "step 140 mm (table 6.2, N=3, D=10)",
     source: figure 6.6, quantity: "controller delay [s]", check: band, run: step_140,
     metric: controller_delay_s, thesis: 0.22, band: [0.17, 0.27]}
  - {id: step_140mm.dead_time, experiment: "step 140 mm (table 6.2, N=3, D=10)",
     source: figure 6.6, quantity: "valve dead time [s]", check: band, run: step_140,
     metric: dead_time_s, thesis: 0.07, band: [0.05, 0.09]}
  - {id: step_140mm.settling_time, experiment: "step 140 mm (table 6.2, N=3, D=10)",
     source: table 6.2, quantity: "settling time [s]", check: band, run: step_140,
     metric: settling_time_s, thesis: 1.4, band_plus_minus: 0.3}
  - {id: step_140mm.cylinder_speed, experiment: "step 140 mm (table 6.2, N=3, D=10)",
     source: table 6.2, quantity: "cylinder speed [mm/s]", check: band, run: step_140,
     metric: cylinder_speed_mm_s, thesis: 100, band_times: [0.75, 1.25]}
  - {id: steps.speed_grows_with_distance, experiment: "steps (table 6.2)", source: table 6.2,
     quantity: "larger steps move faster", check: increasing,
     runs: [step_60, step_100, step_140], metric: cylinder_speed_mm_s,
     thesis_text: "60 < 74 < 100 mm/s", band_text: increasing}

  # Figure 6.5: the N x D grid of step responses (scenarios/indoor/step_grid.yaml).
  - {id: grid.best_pair, experiment: "figure 6.5 grid", source: figure 6.5,
     quantity: "best step response (shortest response time + error)", check: best_grid_pair,
     thesis_text: "N=3, D=10", band_text: "N=3, D=10", moving_average: 3, deadband_mm: 10}

  # Table 6.1 and figure 6.30: the crank's frequency response at D = 10 and
  # 20 mm (scenarios/indoor/frequency_response.yaml).
  - {id: bode.bandwidth, experiment: "frequency response D=10 (fig. 6.30)", source: figure 6.30,
     quantity: "-3 dB bandwidth [Hz]", check: bandwidth, thesis: 0.25, band: [0.18, 0.35]}
  - {id: bode.phase_lag_at_bandwidth, experiment: "frequency response D=10 (fig. 6.30)",
     source: figure 6.30, quantity: "phase lag at 0.25 Hz [deg]", check: band, run: crank_D10_0.25,
     metric: phase_lag_deg, thesis: 56, band: [44, 68]}
  - {id: bode.gain_at_bandwidth, experiment: "frequency response D=10 (fig. 6.30)",
     source: figure 6.30, quantity: "gain at 0.25 Hz [dB]", check: report, run: crank_D10_0.25,
     metric: gain_db, thesis: -3, thesis_note: edge of the band}
  - {id: bode.gain_falls, experiment: "frequency response D=10", source: figure 6.30,
     quantity: "gain falls with frequency", check: gain_falls, thesis_text: falls,
     band_text: "non-increasing (0.2 dB ripple)", ripple_db: 0.2}
  - {id: bode.lag_grows, experiment: "frequency response D=10", source: figure 6.30,
     quantity: "phase lag grows with frequency", check: lag_grows, thesis_text: grows,
     band_text: increasing}
  - {id: bode.lag_steeper_above_corner, experiment: "frequency response D=10",
     source: figure 6.30, quantity: "lag steeper above 0.1 Hz [deg/decade]",
     check: lag_steeper_above, thesis_text: "sharply above 0.1 Hz", band_text: "above >= 2 x below",
     corner_hz: 0.1, steeper_factor: 2.0}
  - {id: bode.wider_deadband_lags_more, experiment: "frequency response", source: table 6.1,
     quantity: "D=20 lags more than D=10 (mean lag) [deg]", check: wider_deadband_lags_more,
     thesis_text: "larger with D=20", band_text: "D=20 > D=10"}
  - {id: staircase.below_corner, experiment: "staircase D=10", source: chapter 6,
     quantity: "stops per cycle below 0.1 Hz", check: staircase_below, thesis_text: staircase,
     band_text: "> 2 (more than the two reversals)", below_hz: 0.1, stairs_per_cycle: 2.0}
  - {id: staircase.from_open_valve, experiment: "staircase D=10", source: chapter 6,
     quantity: "stops per cycle from 0.17 Hz", check: staircase_from,
     thesis_text: "none (valve stays open)", band_text: "<= 2 (reversals only)", from_hz: 0.17,
     stairs_per_cycle: 2.0}

  # Chapter 4: the detection error.
  - {id: detection.static_300mm, experiment: "detection, static indoor (ch. 4)", source: chapter 4,
     quantity: "detection RMS, sensor at 300 mm [mm]", check: band, run: static_h300,
     metric: detection_rms_mm, thesis_text: "<= 5.7", band: [0, 5.7]}
  - {id: detection.static_400mm, experiment: "detection, static indoor (ch. 4)", source: chapter 4,
     quantity: "detection RMS, sensor at 400 mm [mm]", check: band, run: static_h400,
     metric: detection_rms_mm, thesis_text: "<= 5.7", band: [0, 5.7]}
  - {id: detection.static_500mm, experiment: "detection, static indoor (ch. 4)", source: chapter 4,
     quantity: "detection RMS, sensor at 500 mm [mm]", check: band, run: static_h500,
     metric: detection_rms_mm, thesis_text: "<= 5.7", band: [0, 5.7]}
  - {id: detection.crop_static_300mm, experiment: "detection, static crop model (ch. 4)",
     source: chapter 4, quantity: "detection RMS, sensor at 300 mm [mm]", check: band,
     run: crop_h300, metric: detection_rms_mm, thesis_text: "<= 5.7", band: [0, 5.7]}
  - {id: detection.crop_static_400mm, experiment: "detection, static crop model (ch. 4)",
     source: chapter 4, quantity: "detection RMS, sensor at 400 mm [mm]", check: band,
     run: crop_h400, metric: detection_rms_mm, thesis_text: "<= 5.7", band: [0, 5.7]}
  - {id: detection.crop_static_500mm, experiment: "detection, static crop model (ch. 4)",
     source: chapter 4, quantity: "detection RMS, sensor at 500 mm [mm]", check: band,
     run: crop_h500, metric: detection_rms_mm, thesis_text: "<= 5.7", band: [0, 5.7]}
  - {id: detection.groove_0.5, experiment: "detection, groove in the field (ch. 4)",
     source: chapter 4, quantity: "detection RMS at 0.5 m/s [mm]", check: band, run: groove_0.5,
     metric: detection_rms_mm, thesis_text: "< 20", band: [0, 20]}
  - {id: detection.groove_1.0, experiment: "detection, groove in the field (ch. 4)",
     source: chapter 4, quantity: "detection RMS at 1.0 m/s [mm]", check: band, run: groove_1.0,
     metric: detection_rms_mm, thesis_text: "< 20", band: [0, 20]}
  - {id: detection.groove_1.5, experiment: "detection, groove in the field (ch. 4)",
     source: chapter 4, quantity: "detection RMS at 1.5 m/s [mm]", check: band, run: groove_1.5,
     metric: detection_rms_mm, thesis_text: "< 20", band: [0, 20]}
  - {id: detection.groove_speed_independent, experiment: "detection, groove in the field (ch. 4)",
     source: chapter 4, quantity: "not growing with speed (1.5 / 0.5 m/s)", check: ratio_band,
     runs: [groove_0.5, groove_1.5], metric: detection_rms_mm,
     thesis_text: "independent of speed", band: [0.67, 1.5]}
  - {id: detection.soybean_0.5, experiment: "detection, soybean (ch. 4)", source: chapter 4,
     quantity: "detection RMS at 0.5 m/s [mm]", check: band, run: soybean_0.5,
     metric: detection_rms_mm, thesis: 17, band_times: [0.7, 1.3]}
  - {id: detection.soybean_1.0, experiment: "detection, soybean (ch. 4)", source: chapter 4,
     quantity: "detection RMS at 1.0 m/s [mm]", check: report, run: soybean_1.0,
     metric: detection_rms_mm, thesis_text: "between 17 and 29"}
  - {id: detection.soybean_1.5, experiment: "detection, soybean (ch. 4)", source: chapter 4,
     quantity: "detection RMS at 1.5 m/s [mm]", check: band, run: soybean_1.5,
     metric: detection_rms_mm, thesis: 29, band_times: [0.7, 1.3]}
  # The thesis read these off video stills at stations: the same runs
  # measured that way (the last detection at each 0.2 m station against
  # the row's place then), beside the per-face figures above.
  - {id: detection.soybean_0.5.at_stations, experiment: "detection, soybean (ch. 4)",
     source: chapter 4, quantity: "detection at the stations, 0.5 m/s [mm]", check: report,
     run: soybean_0.5, metric: detection_station_rms_mm, thesis_text: "17 (stills)"}
  - {id: detection.soybean_1.0.at_stations, experiment: "detection, soybean (ch. 4)",
     source: chapter 4, quantity: "detection at the stations, 1.0 m/s [mm]", check: report,
     run: soybean_1.0, metric: detection_station_rms_mm, thesis_text: "between 17 and 29"}
  - {id: detection.soybean_1.5.at_stations, experiment: "detection, soybean (ch. 4)",
     source: chapter 4, quantity: "detection at the stations, 1.5 m/s [mm]", check: report,
     run: soybean_1.5, metric: detection_station_rms_mm, thesis_text: "29 (stills)"}
  - {id: detection.soybean_grows_with_speed, experiment: "detection, soybean (ch. 4)",
     source: chapter 4, quantity: "grows with speed", check: greater,
     runs: [soybean_0.5, soybean_1.5], metric: detection_rms_mm, thesis_text: "17 -> 29 mm",
     band_text: "1.5 m/s > 0.5 m/s"}

  # Table 6.3: the line-marker groove in the field (scenarios/field/line_marker_*.yaml).
  - {id: groove_0.5.tractor_rms, experiment: "groove 0.5 m/s (table 6.3)", source: table 6.3,
     quantity: "tractor centre RMS [mm]", check: band, run: groove_0.5, metric: tractor_rms_mm,
     thesis: 43.3, band_times: [0.85, 1.15]}
  - {id: groove_0.5.implement_rms, experiment: "groove 0.5 m/s (table 6.3)", source: table 6.3,
     quantity: "implement centre RMS [mm]", check: band,
     run: groove_0.5, metric: implement_rms_mm, thesis: 13.1, band_times: [0.75, 1.25]}
  - {id: groove_0.5.implement_max, experiment: "groove 0.5 m/s (table 6.3)", source: table 6.3,
     quantity: "implement largest error [mm]", check: band, run: groove_0.5,
     metric: implement_max_mm, thesis_text: "<= about 37", band: [0, 40]}
  - {id: groove_0.5.implement_to_tractor, experiment: "groove 0.5 m/s (table 6.3)",
     source: table 6.3, quantity: "implement / tractor RMS", check: band, run: groove_0.5,
     metric: implement_to_tractor_rms_ratio, thesis_text: "about 0.3", band: [0.2, 0.4]}
  - {id: groove_1.0.tractor_rms, experiment: "groove 1.0 m/s (table 6.3)", source: table 6.3,
     quantity: "tractor centre RMS [mm]", check: band, run: groove_1.0, metric: tractor_rms_mm,
     thesis: 50.8, band_times: [0.85, 1.15]}
  - {id: groove_1.0.implement_rms, experiment: "groove 1.0 m/s (table 6.3)", source: table 6.3,
     quantity: "implement centre RMS [mm]", check: band,
     run: groove_1.0, metric: implement_rms_mm, thesis: 14.5, band_times: [0.75, 1.25]}
  - {id: groove_1.0.implement_max, experiment: "groove 1.0 m/s (table 6.3)", source: table 6.3,
     quantity: "implement largest error [mm]", check: band, run: groove_1.0,
     metric: implement_max_mm, thesis_text: "<= about 37", band: [0, 40]}
  - {id: groove_1.0.implement_to_tractor, experiment: "groove 1.0 m/s (table 6.3)",
     source: table 6.3, quantity: "implement / tractor RMS", check: band, run: groove_1.0,
     metric: implement_to_tractor_rms_ratio, thesis_text: "about 0.3", band: [0.2, 0.4]}
  - {id: groove_1.5.tractor_rms, experiment: "groove 1.5 m/s (table 6.3)", source: table 6.3,
     quantity: "tractor centre RMS [mm]", check: band, run: groove_1.5, metric: tractor_rms_mm,
     thesis: 66.7, band_times: [0.85, 1.15]}
  - {id: groove_1.5.implement_rms, experiment: "groove 1.5 m/s (table 6.3)", source: table 6.3,
     quantity: "implement centre RMS [mm]", check: band,
     run: groove_1.5, metric: implement_rms_mm, thesis: 19.4, band_times: [0.75, 1.25]}
  - {id: groove_1.5.implement_max, experiment: "groove 1.5 m/s (table 6.3)", source: table 6.3,
     quantity: "implement largest error [mm]", check: band, run: groove_1.5,
     metric: implement_max_mm, thesis_text: "<= about 37", band: [0, 40]}
  - {id: groove_1.5.implement_to_tractor, experiment: "groove 1.5 m/s (table 6.3)",
     source: table 6.3, quantity: "implement / tractor RMS", check: band, run: groove_1.5,
     metric: implement_to_tractor_rms_ratio, thesis_text: "about 0.3", band: [0.2, 0.4]}

  # Table 6.4: soybean rows (scenarios/field/soybean_*.yaml); the implement's
  # figures are withheld, so rowsim's are a prediction.
  - {id: soybean_0.5.tractor_rms, experiment: "soybean 0.5 m/s (table 6.4)", source: table 6.4,
     quantity: "tractor centre RMS [mm]", check: band, run: soybean_0.5, metric: tractor_rms_mm,
     thesis: 59.7, band_times: [0.85, 1.15]}
  - {id: soybean_0.5.implement_rms, experiment: "soybean 0.5 m/s (table 6.4)", source: table 6.4,
     quantity: "implement centre RMS [mm] (prediction)", check: report, run: soybean_0.5,
     metric: implement_rms_mm, thesis_text: withheld}
  - {id: soybean_0.5.implement_max, experiment: "soybean 0.5 m/s (table 6.4)", source: table 6.4,
     quantity: "implement largest error [mm] (prediction)", check: report, run: soybean_0.5,
     metric: implement_max_mm, thesis_text: withheld}
  - {id: soybean_1.0.tractor_rms, experiment: "soybean 1.0 m/s (table 6.4)", source: table 6.4,
     quantity: "tractor centre RMS [mm]", check: band, run: soybean_1.0, metric: tractor_rms_mm,
     thesis: 43.7, band_times: [0.85, 1.15]}
  - {id: soybean_1.0.implement_rms, experiment: "soybean 1.0 m/s (table 6.4)", source: table 6.4,
     quantity: "implement centre RMS [mm] (prediction)", check: report, run: soybean_1.0,
     metric: implement_rms_mm, thesis_text: withheld}
  - {id: soybean_1.0.implement_max, experiment: "soybean 1.0 m/s (table 6.4)", source: table 6.4,
     quantity: "implement largest error [mm] (prediction)", check: report, run: soybean_1.0,
     metric: implement_max_mm, thesis_text: withheld}
  - {id: soybean_1.5.tractor_rms, experiment: "soybean 1.5 m/s (table 6.4)", source: table 6.4,
     quantity: "tractor centre RMS [mm]", check: band, run: soybean_1.5, metric: tractor_rms_mm,
     thesis: 47.8, band_times: [0.85, 1.15]}
  - {id: soybean_1.5.implement_rms, experiment: "soybean 1.5 m/s (table 6.4)", source: table 6.4,
     quantity: "implement centre RMS [mm] (prediction)", check: report, run: soybean_1.5,
     metric: implement_rms_mm, thesis_text: withheld}
  - {id: soybean_1.5.implement_max, experiment: "soybean 1.5 m/s (table 6.4)", source: table 6.4,
     quantity: "implement largest error [mm] (prediction)", check: report, run: soybean_1.5,
     metric: implement_max_mm, thesis_text: withheld}
