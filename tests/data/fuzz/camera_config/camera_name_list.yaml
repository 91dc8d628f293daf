# Logitech QuickCam Pro 5000 (the paper's camera) at 640x480, UVC YUYV.
# Intrinsics: no datasheet figure was at hand. ASSUMED: a distortion-free pinhole with a
# horizontal field of view of 50 deg, typical of VGA webcams of its day:
# fx = fy = 320 / tan(25 deg) = 686.2 px, principal point at the image centre.
# Calibrate the real camera (e.g. OpenCV's checkerboard calibration) before trusting metres.
# Mount: nominal for HIT-2 (0.45 m tall): camera in the head about 0.40 m above the floor,
# pitched 35 deg down so the line 0.3..1.5 m ahead fills the view. The line tool uses it.
name: [a, b]
width_px: 640
height_px: 480
fx_px: 686.2
fy_px: 686.2
cx_px: 319.5
cy_px: 239.5
mount:
  x_m: 0.0             # forward of the robot's centre, m
  y_m: 0.0             # left of the robot's centre, m
  height_m: 0.40       # above the floor, m
  yaw_deg: 0.0         # left positive
  pitch_down_deg: 35.0 # optical axis below horizontal
  roll_deg: 0.0        # right side down positive
