#!/usr/bin/env python3
"""Generates hit2.urdf from the HIT-2 kinematic spec (docs/method.md §10).

Every link's mass is built from solid boxes: the link's frame (brackets, plates, electronics)
and the HSR-5990TG servos housed in it (40 x 20 x 40 mm, 67 g each, 24 in all). The mass,
centre of mass and full inertia tensor of each link are the exact sum of those boxes
(parallel-axis theorem), so they are physical by construction. Run:
    python3 data/robots/gen_hit2.py > data/robots/hit2.urdf
"""

# HSR-5990TG, commonly quoted (not datasheet-checked) at 7.4 V.
SERVO_EFFORT_NM = 2.94
SERVO_VELOCITY_RADPS = 7.48  # 0.14 s / 60 deg
SERVO_MASS_KG = 0.067
SERVO_SIZE = (0.040, 0.020, 0.040)


def box_inertia(m, s):
    x, y, z = s
    return [m * (y * y + z * z) / 12, m * (x * x + z * z) / 12, m * (x * x + y * y) / 12]


def compose(parts):
    """parts: list of (mass, size, pos). Returns mass, com, inertia [ixx,ixy,ixz,iyy,iyz,izz]."""
    m = sum(p[0] for p in parts)
    c = [sum(p[0] * p[2][i] for p in parts) / m for i in range(3)]
    I = [[0.0] * 3 for _ in range(3)]
    for pm, size, pos in parts:
        d = [pos[i] - c[i] for i in range(3)]
        ib = box_inertia(pm, size)
        dd = sum(v * v for v in d)
        for i in range(3):
            for j in range(3):
                I[i][j] += (ib[i] if i == j else 0.0) + pm * ((dd if i == j else 0.0) - d[i] * d[j])
    return m, c, [I[0][0], I[0][1], I[0][2], I[1][1], I[1][2], I[2][2]]


def servo(pos, rotated=False):
    size = (SERVO_SIZE[0], SERVO_SIZE[2], SERVO_SIZE[1]) if rotated else SERVO_SIZE
    return (SERVO_MASS_KG, size, pos)


def f(v):
    return "%.6g" % (0.0 if abs(v) < 1e-12 else v)


def v3(v):
    return " ".join(f(x) for x in v)


links = []  # (name, parts, collisions[(kind, params, xyz)])
joints = []  # (name, parent, child, xyz, axis, lo, hi)


def link(name, parts, collisions):
    links.append((name, parts, collisions))


def joint(name, parent, child, xyz, axis, lo, hi):
    joints.append((name, parent, child, xyz, axis, lo, hi))


# Pelvis: frame plate, waist_yaw servo, both hip_yaw servos (above the hip points).
link("pelvis",
     [(0.180, (0.080, 0.110, 0.030), (0.0, 0.0, -0.010)),
      servo((0.0, 0.0, 0.010), rotated=True),
      servo((0.0, -0.037, -0.015), rotated=True),
      servo((0.0, 0.037, -0.015), rotated=True)],
     [("box", (0.080, 0.120, 0.040), (0.0, 0.0, -0.010))])

for side, s, pre in (("right", -1.0, "r"), ("left", 1.0, "l")):
    y = 0.037 * s
    joint(pre + "_hip_yaw", "pelvis", pre + "_hip_yaw_link", (0.0, y, -0.035), (0, 0, 1), -1.0, 1.0)
    link(pre + "_hip_yaw_link",
         [(0.020, (0.040, 0.030, 0.010), (0.0, 0.0, 0.002)), servo((0.0, 0.0, -0.005))], [])
    joint(pre + "_hip_roll", pre + "_hip_yaw_link", pre + "_hip_roll_link", (0, 0, 0), (1, 0, 0),
          -0.8, 0.8)
    link(pre + "_hip_roll_link",
         [(0.030, (0.030, 0.040, 0.020), (0.0, 0.0, -0.005)), servo((0.0, 0.0, 0.0))], [])
    joint(pre + "_hip_pitch", pre + "_hip_roll_link", pre + "_thigh", (0, 0, 0), (0, 1, 0),
          -1.57, 1.57)
    link(pre + "_thigh",
         [(0.070, (0.030, 0.045, 0.080), (0.0, 0.0, -0.050)), servo((0.0, 0.0, -0.085))],
         [("box", (0.040, 0.045, 0.070), (0.0, 0.0, -0.050))])
    joint(pre + "_knee", pre + "_thigh", pre + "_shank", (0.0, 0.0, -0.100), (0, 1, 0), 0.0, 2.3)
    link(pre + "_shank",
         [(0.070, (0.030, 0.045, 0.080), (0.0, 0.0, -0.050)), servo((0.0, 0.0, -0.085))],
         [("box", (0.040, 0.045, 0.070), (0.0, 0.0, -0.050))])
    joint(pre + "_ankle_pitch", pre + "_shank", pre + "_ankle_link", (0.0, 0.0, -0.100), (0, 1, 0),
          -1.2, 1.2)
    link(pre + "_ankle_link",
         [(0.020, (0.030, 0.040, 0.010), (0.0, 0.0, 0.0)), servo((0.0, 0.0, -0.005), rotated=True)],
         [])
    joint(pre + "_ankle_roll", pre + "_ankle_link", pre + "_foot", (0, 0, 0), (1, 0, 0), -0.8, 0.8)
    link(pre + "_foot",
         [(0.070, (0.100, 0.064, 0.004), (0.0, 0.0, -0.028)),
          (0.030, (0.040, 0.040, 0.020), (0.0, 0.0, -0.016))],
         [("box", (0.100, 0.064, 0.012), (0.0, 0.0, -0.024))])

# Waist and torso: battery, PDA, C3024 board, tilt sensor, neck_yaw and shoulder_pitch servos.
joint("waist_yaw", "pelvis", "waist_yaw_link", (0.0, 0.0, 0.030), (0, 0, 1), -1.0, 1.0)
link("waist_yaw_link",
     [(0.030, (0.040, 0.050, 0.010), (0.0, 0.0, 0.0)), servo((0.0, 0.0, 0.005))], [])
joint("waist_pitch", "waist_yaw_link", "torso", (0, 0, 0), (0, 1, 0), -0.4, 0.8)
link("torso",
     [(0.150, (0.070, 0.120, 0.090), (0.0, 0.0, 0.055)),
      (0.250, (0.030, 0.070, 0.050), (-0.030, 0.0, 0.045)),  # Li-ion 7.4 V pack
      (0.170, (0.020, 0.075, 0.110), (0.030, 0.0, 0.060)),  # Acer n300 PDA
      (0.040, (0.005, 0.050, 0.040), (-0.045, 0.0, 0.080)),  # C3024 servo board
      (0.010, (0.020, 0.020, 0.010), (0.0, 0.0, 0.020)),  # tilt sensor
      servo((0.0, 0.0, 0.100), rotated=True),
      servo((0.0, -0.058, 0.085)), servo((0.0, 0.058, 0.085))],
     [("box", (0.080, 0.120, 0.100), (0.0, 0.0, 0.055))])

for side, s, pre in (("right", -1.0, "r"), ("left", 1.0, "l")):
    joint(pre + "_shoulder_pitch", "torso", pre + "_shoulder_link", (0.0, 0.075 * s, 0.085),
          (0, 1, 0), -1.57, 1.57)
    link(pre + "_shoulder_link",
         [(0.020, (0.030, 0.020, 0.030), (0.0, 0.008 * s, 0.0)), servo((0.0, 0.012 * s, -0.010))],
         [])
    joint(pre + "_shoulder_roll", pre + "_shoulder_link", pre + "_upper_arm_roll_link",
          (0.0, 0.015 * s, 0.0), (1, 0, 0), -1.57, 1.57)
    link(pre + "_upper_arm_roll_link",
         [(0.030, (0.030, 0.025, 0.040), (0.0, 0.005 * s, -0.020)), servo((0.0, 0.005 * s, -0.040))],
         [])
    joint(pre + "_upper_arm_yaw", pre + "_upper_arm_roll_link", pre + "_upper_arm",
          (0.0, 0.005 * s, -0.050), (0, 0, 1), -1.57, 1.57)
    link(pre + "_upper_arm",
         [(0.030, (0.030, 0.030, 0.030), (0.0, 0.0, -0.010)), servo((0.0, 0.0, -0.025))],
         [("box", (0.040, 0.035, 0.060), (0.0, 0.0, -0.020))])
    joint(pre + "_elbow", pre + "_upper_arm", pre + "_forearm", (0.0, 0.0, -0.045), (0, 1, 0),
          -1.57, 1.57)
    link(pre + "_forearm",
         [(0.070, (0.030, 0.030, 0.080), (0.0, 0.0, -0.045))],
         [("box", (0.030, 0.030, 0.080), (0.0, 0.0, -0.045))])

joint("neck_yaw", "torso", "neck_link", (0.0, 0.0, 0.095), (0, 0, 1), -1.57, 1.57)
link("neck_link", [(0.010, (0.030, 0.030, 0.010), (0.0, 0.0, 0.005)),
                   servo((0.0, 0.0, 0.020), rotated=True)], [])
joint("neck_pitch", "neck_link", "head", (0.0, 0.0, 0.030), (0, 1, 0), -0.4, 1.3)
link("head",
     [(0.062, (0.050, 0.060, 0.050), (0.0, 0.0, 0.005)),
      (0.100, (0.040, 0.070, 0.040), (0.015, 0.0, 0.005))],  # QuickCam Pro 5000
     [("box", (0.050, 0.060, 0.050), (0.0, 0.0, 0.005))])

out = []
w = out.append
w('<?xml version="1.0"?>')
w("<!-- HIT-2 (docs/method.md §10). GENERATED by data/robots/gen_hit2.py: edit that. -->")
w("<!-- x forward, y left, z up; zero pose: standing straight, arms down, head level. -->")
w("<!-- Servos: HSR-5990TG at 7.4 V as commonly quoted (not datasheet-checked): "
  "effort %s N m, velocity %s rad/s, %s kg each. -->" % (SERVO_EFFORT_NM, SERVO_VELOCITY_RADPS,
                                                         SERVO_MASS_KG))
w('<robot name="hit2">')
w('  <material name="frame"><color rgba="0.7 0.7 0.75 1"/></material>')
total = 0.0
for name, parts, cols in links:
    m, c, I = compose(parts)
    total += m
    w('  <link name="%s">' % name)
    w("    <inertial>")
    w('      <origin xyz="%s" rpy="0 0 0"/>' % v3(c))
    w('      <mass value="%s"/>' % f(m))
    w('      <inertia ixx="%s" ixy="%s" ixz="%s" iyy="%s" iyz="%s" izz="%s"/>' % tuple(f(x) for x in I))
    w("    </inertial>")
    for kind, p, xyz in cols:
        for tag in ("visual", "collision"):
            w("    <%s>" % tag)
            w('      <origin xyz="%s" rpy="0 0 0"/>' % v3(xyz))
            w('      <geometry><box size="%s"/></geometry>' % v3(p))
            if tag == "visual":
                w('      <material name="frame"/>')
            w("    </%s>" % tag)
    w("  </link>")
for name, parent, child, xyz, axis, lo, hi in joints:
    w('  <joint name="%s" type="revolute">' % name)
    w('    <parent link="%s"/>' % parent)
    w('    <child link="%s"/>' % child)
    w('    <origin xyz="%s" rpy="0 0 0"/>' % v3(xyz))
    w('    <axis xyz="%s"/>' % v3(axis))
    w('    <limit lower="%s" upper="%s" effort="%s" velocity="%s"/>'
      % (f(lo), f(hi), f(SERVO_EFFORT_NM), f(SERVO_VELOCITY_RADPS)))
    w("  </joint>")
# Fixed frames: the camera lens on the head, the tilt sensor on the torso.
w('  <link name="camera_link"/>')
w('  <joint name="camera_joint" type="fixed">')
w('    <parent link="head"/>')
w('    <child link="camera_link"/>')
w("    <!-- lens, 0.03 m in front of the neck_pitch axis; x along the optical axis -->")
w('    <origin xyz="0.03 0 0.005" rpy="0 0 0"/>')
w("  </joint>")
w('  <link name="imu_link"/>')
w('  <joint name="imu_joint" type="fixed">')
w('    <parent link="torso"/>')
w('    <child link="imu_link"/>')
w('    <origin xyz="0 0 0.02" rpy="0 0 0"/>')
w("  </joint>")
w("</robot>")
assert abs(total - 3.53) < 1e-9, total
print("\n".join(out))
