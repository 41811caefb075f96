# Static indoor detection (thesis chapter 4): the V-model stands still under
# the sensor; the detected position is compared with the true one face by
# face (detection_rms_mm). Vary sensor.mount_height_mm for "any height".
name: static_detection
description: "Static V-model 40 mm left of the sensor, detection accuracy"
sim:
  type: rig
rig:
  motion: trajectory
  trajectory_csv: static_target.csv
  duration_s: 6
expect:
  detection_rms_mm: {max: 5.7}   # chapter 4: at most 5.7 mm RMS indoors
