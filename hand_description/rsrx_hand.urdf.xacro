<?xml version="1.0"?>
<!--
  The RSRX hand (Stuart et al., T-RO 2019, Sec. II, Figs. 2-3): one palm, four tendon-driven
  underactuated fingers in two opposing pairs, staggered laterally so that they slip past each
  other (Fig. 2f), three revolute flexure joints per finger, and a suction orifice at the
  proximal end of each distal pad (Fig. 3c).

  Frames: the base link `palm` is the grasp frame of Sec. IV. Its origin is the centre of the
  palm surface; x runs across the palm between the opposing fingers, y points away from the palm
  (the direction the fingers extend), z is lateral (the long axis of a tube held in the hand).
  Positive joint angles curl each finger towards the opposing side.

  Every number below is listed, with its source, in hand_description/README.md. Collision
  geometry uses boxes only (DART silently drops capsules). Every link carries a real inertial
  (engines give a missing one 1 kg).
-->
<robot xmlns:xacro="http://www.ro.org/wiki/xacro" name="rsrx_hand">

  <xacro:arg name="joints_per_finger" default="3"/>
  <xacro:arg name="orifice_diameter_m" default="0.005171"/>
  <xacro:arg name="pad_width_m" default="0.016"/>
  <xacro:arg name="finger_length_m" default="0.120"/>
  <xacro:arg name="phalanx_thickness_m" default="0.012"/>
  <xacro:arg name="palm_span_m" default="0.090"/>
  <xacro:arg name="joint_upper_rad" default="1.6"/>
  <xacro:arg name="open_angle_rad" default="1.35"/>
  <xacro:arg name="orifice_offset_m" default="0.008"/>
  <xacro:arg name="phalanx_density_kgm3" default="1150.0"/>
  <xacro:arg name="finger_stagger_m" default="0.020"/>
  <!-- The orifice's rubber skin (Fig. 3c): with skin=true each distal phalanx carries its
       inner face as a separate pad link on a prismatic joint `<finger>_skin` along the pad
       normal, the harness's spring-damper (hand_description/mechanics.yaml, `skin`,
       harness.model.skin). The outer envelope and the orifice's rest pose are those of the
       hand without it: the phalanx's box loses the skin's thickness on that face. -->
  <xacro:arg name="skin" default="false"/>
  <xacro:arg name="skin_thickness_m" default="0.002"/>
  <xacro:arg name="skin_density_kgm3" default="1100.0"/>

  <xacro:property name="n_joints" value="${int($(arg joints_per_finger))}"/>
  <xacro:property name="finger_length" value="$(arg finger_length_m)"/>
  <xacro:property name="thickness" value="$(arg phalanx_thickness_m)"/>
  <xacro:property name="width" value="$(arg pad_width_m)"/>
  <xacro:property name="half_span" value="${0.5 * $(arg palm_span_m)}"/>
  <xacro:property name="density" value="$(arg phalanx_density_kgm3)"/>
  <xacro:property name="stagger" value="$(arg finger_stagger_m)"/>
  <xacro:property name="skin" value="${'$(arg skin)'.lower() in ('true', '1')}"/>
  <xacro:property name="skin_t" value="${float($(arg skin_thickness_m)) if skin else 0.0}"/>
  <!-- Three phalanges split the finger 46 % / 29 % / 25 % (proximal to distal), as drawn in
       Fig. 2(f) and Fig. 3(a); any other joint count splits it evenly. -->
  <xacro:property name="lengths"
      value="${[0.4583 * finger_length, 0.2917 * finger_length, 0.25 * finger_length] if n_joints == 3 else [finger_length / n_joints] * n_joints}"/>

  <xacro:macro name="box_inertial" params="mass sx sy sz oy ox:=0">
    <inertial>
      <origin xyz="${ox} ${oy} 0" rpy="0 0 0"/>
      <mass value="${mass}"/>
      <inertia ixx="${mass / 12.0 * (sy * sy + sz * sz)}" ixy="0" ixz="0"
               iyy="${mass / 12.0 * (sx * sx + sz * sz)}" iyz="0"
               izz="${mass / 12.0 * (sx * sx + sy * sy)}"/>
    </inertial>
  </xacro:macro>

  <link name="palm">
    <xacro:box_inertial mass="0.300" sx="${2 * half_span + 0.02}" sy="0.020" sz="0.080" oy="-0.010"/>
    <visual>
      <origin xyz="0 -0.010 0" rpy="0 0 0"/>
      <geometry><box size="${2 * half_span + 0.02} 0.020 0.080"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 -0.010 0" rpy="0 0 0"/>
      <geometry><box size="${2 * half_span + 0.02} 0.020 0.080"/></geometry>
    </collision>
  </link>

  <!-- One phalanx and the joint before it; recursive down the finger. `sign` is +1 for a
       finger on the -x side (it curls towards +x, about -z) and -1 for the +x side. -->
  <xacro:macro name="phalanx" params="finger sign index parent base_x base_z">
    <xacro:property name="length" value="${lengths[index - 1]}"/>
    <xacro:property name="mass" value="${density * thickness * length * width}"/>
    <joint name="${finger}_j${index}" type="revolute">
      <xacro:if value="${index == 1}">
        <origin xyz="${base_x} 0 ${base_z}" rpy="0 0 0"/>
      </xacro:if>
      <xacro:unless value="${index == 1}">
        <origin xyz="0 ${lengths[index - 2]} 0" rpy="0 0 0"/>
      </xacro:unless>
      <parent link="${parent}"/>
      <child link="${finger}_p${index}"/>
      <axis xyz="0 0 ${-sign}"/>
      <!-- The base joint opens outwards to lie about 13 deg above the palm plane at rest, so
           that closing sweeps the region beside the palm (Fig. 7's 12 and 30 deg rays). -->
      <limit lower="${-$(arg open_angle_rad) if index == 1 else 0.0}" upper="$(arg joint_upper_rad)"
             effort="10.0" velocity="20.0"/>
    </joint>
    <link name="${finger}_p${index}">
      <xacro:if value="${skin and index == n_joints}">
        <!-- With the skin, the distal phalanx's box stops the skin's thickness short of its
             inner face (the face at x = sign thickness / 2) and the pad fills that layer. -->
        <xacro:property name="core" value="${thickness - skin_t}"/>
        <xacro:box_inertial mass="${density * core * length * width}" sx="${core}" sy="${length}"
                            sz="${width}" oy="${0.5 * length}" ox="${-sign * 0.5 * skin_t}"/>
        <visual>
          <origin xyz="${-sign * 0.5 * skin_t} ${0.5 * length} 0" rpy="0 0 0"/>
          <geometry><box size="${core} ${length} ${width}"/></geometry>
        </visual>
        <collision>
          <origin xyz="${-sign * 0.5 * skin_t} ${0.5 * length} 0" rpy="0 0 0"/>
          <geometry><box size="${core} ${length} ${width}"/></geometry>
        </collision>
      </xacro:if>
      <xacro:unless value="${skin and index == n_joints}">
        <xacro:box_inertial mass="${mass}" sx="${thickness}" sy="${length}" sz="${width}"
                            oy="${0.5 * length}"/>
        <visual>
          <origin xyz="0 ${0.5 * length} 0" rpy="0 0 0"/>
          <geometry><box size="${thickness} ${length} ${width}"/></geometry>
        </visual>
        <collision>
          <origin xyz="0 ${0.5 * length} 0" rpy="0 0 0"/>
          <geometry><box size="${thickness} ${length} ${width}"/></geometry>
        </collision>
      </xacro:unless>
    </link>
    <xacro:if value="${index &lt; n_joints}">
      <xacro:phalanx finger="${finger}" sign="${sign}" index="${index + 1}"
                     parent="${finger}_p${index}" base_x="0" base_z="0"/>
    </xacro:if>
    <xacro:if value="${index == n_joints}">
      <!-- The suction orifice (Fig. 3c): at the proximal end of the distal pad, on the face
           towards the opposing fingers, z along the pad's outward normal. -->
      <xacro:if value="${skin}">
        <!-- The skin: q > 0 moves the pad outwards (the skin stretched), q < 0 into the
             phalanx (compressed); the stops are one thickness either way. -->
        <joint name="${finger}_skin" type="prismatic">
          <origin xyz="${sign * 0.5 * (thickness - skin_t)} 0 0" rpy="0 0 0"/>
          <parent link="${finger}_p${index}"/>
          <child link="${finger}_pad"/>
          <axis xyz="${sign} 0 0"/>
          <limit lower="${-skin_t}" upper="${skin_t}" effort="100.0" velocity="10.0"/>
        </joint>
        <link name="${finger}_pad">
          <xacro:box_inertial mass="${float($(arg skin_density_kgm3)) * skin_t * length * width}"
                              sx="${skin_t}" sy="${length}" sz="${width}" oy="${0.5 * length}"/>
          <visual>
            <origin xyz="0 ${0.5 * length} 0" rpy="0 0 0"/>
            <geometry><box size="${skin_t} ${length} ${width}"/></geometry>
          </visual>
          <collision>
            <origin xyz="0 ${0.5 * length} 0" rpy="0 0 0"/>
            <geometry><box size="${skin_t} ${length} ${width}"/></geometry>
          </collision>
        </link>
      </xacro:if>
      <joint name="${finger}_orifice_joint" type="fixed">
        <origin xyz="${sign * 0.5 * (thickness if not skin else skin_t)} $(arg orifice_offset_m) 0"
                rpy="0 ${sign * pi / 2} 0"/>
        <parent link="${finger + ('_pad' if skin else '_p' + str(index))}"/>
        <child link="${finger}_orifice"/>
      </joint>
      <link name="${finger}_orifice">
        <inertial>
          <origin xyz="0 0 0" rpy="0 0 0"/>
          <mass value="1e-4"/>
          <inertia ixx="1e-10" ixy="0" ixz="0" iyy="1e-10" iyz="0" izz="1e-10"/>
        </inertial>
      </link>
    </xacro:if>
  </xacro:macro>

  <!-- Two opposing pairs 40 mm apart, each staggered laterally by one finger width plus 4 mm
       (Fig. 2f; `finger_stagger_m`, 0 lines each pair up). -->
  <xacro:phalanx finger="left_rear" sign="1" index="1" parent="palm"
                 base_x="${-half_span}" base_z="${-0.020 - 0.5 * stagger}"/>
  <xacro:phalanx finger="left_front" sign="1" index="1" parent="palm"
                 base_x="${-half_span}" base_z="${0.020 - 0.5 * stagger}"/>
  <xacro:phalanx finger="right_rear" sign="-1" index="1" parent="palm"
                 base_x="${half_span}" base_z="${-0.020 + 0.5 * stagger}"/>
  <xacro:phalanx finger="right_front" sign="-1" index="1" parent="palm"
                 base_x="${half_span}" base_z="${0.020 + 0.5 * stagger}"/>

  <!-- Orifice diameter is carried for the harness (21 mm^2, Sec. II-B); it has no geometry. -->
  <xacro:property name="orifice_diameter" value="$(arg orifice_diameter_m)"/>
</robot>
