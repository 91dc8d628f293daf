<?xml version="1.0"?>
<!-- The fault of the Darwin-OP URDF in bit-bots/robotis_op_common (not redistributed, see
     tests/data/robots/PROVENANCE.md), written anew: ROS-style massless frames (1e-9 kg, zero
     inertia) on fixed joints, and a 1 kg trunk 0.1 m across whose inertia (moments of kg m^2)
     gives a radius of gyration of metres. The loader takes the frames and refuses the trunk. -->
<robot name="implausible_inertia">
  <link name="base_link">
    <inertial>
      <mass value="1e-9"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>
    </inertial>
  </link>
  <link name="imu_frame">
    <inertial>
      <mass value="1e-9"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>
    </inertial>
  </link>
  <joint name="base_link_to_imu" type="fixed">
    <parent link="base_link"/>
    <child link="imu_frame"/>
  </joint>
  <link name="body">
    <inertial>
      <origin xyz="0 0 -0.02"/>
      <mass value="1.0"/>
      <inertia ixx="3.1" ixy="0" ixz="0" iyy="6.4" iyz="0" izz="5.3"/>
    </inertial>
    <collision>
      <origin xyz="-0.02 0 -0.035"/>
      <geometry><box size="0.10 0.11 0.11"/></geometry>
    </collision>
  </link>
  <joint name="base_link_to_body" type="fixed">
    <parent link="base_link"/>
    <child link="body"/>
    <origin xyz="0 0 0.3"/>
  </joint>
  <link name="arm">
    <inertial>
      <origin xyz="0 0 -0.03"/>
      <mass value="0.1"/>
      <inertia ixx="3e-5" ixy="0" ixz="0" iyy="3e-5" iyz="0" izz="1e-5"/>
    </inertial>
    <collision>
      <origin xyz="0 0 -0.03"/>
      <geometry><box size="0.03 0.03 0.06"/></geometry>
    </collision>
  </link>
  <joint name="shoulder" type="revolute">
    <parent link="body"/>
    <child link="arm"/>
    <origin xyz="0 0.06 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="2.8" velocity="5.6"/>
  </joint>
</robot>
