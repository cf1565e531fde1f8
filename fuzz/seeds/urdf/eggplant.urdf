<?xml version="1.0"?>
<!-- Written by pickarm 0.1.0 from model `eggplant`; SI units (m, rad, kg). -->
<robot name="eggplant">
  <link name="base">
  </link>
  <link name="waist">
    <inertial>
      <origin xyz="0 0 -0.12" rpy="0 0 0"/>
      <mass value="0.9038739055496265"/>
      <inertia ixx="0.004961363867561901" ixy="0" ixz="0" iyy="0.004961363867561901" iyz="0" izz="0.0012455382418473855"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.12000000000000001" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.24000000000000002"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.12000000000000001" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.24000000000000002"/></geometry>
    </collision>
  </link>
  <link name="upper_arm">
    <inertial>
      <origin xyz="0.17500000000000002 0 0" rpy="0 0 0"/>
      <mass value="0.6650123329118869"/>
      <inertia ixx="0.0005240297183345669" ixy="0" ixz="0" iyy="0.007050682424309464" iyz="0" izz="0.007050682424309464"/>
    </inertial>
    <visual>
      <origin xyz="0.17500000000000002 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.03" length="0.35000000000000003"/></geometry>
    </visual>
    <collision>
      <origin xyz="0.17500000000000002 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.03" length="0.35000000000000003"/></geometry>
    </collision>
  </link>
  <link name="forearm">
    <inertial>
      <origin xyz="0.175 0 0" rpy="0 0 0"/>
      <mass value="0.5462601306061936"/>
      <inertia ixx="0.0002911566496131012" ixy="0" ixz="0" iyy="0.0057219838247447785" iyz="0" izz="0.0057219838247447785"/>
    </inertial>
    <visual>
      <origin xyz="0.17500000000000002 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.025" length="0.35000000000000003"/></geometry>
    </visual>
    <collision>
      <origin xyz="0.17500000000000002 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.025" length="0.35000000000000003"/></geometry>
    </collision>
  </link>
  <link name="end_effector">
    <inertial>
      <origin xyz="0.08999999999999997 0 0" rpy="0 0 0"/>
      <mass value="0.21986122026882807"/>
      <inertia ixx="0.00007211448024817561" ixy="0" ixz="0" iyy="0.0006296825348499231" iyz="0" izz="0.0006296825348499231"/>
    </inertial>
    <visual>
      <origin xyz="0.08999999999999997 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.02" length="0.17999999999999994"/></geometry>
    </visual>
    <collision>
      <origin xyz="0.08999999999999997 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.02" length="0.17999999999999994"/></geometry>
    </collision>
  </link>
  <link name="bed">
    <inertial>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <mass value="1.3028813052967614"/>
      <inertia ixx="0.0070998345263304855" ixy="0" ixz="0" iyy="0.0070998345263304855" iyz="0" izz="0.012028200210499702"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <geometry><cylinder radius="0.1" length="0.1"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <geometry><cylinder radius="0.1" length="0.1"/></geometry>
    </collision>
  </link>
  <link name="gripper">
  </link>
  <joint name="waist" type="revolute">
    <parent link="base"/>
    <child link="waist"/>
    <origin xyz="0 0 0.34" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.141592653589793" upper="3.141592653589793" effort="0" velocity="0"/>
  </joint>
  <joint name="shoulder" type="revolute">
    <parent link="waist"/>
    <child link="upper_arm"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.5707963267948966" upper="1.5707963267948966" effort="0" velocity="0"/>
  </joint>
  <joint name="elbow" type="revolute">
    <parent link="upper_arm"/>
    <child link="forearm"/>
    <origin xyz="0.35000000000000003 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.6179938779914944" upper="2.6179938779914944" effort="0" velocity="0"/>
  </joint>
  <joint name="wrist" type="revolute">
    <parent link="forearm"/>
    <child link="end_effector"/>
    <origin xyz="0.35000000000000003 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.0943951023931953" upper="2.0943951023931953" effort="0" velocity="0"/>
  </joint>
  <joint name="bed_fixed" type="fixed">
    <parent link="base"/>
    <child link="bed"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <joint name="gripper_fixed" type="fixed">
    <parent link="end_effector"/>
    <child link="gripper"/>
    <origin xyz="0.18000000000000005 0 0" rpy="1.5707963267948966 0 1.5707963267948966"/>
  </joint>
</robot>
