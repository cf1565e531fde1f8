<?xml version="1.0"?>
<!-- Written by pickarm 0.1.0 from model `ur5`; SI units (m, rad, kg). -->
<robot name="ur5">
  <link name="base">
  </link>
  <link name="shoulder_pan_link">
    <inertial>
      <origin xyz="0 0 0.0445795" rpy="0 0 0"/>
      <mass value="0.6721747182464699"/>
      <inertia ixx="0.0005946350511950889" ixy="0" ixz="0" iyy="0.0005946350511950889" iyz="0" izz="0.0002987139648309859"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0445795" rpy="0 0 0"/>
      <geometry><cylinder radius="0.029812725" length="0.089159"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.0445795" rpy="0 0 0"/>
      <geometry><cylinder radius="0.029812725" length="0.089159"/></geometry>
    </collision>
  </link>
  <link name="shoulder_lift_link">
    <inertial>
      <origin xyz="-0.2125 0 0" rpy="0 0 0"/>
      <mass value="3.204098916034833"/>
      <inertia ixx="0.0014238992704401015" ixy="0" ixz="0" iyy="0.04894031352761935" iyz="0" izz="0.04894031352761935"/>
    </inertial>
    <visual>
      <origin xyz="-0.2125 0 0" rpy="0 -1.5707963267948966 0"/>
      <geometry><cylinder radius="0.029812725" length="0.425"/></geometry>
    </visual>
    <collision>
      <origin xyz="-0.2125 0 0" rpy="0 -1.5707963267948966 0"/>
      <geometry><cylinder radius="0.029812725" length="0.425"/></geometry>
    </collision>
  </link>
  <link name="elbow_link">
    <inertial>
      <origin xyz="-0.19612500000000005 0 0" rpy="0 0 0"/>
      <mass value="2.9571948230933254"/>
      <inertia ixx="0.0013141752678355995" ixy="0" ixz="0" iyy="0.038573269326069096" iyz="0" izz="0.038573269326069096"/>
    </inertial>
    <visual>
      <origin xyz="-0.19612500000000002 0 0" rpy="0 -1.5707963267948966 0"/>
      <geometry><cylinder radius="0.029812725" length="0.39225000000000004"/></geometry>
    </visual>
    <collision>
      <origin xyz="-0.19612500000000002 0 0" rpy="0 -1.5707963267948966 0"/>
      <geometry><cylinder radius="0.029812725" length="0.39225000000000004"/></geometry>
    </collision>
  </link>
  <link name="wrist_1_link">
    <inertial>
      <origin xyz="0 0 0.054575" rpy="0 0 0"/>
      <mass value="0.8228879922004754"/>
      <inertia ixx="0.0009998170170521842" ixy="0" ixz="0" iyy="0.0009998170170521842" iyz="0" izz="0.0003656908361612637"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.054575" rpy="0 0 0"/>
      <geometry><cylinder radius="0.029812725" length="0.10915"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.054575" rpy="0 0 0"/>
      <geometry><cylinder radius="0.029812725" length="0.10915"/></geometry>
    </collision>
  </link>
  <link name="wrist_2_link">
    <inertial>
      <origin xyz="0 0 0.047325" rpy="0 0 0"/>
      <mass value="0.7135716762416399"/>
      <inertia ixx="0.0006912736445476251" ixy="0" ixz="0" iyy="0.0006912736445476251" iyz="0" izz="0.00031711074340507204"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.047325" rpy="0 0 0"/>
      <geometry><cylinder radius="0.029812725" length="0.09465"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.047325" rpy="0 0 0"/>
      <geometry><cylinder radius="0.029812725" length="0.09465"/></geometry>
    </collision>
  </link>
  <link name="wrist_3_link">
    <inertial>
      <origin xyz="0 0 0.04114999999999999" rpy="0 0 0"/>
      <mass value="0.6204643312698043"/>
      <inertia ixx="0.0004880823570863854" ixy="0" ixz="0" iyy="0.0004880823570863854" iyz="0" izz="0.000275733905781695"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.041150000000000006" rpy="0 0 0"/>
      <geometry><cylinder radius="0.029812725" length="0.08230000000000001"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.041150000000000006" rpy="0 0 0"/>
      <geometry><cylinder radius="0.029812725" length="0.08230000000000001"/></geometry>
    </collision>
  </link>
  <link name="gripper">
  </link>
  <!-- `shoulder_pan_link`: made-up mass properties (aluminium cylinder) -->
  <joint name="shoulder_pan" type="revolute">
    <parent link="base"/>
    <child link="shoulder_pan_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="0" velocity="0"/>
  </joint>
  <!-- `shoulder_lift_link`: made-up mass properties (aluminium cylinder) -->
  <joint name="shoulder_lift" type="revolute">
    <parent link="shoulder_pan_link"/>
    <child link="shoulder_lift_link"/>
    <origin xyz="0 0 0.089159" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="0" velocity="0"/>
  </joint>
  <!-- `elbow_link`: made-up mass properties (aluminium cylinder) -->
  <joint name="elbow" type="revolute">
    <parent link="shoulder_lift_link"/>
    <child link="elbow_link"/>
    <origin xyz="-0.425 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="0" velocity="0"/>
  </joint>
  <!-- `wrist_1_link`: made-up mass properties (aluminium cylinder) -->
  <joint name="wrist_1" type="revolute">
    <parent link="elbow_link"/>
    <child link="wrist_1_link"/>
    <origin xyz="-0.39225000000000004 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="0" velocity="0"/>
  </joint>
  <!-- `wrist_2_link`: made-up mass properties (aluminium cylinder) -->
  <joint name="wrist_2" type="revolute">
    <parent link="wrist_1_link"/>
    <child link="wrist_2_link"/>
    <origin xyz="0 0 0.10915" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="0" velocity="0"/>
  </joint>
  <!-- `wrist_3_link`: made-up mass properties (aluminium cylinder) -->
  <joint name="wrist_3" type="revolute">
    <parent link="wrist_2_link"/>
    <child link="wrist_3_link"/>
    <origin xyz="0 0 0.09465" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="0" velocity="0"/>
  </joint>
  <joint name="gripper_fixed" type="fixed">
    <parent link="wrist_3_link"/>
    <child link="gripper"/>
    <origin xyz="0 0 0.08230000000000001" rpy="0 0 0"/>
  </joint>
</robot>
