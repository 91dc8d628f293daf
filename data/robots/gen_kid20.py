#!/usr/bin/env python3
"""Writes data/robots/kid20.urdf: a 20-DoF kid-size humanoid (Darwin-OP-like joint names and
layout, about 0.47 m and 2.9 kg) driven by MX-64 servos in the legs and MX-28 in the arms and
neck. Inertias are those of solid boxes (cylinders, spheres) of each link's collision shape and
mass. Left-leg pitch joints turn about -y, as mirrored servos do on many kid-size robots; the
robot file kid20.robot.yaml gives them sign -1.

    python3 data/robots/gen_kid20.py > data/robots/kid20.urdf
"""

# Servo limits at 12 V (data/servos/mx-64.yaml, mx-28.yaml): stall torque N m, speed rad/s.
MX64 = (6.0, 6.597)
MX28 = (2.5, 5.76)


def box_inertia(m, x, y, z):
    return (m * (y * y + z * z) / 12, m * (x * x + z * z) / 12, m * (x * x + y * y) / 12)


def cylinder_inertia(m, r, h):
    side = m * (3 * r * r + h * h) / 12
    return (side, side, m * r * r / 2)


def sphere_inertia(m, r):
    i = 2 * m * r * r / 5
    return (i, i, i)


def fmt(v):
    return f"{v:.6g}"


def link(name, mass, com_z, shape=None, inertia_shape=None):
    """A link with its centre com_z below/above its frame; `shape` its collision primitive,
    `inertia_shape` the solid its inertia is computed from (default: the shape)."""
    solid = inertia_shape or shape
    kind, dims = solid
    if kind == "box":
        ixx, iyy, izz = box_inertia(mass, *dims)
    elif kind == "cylinder":
        ixx, iyy, izz = cylinder_inertia(mass, *dims)
    else:
        ixx, iyy, izz = sphere_inertia(mass, *dims)
    text = (f'  <link name="{name}"><inertial><origin xyz="0 0 {fmt(com_z)}"/>'
            f'<mass value="{fmt(mass)}"/><inertia ixx="{fmt(ixx)}" ixy="0" ixz="0" '
            f'iyy="{fmt(iyy)}" iyz="0" izz="{fmt(izz)}"/></inertial>\n')
    if shape:
        kind, dims = shape
        geometry = {
            "box": lambda d: f'<box size="{" ".join(fmt(v) for v in d)}"/>',
            "cylinder": lambda d: f'<cylinder radius="{fmt(d[0])}" length="{fmt(d[1])}"/>',
            "sphere": lambda d: f'<sphere radius="{fmt(d[0])}"/>',
        }[kind](dims)
        text += (f'    <collision><origin xyz="0 0 {fmt(com_z)}"/><geometry>{geometry}'
                 f'</geometry></collision>\n')
    return text + "  </link>\n"


def joint(name, parent, child, xyz, axis, lower, upper, servo):
    effort, velocity = servo
    return (f'  <joint name="{name}" type="revolute"><parent link="{parent}"/>'
            f'<child link="{child}"/><origin xyz="{" ".join(fmt(v) for v in xyz)}"/>'
            f'<axis xyz="{" ".join(fmt(v) for v in axis)}"/><limit lower="{fmt(lower)}" '
            f'upper="{fmt(upper)}" effort="{fmt(effort)}" velocity="{fmt(velocity)}"/></joint>\n')


def leg(side):
    s = "l" if side > 0 else "r"
    # The left leg's pitch servos are mirrored: their axis is -y, their angles the gait's negated.
    pitch = (0, -1, 0) if side > 0 else (0, 1, 0)
    flip = -1 if side > 0 else 1

    def limits(lo, hi):  # the gait's limits in the URDF's angle
        return (lo, hi) if flip > 0 else (-hi, -lo)

    out = joint(f"j_pelvis_{s}", "body", f"pelvis_{s}", (0, side * 0.04, -0.03), (0, 0, 1),
                -1.0, 1.0, MX64)
    out += link(f"pelvis_{s}", 0.03, -0.01, None, ("box", (0.03, 0.03, 0.02)))
    out += joint(f"j_thigh1_{s}", f"pelvis_{s}", f"thigh1_{s}", (0, 0, -0.02), (1, 0, 0),
                 -0.8, 0.8, MX64)
    out += link(f"thigh1_{s}", 0.20, 0, None, ("box", (0.04, 0.035, 0.04)))
    out += joint(f"j_thigh2_{s}", f"thigh1_{s}", f"thigh2_{s}", (0, 0, 0), pitch,
                 *limits(-1.57, 1.57), MX64)
    out += link(f"thigh2_{s}", 0.12, -0.046, ("box", (0.035, 0.04, 0.08)))
    out += joint(f"j_tibia_{s}", f"thigh2_{s}", f"tibia_{s}", (0, 0, -0.093), pitch,
                 *limits(0.0, 2.3), MX64)
    out += link(f"tibia_{s}", 0.08, -0.046, ("cylinder", (0.018, 0.08)))
    out += joint(f"j_ankle1_{s}", f"tibia_{s}", f"ankle1_{s}", (0, 0, -0.093), pitch,
                 *limits(-1.2, 1.2), MX64)
    out += link(f"ankle1_{s}", 0.20, 0, None, ("box", (0.04, 0.035, 0.04)))
    out += joint(f"j_ankle2_{s}", f"ankle1_{s}", f"foot_{s}", (0, 0, 0), (1, 0, 0), -0.8, 0.8,
                 MX64)
    out += link(f"foot_{s}", 0.08, -0.028, ("box", (0.104, 0.066, 0.01)))
    return out


def arm(side):
    s = "l" if side > 0 else "r"
    out = joint(f"j_shoulder_{s}", "body", f"shoulder_{s}", (0, side * 0.0814, 0.07), (0, 1, 0),
                -1.57, 1.57, MX28)
    out += link(f"shoulder_{s}", 0.03, 0, None, ("box", (0.02, 0.03, 0.02)))
    out += joint(f"j_high_arm_{s}", f"shoulder_{s}", f"high_arm_{s}", (0, side * 0.0148, 0),
                 (1, 0, 0), -1.57, 1.57, MX28)
    out += link(f"high_arm_{s}", 0.12, -0.04, ("box", (0.03, 0.03, 0.06)))
    out += joint(f"j_low_arm_{s}", f"high_arm_{s}", f"low_arm_{s}", (0, 0, -0.06), (0, 1, 0),
                 -1.57, 1.57, MX28)
    out += link(f"low_arm_{s}", 0.06, -0.045, ("box", (0.03, 0.03, 0.08)))
    return out


def main():
    out = ['<?xml version="1.0"?>\n',
           "<!-- kid20: a 20-DoF kid-size humanoid (Darwin-OP-like joint names), about 0.47 m and\n"
           "     2.9 kg. GENERATED by data/robots/gen_kid20.py: edit that. Its joint map is\n"
           "     kid20.robot.yaml, its servos kid20.servos.yaml (docs/robot.md). -->\n",
           '<robot name="kid20">\n']
    # Trunk: the controller, the 3S battery and the shoulder servos' mounts.
    out.append(link("body", 0.85, 0.03, ("box", (0.1, 0.12, 0.12))))
    out.append(leg(1))
    out.append(leg(-1))
    out.append(arm(1))
    out.append(arm(-1))
    out.append(joint("j_pan", "body", "neck", (0, 0, 0.095), (0, 0, 1), -1.57, 1.57, MX28))
    out.append(link("neck", 0.02, 0.015, None, ("box", (0.02, 0.02, 0.03))))
    out.append(joint("j_tilt", "neck", "head", (0, 0, 0.03), (0, 1, 0), -0.4, 1.3, MX28))
    out.append(link("head", 0.16, 0.035, ("sphere", (0.04,))))
    out.append('  <link name="camera_link"/>\n')
    out.append('  <joint name="j_camera" type="fixed"><parent link="head"/>'
               '<child link="camera_link"/><origin xyz="0.035 0 0.04"/></joint>\n')
    out.append("</robot>\n")
    print("".join(out), end="")


if __name__ == "__main__":
    main()
