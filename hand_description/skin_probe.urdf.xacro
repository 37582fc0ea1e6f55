<?xml version="1.0"?>
<!--
  The contact probe's rig with the orifice's skin (harness.trials.contact_probe, docs/skin.md):
  a fingertip block on a vertical linear stage, its 16 x 30 mm face carrying the skin as a pad on
  a prismatic joint, as each distal phalanx of rsrx_hand.urdf.xacro carries it. The probe
  without the skin presses a free 7 g pad of the same face (harness.trials.friction); here the
  block and the skin together weigh those 7 g.

  Frames: the root `probe_base` is welded at the world origin. The stage joint `probe_stage`
  (z up) carries `probe_block`, whose top face is at z = surface_top_m + 10 mm at q = 0; the
  skin joint `probe_skin` (axis -z, the pad's outward normal: q > 0 stretched, q < 0
  compressed) carries `probe_pad`, whose bottom face touches the surface at q = 0; the frame
  `probe_orifice` is the centre of that face, z along the outward normal.
-->
<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="skin_probe">
  <xacro:arg name="surface_top_m" default="0.0"/>
  <xacro:arg name="skin_thickness_m" default="0.002"/>
  <xacro:arg name="skin_density_kgm3" default="1100.0"/>
  <xacro:arg name="probe_mass_kg" default="0.007"/>

  <xacro:property name="sx" value="0.016"/>
  <xacro:property name="sy" value="0.030"/>
  <xacro:property name="height" value="0.010"/>
  <xacro:property name="skin_t" value="$(arg skin_thickness_m)"/>
  <xacro:property name="pad_mass" value="${float($(arg skin_density_kgm3)) * skin_t * sx * sy}"/>
  <xacro:property name="block_mass" value="${float($(arg probe_mass_kg)) - pad_mass}"/>
  <xacro:property name="block_h" value="${height - skin_t}"/>

  <xacro:macro name="box_link" params="name mass hz oz">
    <link name="${name}">
      <inertial>
        <origin xyz="0 0 ${oz}" rpy="0 0 0"/>
        <mass value="${mass}"/>
        <inertia ixx="${mass / 12.0 * (sy * sy + hz * hz)}" ixy="0" ixz="0"
                 iyy="${mass / 12.0 * (sx * sx + hz * hz)}" iyz="0"
                 izz="${mass / 12.0 * (sx * sx + sy * sy)}"/>
      </inertial>
      <visual>
        <origin xyz="0 0 ${oz}" rpy="0 0 0"/>
        <geometry><box size="${sx} ${sy} ${hz}"/></geometry>
      </visual>
      <collision>
        <origin xyz="0 0 ${oz}" rpy="0 0 0"/>
        <geometry><box size="${sx} ${sy} ${hz}"/></geometry>
      </collision>
    </link>
  </xacro:macro>

  <link name="probe_base">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1e-4"/>
      <inertia ixx="1e-10" ixy="0" ixz="0" iyy="1e-10" iyz="0" izz="1e-10"/>
    </inertial>
  </link>
  <joint name="probe_stage" type="prismatic">
    <origin xyz="0 0 ${float($(arg surface_top_m)) + height}" rpy="0 0 0"/>
    <parent link="probe_base"/>
    <child link="probe_block"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.05" upper="0.05" effort="100.0" velocity="10.0"/>
  </joint>
  <xacro:box_link name="probe_block" mass="${block_mass}" hz="${block_h}" oz="${-0.5 * block_h}"/>
  <joint name="probe_skin" type="prismatic">
    <origin xyz="0 0 ${-block_h}" rpy="0 0 0"/>
    <parent link="probe_block"/>
    <child link="probe_pad"/>
    <axis xyz="0 0 -1"/>
    <limit lower="${-skin_t}" upper="${skin_t}" effort="100.0" velocity="10.0"/>
  </joint>
  <xacro:box_link name="probe_pad" mass="${pad_mass}" hz="${skin_t}" oz="${-0.5 * skin_t}"/>
  <joint name="probe_orifice_joint" type="fixed">
    <origin xyz="0 0 ${-skin_t}" rpy="${pi} 0 0"/>
    <parent link="probe_pad"/>
    <child link="probe_orifice"/>
  </joint>
  <link name="probe_orifice">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1e-4"/>
      <inertia ixx="1e-10" ixy="0" ixz="0" iyy="1e-10" iyz="0" izz="1e-10"/>
    </inertial>
  </link>
</robot>
