# The camera of pro5000-barrel-info.yaml (a ROS camera_info file, kept as the calibrator wrote
# it) on the HIT-2's head: the intrinsics and distortion come from that file, the mount, which
# camera_info does not hold, from here (docs/formats.md "Camera model").
name: pro5000_barrel
camera_info: pro5000-barrel-info.yaml  # relative to this file
mount:
  x_m: 0.0             # forward of the robot's centre, m
  y_m: 0.0             # left of the robot's centre, m
  height_m: 0.40       # above the floor, m
  yaw_deg: 0.0         # left positive
  pitch_down_deg: 35.0 # optical axis below horizontal
  roll_deg: 0.0        # right side down positive
