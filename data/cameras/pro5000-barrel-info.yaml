# An example ROS camera_info file, in the layout camera_calibration writes (docs/formats.md
# "Camera model"). ILLUSTRATIVE, not a calibration of a real camera: pro5000.yaml's assumed
# pinhole (50 deg horizontal field of view at 640x480) behind a barrel lens of the strength
# wide kid-size lenses show (k1 = -0.25, k2 = 0.08): an image corner shows what a pinhole
# would put 39 px farther out. The simulator renders it (stride-sim marathon --camera or --lens)
# to test the vision's undistortion; replace it with your camera's own calibration.
image_width: 640
image_height: 480
camera_name: pro5000_barrel
camera_matrix:
  rows: 3
  cols: 3
  data: [686.2, 0, 319.5, 0, 686.2, 239.5, 0, 0, 1]
distortion_model: plumb_bob
distortion_coefficients:
  rows: 1
  cols: 5
  data: [-0.25, 0.08, 0, 0, 0]
rectification_matrix:
  rows: 3
  cols: 3
  data: [1, 0, 0, 0, 1, 0, 0, 0, 1]
projection_matrix:
  rows: 3
  cols: 4
  data: [686.2, 0, 319.5, 0, 0, 686.2, 239.5, 0, 0, 0, 1, 0]
