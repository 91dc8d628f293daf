# kid20's servos and battery (docs/formats.md "Robot servo files"), found next to kid20.urdf by
# its name. Joints are named as the gait names them (kid20.robot.yaml maps them to the URDF's).
servo: mx-64  # data/servos/mx-64.yaml: the legs
joints:
  r_shoulder_pitch: mx-28
  r_shoulder_roll: mx-28
  r_elbow: mx-28
  l_shoulder_pitch: mx-28
  l_shoulder_roll: mx-28
  l_elbow: mx-28
  neck_yaw: mx-28
  neck_pitch: mx-28
battery:
  cells: 3                      # 3S LiPo, 12.6 V full, 11.1 V nominal
  capacity_ah: 1.0              # a common kid-size pack (estimate)
  internal_resistance_ohm: 0.1  # three cells and wiring (estimate)
