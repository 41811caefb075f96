sim.type: rig
rig.motion: trajectory
sensor: {lateral_offset_mm: null, mount_height_mm: 250, range_min_mm: 260}
render: {enabled: true, width_px: 641}
expect:
  tractor_rms_mm: {min: 3, max: 1}
# --set
rig.trajectory_csv=static_target.csv
sensor.lateral_offset_mm=-1000
render.width_px=640
