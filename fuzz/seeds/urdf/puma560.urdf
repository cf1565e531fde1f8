<?xml version="1.0"?>
<!-- Written by pickarm 0.1.0 from model `puma560`; SI units (m, rad, kg). -->
<robot name="puma560">
  <link name="base">
  </link>
  <link name="j1_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.2771938187577947"/>
      <inertia ixx="0.00010411826956320908" ixy="0" ixz="0" iyy="0.00010411826956320908" iyz="0" izz="0.0000892442310541792"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.02537542372958431" length="0.05075084745916862"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.02537542372958431" length="0.05075084745916862"/></geometry>
    </collision>
  </link>
  <link name="j2_link">
    <inertial>
      <origin xyz="0.2159 0 0" rpy="0 0 0"/>
      <mass value="2.358429404275735"/>
      <inertia ixx="0.0007593106499393589" ixy="0" ixz="0" iyy="0.037023995898275694" iyz="0" izz="0.037023995898275694"/>
    </inertial>
    <visual>
      <origin xyz="0.2159 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.02537542372958431" length="0.4318"/></geometry>
    </visual>
    <collision>
      <origin xyz="0.2159 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.02537542372958431" length="0.4318"/></geometry>
    </collision>
  </link>
  <link name="j3_link">
    <inertial>
      <origin xyz="0.010149999999999992 0 0.075025" rpy="0 0 0"/>
      <mass value="0.8270175666044243"/>
      <inertia ixx="0.0016872164416450095" ixy="0" ixz="-0.00019223824288527077" iyy="0.0017132240146578118" iyz="0" izz="0.00029227089421766906"/>
    </inertial>
    <visual>
      <origin xyz="0.010149999999999992 0 0.075025" rpy="0 0.13447179528216185 0"/>
      <geometry><cylinder radius="0.02537542372958431" length="0.15141694918337245"/></geometry>
    </visual>
    <collision>
      <origin xyz="0.010149999999999992 0 0.075025" rpy="0 0.13447179528216185 0"/>
      <geometry><cylinder radius="0.02537542372958431" length="0.15141694918337245"/></geometry>
    </collision>
  </link>
  <link name="j4_link">
    <inertial>
      <origin xyz="0 0 0.2159" rpy="0 0 0"/>
      <mass value="2.358429404275735"/>
      <inertia ixx="0.037023995898275694" ixy="0" ixz="0" iyy="0.037023995898275694" iyz="0" izz="0.0007593106499393589"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.2159" rpy="0 0 0"/>
      <geometry><cylinder radius="0.02537542372958431" length="0.4318"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.2159" rpy="0 0 0"/>
      <geometry><cylinder radius="0.02537542372958431" length="0.4318"/></geometry>
    </collision>
  </link>
  <link name="j5_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.2771938187577948"/>
      <inertia ixx="0.00010411826956320914" ixy="0" ixz="0" iyy="0.00010411826956320914" iyz="0" izz="0.00008924423105417924"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.02537542372958431" length="0.050750847459168635"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.02537542372958431" length="0.050750847459168635"/></geometry>
    </collision>
  </link>
  <link name="j6_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.2771938187577945"/>
      <inertia ixx="0.00010411826956320887" ixy="0" ixz="0" iyy="0.00010411826956320887" iyz="0" izz="0.00008924423105417913"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.02537542372958431" length="0.05075084745916858"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.02537542372958431" length="0.05075084745916858"/></geometry>
    </collision>
  </link>
  <link name="gripper">
  </link>
  <!-- `j1_link`: made-up mass properties (aluminium cylinder) -->
  <joint name="j1" type="revolute">
    <parent link="base"/>
    <child link="j1_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.792526803190927" upper="2.792526803190927" effort="0" velocity="0"/>
  </joint>
  <!-- `j2_link`: made-up mass properties (aluminium cylinder) -->
  <joint name="j2" type="revolute">
    <parent link="j1_link"/>
    <child link="j2_link"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.7853981633974483" upper="3.9269908169872414" effort="0" velocity="0"/>
  </joint>
  <!-- `j3_link`: made-up mass properties (aluminium cylinder) -->
  <joint name="j3" type="revolute">
    <parent link="j2_link"/>
    <child link="j3_link"/>
    <origin xyz="0.4318 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.9269908169872414" upper="0.7853981633974483" effort="0" velocity="0"/>
  </joint>
  <!-- `j4_link`: made-up mass properties (aluminium cylinder) -->
  <joint name="j4" type="revolute">
    <parent link="j3_link"/>
    <child link="j4_link"/>
    <origin xyz="0.020299999999999985 0 0.15005" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.9198621771937625" upper="2.9670597283903604" effort="0" velocity="0"/>
  </joint>
  <!-- `j5_link`: made-up mass properties (aluminium cylinder) -->
  <joint name="j5" type="revolute">
    <parent link="j4_link"/>
    <child link="j5_link"/>
    <origin xyz="0 0 0.4318" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.7453292519943295" upper="1.7453292519943295" effort="0" velocity="0"/>
  </joint>
  <!-- `j6_link`: made-up mass properties (aluminium cylinder) -->
  <joint name="j6" type="revolute">
    <parent link="j5_link"/>
    <child link="j6_link"/>
    <origin xyz="0 0 0" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-4.642575810304916" upper="4.642575810304916" effort="0" velocity="0"/>
  </joint>
  <joint name="gripper_fixed" type="fixed">
    <parent link="j6_link"/>
    <child link="gripper"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
</robot>
