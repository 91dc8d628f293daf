# kid20's joint map (docs/formats.md "Robot files"): the URDF joint behind each of the gait's
# joints, urdf_angle = sign * gait_angle + offset_rad. Found next to kid20.urdf by its name.
# kid20 has no upper-arm yaw and no waist: those joints are absent.
joints:
  r_hip_yaw: {urdf: j_pelvis_r}
  r_hip_roll: {urdf: j_thigh1_r}
  r_hip_pitch: {urdf: j_thigh2_r}
  r_knee: {urdf: j_tibia_r}
  r_ankle_pitch: {urdf: j_ankle1_r}
  r_ankle_roll: {urdf: j_ankle2_r}
  l_hip_yaw: {urdf: j_pelvis_l}
  l_hip_roll: {urdf: j_thigh1_l}
  l_hip_pitch: {urdf: j_thigh2_l, sign: -1}  # a mirrored servo: its axis is -y
  l_knee: {urdf: j_tibia_l, sign: -1}
  l_ankle_pitch: {urdf: j_ankle1_l, sign: -1}
  l_ankle_roll: {urdf: j_ankle2_l}
  r_shoulder_pitch: {urdf: j_shoulder_r}
  r_shoulder_roll: {urdf: j_high_arm_r}
  r_elbow: {urdf: j_low_arm_r}
  l_shoulder_pitch: {urdf: j_shoulder_l}
  l_shoulder_roll: {urdf: j_high_arm_l}
  l_elbow: {urdf: j_low_arm_l}
  neck_yaw: {urdf: j_pan}
  neck_pitch: {urdf: j_tilt}
# Defaults of `stride-gait generate --robot kid20.urdf` (its flags, without the dashes; a flag
# given on the command line wins): the MX-64s at 12 V need a slower step than the HIT-2's.
gait:
  step-time: 0.45
