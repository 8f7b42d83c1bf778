<?xml version="1.0"?>
<!-- arm3: a SYNTHETIC 3-joint test arm for knotspan's joint-count scaling study (docs/bench/scaling/joints.md)
     and tests. Not a product: it is models/ur5e.urdf (public ros-industrial UR5e numbers) with the three wrist
     joints made fixed at 0, so shoulder pan, shoulder lift and elbow move and the wrist is a rigid end with
     the UR5e's wrist masses. Same links, masses, limits, capsules (arm3.collision.yaml) and self-collision
     filter (arm3.srdf) as the UR5e: against the 6-joint arm only the number of moving joints differs. -->
<robot name="arm3">
  <mujoco>
    <compiler angle="radian" fusestatic="false" discardvisual="false" inertiafromgeom="false" strippath="false"/>
  </mujoco>

  <material name="ur_grey"><color rgba="0.70 0.72 0.75 1"/></material>
  <material name="ur_blue"><color rgba="0.25 0.45 0.75 1"/></material>

  <link name="base_link"/>
  <link name="base_link_inertia">
    <visual>
      <origin xyz="0 0 0.025" rpy="0 0 0"/>
      <geometry><cylinder radius="0.075" length="0.05"/></geometry>
      <material name="ur_grey"/>
    </visual>
    <inertial>
      <mass value="4.0"/>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <inertia ixx="0.00443333156" ixy="0" ixz="0" iyy="0.00443333156" iyz="0" izz="0.0072"/>
    </inertial>
  </link>
  <link name="shoulder_link">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.15"/></geometry>
      <material name="ur_blue"/>
    </visual>
    <inertial>
      <mass value="3.7"/>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <inertia ixx="0.010267495893" ixy="0" ixz="0" iyy="0.010267495893" iyz="0" izz="0.00666"/>
    </inertial>
  </link>
  <link name="upper_arm_link">
    <visual>
      <origin xyz="-0.2125 0 0.1375" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.054" length="0.425"/></geometry>
      <material name="ur_grey"/>
    </visual>
    <visual>
      <origin xyz="0 0 0.1375" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.12"/></geometry>
      <material name="ur_blue"/>
    </visual>
    <inertial>
      <mass value="8.393"/>
      <origin xyz="-0.2125 0 0.138" rpy="0 1.5707963267948966 0"/>
      <inertia ixx="0.1338857818623325" ixy="0" ixz="0" iyy="0.1338857818623325" iyz="0" izz="0.0151074"/>
    </inertial>
  </link>
  <link name="forearm_link">
    <visual>
      <origin xyz="-0.1961 0 0.0085" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.045" length="0.3922"/></geometry>
      <material name="ur_grey"/>
    </visual>
    <visual>
      <origin xyz="0 0 0.07" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.14"/></geometry>
      <material name="ur_blue"/>
    </visual>
    <inertial>
      <mass value="2.275"/>
      <origin xyz="-0.1961 0 0.007" rpy="0 1.5707963267948966 0"/>
      <inertia ixx="0.031209355099586295" ixy="0" ixz="0" iyy="0.031209355099586295" iyz="0" izz="0.004095"/>
    </inertial>
  </link>
  <link name="wrist_1_link">
    <visual>
      <origin xyz="0 0 -0.06" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.12"/></geometry>
      <material name="ur_blue"/>
    </visual>
    <inertial>
      <mass value="1.219"/>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <inertia ixx="0.0025598989760400002" ixy="0" ixz="0" iyy="0.0025598989760400002" iyz="0" izz="0.0021942"/>
    </inertial>
  </link>
  <link name="wrist_2_link">
    <visual>
      <origin xyz="0 0 -0.05" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.1"/></geometry>
      <material name="ur_blue"/>
    </visual>
    <inertial>
      <mass value="1.219"/>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <inertia ixx="0.0025598989760400002" ixy="0" ixz="0" iyy="0.0025598989760400002" iyz="0" izz="0.0021942"/>
    </inertial>
  </link>
  <link name="wrist_3_link">
    <visual>
      <origin xyz="0 0 -0.0229" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0375" length="0.0458"/></geometry>
      <material name="ur_grey"/>
    </visual>
    <inertial>
      <mass value="0.1879"/>
      <origin xyz="0 0 -0.0229" rpy="0 0 0"/>
      <inertia ixx="9.890410052167731e-05" ixy="0" ixz="0" iyy="9.890410052167731e-05" iyz="0" izz="0.0001321171875"/>
    </inertial>
  </link>
  <link name="flange"/>
  <link name="tool0"/>

  <joint name="base_link-base_link_inertia" type="fixed">
    <parent link="base_link"/>
    <child link="base_link_inertia"/>
    <origin xyz="0 0 0" rpy="0 0 3.141592653589793"/>
  </joint>
  <joint name="shoulder_pan_joint" type="revolute">
    <parent link="base_link_inertia"/>
    <child link="shoulder_link"/>
    <origin xyz="0 0 0.1625" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="150.0" velocity="3.141592653589793"/>
  </joint>
  <joint name="shoulder_lift_joint" type="revolute">
    <parent link="shoulder_link"/>
    <child link="upper_arm_link"/>
    <origin xyz="0 0 0" rpy="1.570796327 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="150.0" velocity="3.141592653589793"/>
  </joint>
  <joint name="elbow_joint" type="revolute">
    <parent link="upper_arm_link"/>
    <child link="forearm_link"/>
    <origin xyz="-0.425 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.141592653589793" upper="3.141592653589793" effort="150.0" velocity="3.141592653589793"/>
  </joint>
  <joint name="wrist_1_joint" type="fixed">
    <parent link="forearm_link"/>
    <child link="wrist_1_link"/>
    <origin xyz="-0.3922 0 0.1333" rpy="0 0 0"/>
  </joint>
  <joint name="wrist_2_joint" type="fixed">
    <parent link="wrist_1_link"/>
    <child link="wrist_2_link"/>
    <origin xyz="0 -0.0997 -2.044881182297852e-11" rpy="1.570796327 0 0"/>
  </joint>
  <joint name="wrist_3_joint" type="fixed">
    <parent link="wrist_2_link"/>
    <child link="wrist_3_link"/>
    <origin xyz="0 0.09959999999999999 -2.042830148012698e-11" rpy="1.570796326589793 3.141592653589793 3.141592653589793"/>
  </joint>
  <joint name="wrist_3-flange" type="fixed">
    <parent link="wrist_3_link"/>
    <child link="flange"/>
    <origin xyz="0 0 0" rpy="0 -1.5707963267948966 -1.5707963267948966"/>
  </joint>
  <joint name="flange-tool0" type="fixed">
    <parent link="flange"/>
    <child link="tool0"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 1.5707963267948966"/>
  </joint>
</robot>
