<?xml version="1.0"?>
<!-- Test data (tests/data/sim): a 20-DoF kid-size humanoid with Darwin-OP-like joint names,
     about 0.45 m and 2.9 kg, collision boxes/cylinders/spheres, written for stride-sim tests. -->
<robot name="kid20">
  <link name="body"><inertial><origin xyz="0 0 0.03"/><mass value="0.98"/><inertia ixx="0.002352" ixy="0" ixz="0" iyy="0.00199267" iyz="0" izz="0.00199267"/></inertial>
    <collision><origin xyz="0 0 0.03"/><geometry><box size="0.1 0.12 0.12"/></geometry></collision>
    <visual><geometry><mesh filename="package://kid20/meshes/body.stl"/></geometry></visual>
  </link>
  <joint name="j_pelvis_l" type="revolute"><parent link="body"/><child link="pelvis_l"/><origin xyz="0 0.037 -0.03"/><axis xyz="0 0 1"/><limit lower="-2.6" upper="2.6" effort="2.5" velocity="5.6"/></joint>
  <link name="pelvis_l"><inertial><origin xyz="0 0 -0.01"/><mass value="0.03"/><inertia ixx="3.25e-06" ixy="0" ixz="0" iyy="3.25e-06" iyz="0" izz="4.5e-06"/></inertial>
    <visual><geometry><mesh filename="package://kid20/meshes/pelvis_l.stl"/></geometry></visual>
  </link>
  <joint name="j_thigh1_l" type="revolute"><parent link="pelvis_l"/><child link="thigh1_l"/><origin xyz="0 0 -0.02"/><axis xyz="1 0 0"/><limit lower="-2.6" upper="2.6" effort="2.5" velocity="5.6"/></joint>
  <link name="thigh1_l"><inertial><origin xyz="0 0 0"/><mass value="0.17"/><inertia ixx="4.00208e-05" ixy="0" ixz="0" iyy="4.53333e-05" iyz="0" izz="4.00208e-05"/></inertial>
    <visual><geometry><mesh filename="package://kid20/meshes/thigh1_l.stl"/></geometry></visual>
  </link>
  <joint name="j_thigh2_l" type="revolute"><parent link="thigh1_l"/><child link="thigh2_l"/><origin xyz="0 0 0"/><axis xyz="0 1 0"/><limit lower="-2.6" upper="2.6" effort="2.5" velocity="5.6"/></joint>
  <link name="thigh2_l"><inertial><origin xyz="0 0 -0.046"/><mass value="0.12"/><inertia ixx="0.00010249" ixy="0" ixz="0" iyy="9.874e-05" iyz="0" izz="2.825e-05"/></inertial>
    <collision><origin xyz="0 0 -0.046"/><geometry><box size="0.035 0.04 0.08"/></geometry></collision>
    <visual><geometry><mesh filename="package://kid20/meshes/thigh2_l.stl"/></geometry></visual>
  </link>
  <joint name="j_tibia_l" type="revolute"><parent link="thigh2_l"/><child link="tibia_l"/><origin xyz="0 0 -0.093"/><axis xyz="0 1 0"/><limit lower="-0.1" upper="2.2" effort="2.5" velocity="5.6"/></joint>
  <link name="tibia_l"><inertial><origin xyz="0 0 -0.046"/><mass value="0.07"/><inertia ixx="5.97858e-05" ixy="0" ixz="0" iyy="5.75983e-05" iyz="0" izz="1.64792e-05"/></inertial>
    <collision><origin xyz="0 0 -0.046"/><geometry><cylinder radius="0.018" length="0.08"/></geometry></collision>
    <visual><geometry><mesh filename="package://kid20/meshes/tibia_l.stl"/></geometry></visual>
  </link>
  <joint name="j_ankle1_l" type="revolute"><parent link="tibia_l"/><child link="ankle1_l"/><origin xyz="0 0 -0.093"/><axis xyz="0 1 0"/><limit lower="-2.6" upper="2.6" effort="2.5" velocity="5.6"/></joint>
  <link name="ankle1_l"><inertial><origin xyz="0 0 0"/><mass value="0.17"/><inertia ixx="4.00208e-05" ixy="0" ixz="0" iyy="4.53333e-05" iyz="0" izz="4.00208e-05"/></inertial>
    <visual><geometry><mesh filename="package://kid20/meshes/ankle1_l.stl"/></geometry></visual>
  </link>
  <joint name="j_ankle2_l" type="revolute"><parent link="ankle1_l"/><child link="foot_l"/><origin xyz="0 0 0"/><axis xyz="1 0 0"/><limit lower="-2.6" upper="2.6" effort="2.5" velocity="5.6"/></joint>
  <link name="foot_l"><inertial><origin xyz="0 0 -0.028"/><mass value="0.08"/><inertia ixx="2.97067e-05" ixy="0" ixz="0" iyy="7.27733e-05" iyz="0" izz="0.000101147"/></inertial>
    <collision><origin xyz="0 0 -0.028"/><geometry><box size="0.104 0.066 0.01"/></geometry></collision>
    <visual><geometry><mesh filename="package://kid20/meshes/foot_l.stl"/></geometry></visual>
  </link>
  <joint name="j_shoulder_l" type="revolute"><parent link="body"/><child link="shoulder_l"/><origin xyz="0 0.0814 0.07"/><axis xyz="0 1 0"/><limit lower="-2.6" upper="2.6" effort="2.5" velocity="5.6"/></joint>
  <link name="shoulder_l"><inertial><origin xyz="0 0 0"/><mass value="0.03"/><inertia ixx="3.25e-06" ixy="0" ixz="0" iyy="2e-06" iyz="0" izz="3.25e-06"/></inertial>
    <visual><geometry><mesh filename="package://kid20/meshes/shoulder_l.stl"/></geometry></visual>
  </link>
  <joint name="j_high_arm_l" type="revolute"><parent link="shoulder_l"/><child link="high_arm_l"/><origin xyz="0 0.0148 0"/><axis xyz="1 0 0"/><limit lower="-2.6" upper="2.6" effort="2.5" velocity="5.6"/></joint>
  <link name="high_arm_l"><inertial><origin xyz="0 0 -0.04"/><mass value="0.17"/><inertia ixx="6.375e-05" ixy="0" ixz="0" iyy="6.375e-05" iyz="0" izz="2.55e-05"/></inertial>
    <collision><origin xyz="0 0 -0.04"/><geometry><box size="0.03 0.03 0.06"/></geometry></collision>
    <visual><geometry><mesh filename="package://kid20/meshes/high_arm_l.stl"/></geometry></visual>
  </link>
  <joint name="j_low_arm_l" type="revolute"><parent link="high_arm_l"/><child link="low_arm_l"/><origin xyz="0 0 -0.06"/><axis xyz="0 1 0"/><limit lower="-2.6" upper="2.6" effort="2.5" velocity="5.6"/></joint>
  <link name="low_arm_l"><inertial><origin xyz="0 0 -0.045"/><mass value="0.06"/><inertia ixx="3.65e-05" ixy="0" ixz="0" iyy="3.65e-05" iyz="0" izz="9e-06"/></inertial>
    <collision><origin xyz="0 0 -0.045"/><geometry><box size="0.03 0.03 0.08"/></geometry></collision>
    <visual><geometry><mesh filename="package://kid20/meshes/low_arm_l.stl"/></geometry></visual>
  </link>
  <joint name="j_pelvis_r" type="revolute"><parent link="body"/><child link="pelvis_r"/><origin xyz="0 -0.037 -0.03"/><axis xyz="0 0 1"/><limit lower="-2.6" upper="2.6" effort="2.5" velocity="5.6"/></joint>
  <link name="pelvis_r"><inertial><origin xyz="0 0 -0.01"/><mass value="0.03"/><inertia ixx="3.25e-06" ixy="0" ixz="0" iyy="3.25e-06" iyz="0" izz="4.5e-06"/></inertial>
    <visual><geometry><mesh filename="package://kid20/meshes/pelvis_r.stl"/></geometry></visual>
  </link>
  <joint name="j_thigh1_r" type="revolute"><parent link="pelvis_r"/><child link="thigh1_r"/><origin xyz="0 0 -0.02"/><axis xyz="1 0 0"/><limit lower="-2.6" upper="2.6" effort="2.5" velocity="5.6"/></joint>
  <link name="thigh1_r"><inertial><origin xyz="0 0 0"/><mass value="0.17"/><inertia ixx="4.00208e-05" ixy="0" ixz="0" iyy="4.53333e-05" iyz="0" izz="4.00208e-05"/></inertial>
    <visual><geometry><mesh filename="package://kid20/meshes/thigh1_r.stl"/></geometry></visual>
  </link>
  <joint name="j_thigh2_r" type="revolute"><parent link="thigh1_r"/><child link="thigh2_r"/><origin xyz="0 0 0"/><axis xyz="0 1 0"/><limit lower="-2.6" upper="2.6" effort="2.5" velocity="5.6"/></joint>
  <link name="thigh2_r"><inertial><origin xyz="0 0 -0.046"/><mass value="0.12"/><inertia ixx="0.00010249" ixy="0" ixz="0" iyy="9.874e-05" iyz="0" izz="2.825e-05"/></inertial>
    <collision><origin xyz="0 0 -0.046"/><geometry><box size="0.035 0.04 0.08"/></geometry></collision>
    <visual><geometry><mesh filename="package://kid20/meshes/thigh2_r.stl"/></geometry></visual>
  </link>
  <joint name="j_tibia_r" type="revolute"><parent link="thigh2_r"/><child link="tibia_r"/><origin xyz="0 0 -0.093"/><axis xyz="0 1 0"/><limit lower="-0.1" upper="2.2" effort="2.5" velocity="5.6"/></joint>
  <link name="tibia_r"><inertial><origin xyz="0 0 -0.046"/><mass value="0.07"/><inertia ixx="5.97858e-05" ixy="0" ixz="0" iyy="5.75983e-05" iyz="0" izz="1.64792e-05"/></inertial>
    <collision><origin xyz="0 0 -0.046"/><geometry><cylinder radius="0.018" length="0.08"/></geometry></collision>
    <visual><geometry><mesh filename="package://kid20/meshes/tibia_r.stl"/></geometry></visual>
  </link>
  <joint name="j_ankle1_r" type="revolute"><parent link="tibia_r"/><child link="ankle1_r"/><origin xyz="0 0 -0.093"/><axis xyz="0 1 0"/><limit lower="-2.6" upper="2.6" effort="2.5" velocity="5.6"/></joint>
  <link name="ankle1_r"><inertial><origin xyz="0 0 0"/><mass value="0.17"/><inertia ixx="4.00208e-05" ixy="0" ixz="0" iyy="4.53333e-05" iyz="0" izz="4.00208e-05"/></inertial>
    <visual><geometry><mesh filename="package://kid20/meshes/ankle1_r.stl"/></geometry></visual>
  </link>
  <joint name="j_ankle2_r" type="revolute"><parent link="ankle1_r"/><child link="foot_r"/><origin xyz="0 0 0"/><axis xyz="1 0 0"/><limit lower="-2.6" upper="2.6" effort="2.5" velocity="5.6"/></joint>
  <link name="foot_r"><inertial><origin xyz="0 0 -0.028"/><mass value="0.08"/><inertia ixx="2.97067e-05" ixy="0" ixz="0" iyy="7.27733e-05" iyz="0" izz="0.000101147"/></inertial>
    <collision><origin xyz="0 0 -0.028"/><geometry><box size="0.104 0.066 0.01"/></geometry></collision>
    <visual><geometry><mesh filename="package://kid20/meshes/foot_r.stl"/></geometry></visual>
  </link>
  <joint name="j_shoulder_r" type="revolute"><parent link="body"/><child link="shoulder_r"/><origin xyz="0 -0.0814 0.07"/><axis xyz="0 1 0"/><limit lower="-2.6" upper="2.6" effort="2.5" velocity="5.6"/></joint>
  <link name="shoulder_r"><inertial><origin xyz="0 0 0"/><mass value="0.03"/><inertia ixx="3.25e-06" ixy="0" ixz="0" iyy="2e-06" iyz="0" izz="3.25e-06"/></inertial>
    <visual><geometry><mesh filename="package://kid20/meshes/shoulder_r.stl"/></geometry></visual>
  </link>
  <joint name="j_high_arm_r" type="revolute"><parent link="shoulder_r"/><child link="high_arm_r"/><origin xyz="0 -0.0148 0"/><axis xyz="1 0 0"/><limit lower="-2.6" upper="2.6" effort="2.5" velocity="5.6"/></joint>
  <link name="high_arm_r"><inertial><origin xyz="0 0 -0.04"/><mass value="0.17"/><inertia ixx="6.375e-05" ixy="0" ixz="0" iyy="6.375e-05" iyz="0" izz="2.55e-05"/></inertial>
    <collision><origin xyz="0 0 -0.04"/><geometry><box size="0.03 0.03 0.06"/></geometry></collision>
    <visual><geometry><mesh filename="package://kid20/meshes/high_arm_r.stl"/></geometry></visual>
  </link>
  <joint name="j_low_arm_r" type="revolute"><parent link="high_arm_r"/><child link="low_arm_r"/><origin xyz="0 0 -0.06"/><axis xyz="0 1 0"/><limit lower="-2.6" upper="2.6" effort="2.5" velocity="5.6"/></joint>
  <link name="low_arm_r"><inertial><origin xyz="0 0 -0.045"/><mass value="0.06"/><inertia ixx="3.65e-05" ixy="0" ixz="0" iyy="3.65e-05" iyz="0" izz="9e-06"/></inertial>
    <collision><origin xyz="0 0 -0.045"/><geometry><box size="0.03 0.03 0.08"/></geometry></collision>
    <visual><geometry><mesh filename="package://kid20/meshes/low_arm_r.stl"/></geometry></visual>
  </link>
  <joint name="j_pan" type="revolute"><parent link="body"/><child link="neck"/><origin xyz="0 0 0.095"/><axis xyz="0 0 1"/><limit lower="-2.6" upper="2.6" effort="2.5" velocity="5.6"/></joint>
  <link name="neck"><inertial><origin xyz="0 0 0.015"/><mass value="0.02"/><inertia ixx="2.16667e-06" ixy="0" ixz="0" iyy="2.16667e-06" iyz="0" izz="1.33333e-06"/></inertial>
    <visual><geometry><mesh filename="package://kid20/meshes/neck.stl"/></geometry></visual>
  </link>
  <joint name="j_tilt" type="revolute"><parent link="neck"/><child link="head"/><origin xyz="0 0 0.03"/><axis xyz="0 1 0"/><limit lower="-2.6" upper="2.6" effort="2.5" velocity="5.6"/></joint>
  <link name="head"><inertial><origin xyz="0 0 0.035"/><mass value="0.15"/><inertia ixx="0.00014125" ixy="0" ixz="0" iyy="0.00010625" iyz="0" izz="0.000125"/></inertial>
    <collision><origin xyz="0 0 0.035"/><geometry><sphere radius="0.04"/></geometry></collision>
    <visual><geometry><mesh filename="package://kid20/meshes/head.stl"/></geometry></visual>
  </link>
  <link name="camera_link"/>
  <joint name="j_camera" type="fixed"><parent link="head"/><child link="camera_link"/><origin xyz="0.035 0 0.04"/></joint>
</robot>
