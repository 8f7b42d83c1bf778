<?xml version="1.0"?>
<!-- Franka Emika Panda (7 revolute joints) for knotspan, written by hand from published numbers; no third-party
     file copied.

     Kinematics: Franka's published modified (Craig) DH parameters (Franka Control Interface documentation,
     "Robot and interface specifications"; the same table is in Gaz et al. 2019 and their Load_Franka_DH):
        i   a_{i-1} [m]  d_i [m]  alpha_{i-1}
        1   0            0.333    0
        2   0            0        -pi/2
        3   0            0.316    pi/2
        4   0.0825       0        pi/2
        5   -0.0825      0.384    -pi/2
        6   0            0        pi/2
        7   0.088        0        pi/2
        F   0            0.107    0          (flange, fixed)
     A modified-DH step Rx(alpha) Tx(a) Rz(q) Tz(d) is the URDF joint origin xyz = (a, -d sin(alpha), d cos(alpha)),
     rpy = (alpha, 0, 0), followed by the joint's rotation about its local z. Link i's frame is DH frame i.

     Limits (Franka "Robot and interface specifications", limits in joint space):
        q_min  [rad]   -2.8973 -1.7628 -2.8973 -3.0718 -2.8973 -0.0175 -2.8973
        q_max  [rad]    2.8973  1.7628  2.8973 -0.0698  2.8973  3.7525  2.8973
        qd_max [rad/s]  2.1750  2.1750  2.1750  2.1750  2.6100  2.6100  2.6100
        tau_max [N m]   87      87      87      87      12      12      12
     (the acceleration limits 15, 7.5, 10, 12.5, 15, 20, 20 rad/s^2 are in panda.collision.yaml).

     Inertial parameters of links 1-7: C. Gaz, M. Cognetti, A. Oliva, P. Robuffo Giordano, A. De Luca, "Dynamic
     Identification of the Franka Emika Panda Robot With Retrieval of Feasible Parameters Using Penalty-Based
     Optimization", IEEE RA-L 4(4), 2019, supplementary material Tables VIII-IX (the feasible set): mass, centre of
     mass in link frame i, and the inertia tensor about the centre of mass with axes parallel to link frame i
     (ixx ixy ixz iyy iyz izz). Link 1's centre-of-mass z and its ixx/iyy enter no joint torque of a
     fixed-base arm (link 1 only turns about its own z), so the identification leaves them free; the values are
     kept as published. Friction is not modelled.

     Hand: the Franka Hand is a fixed body on the flange, rotated -pi/4 about the flange z (Franka documentation:
     flange to hand frame), with collision capsules in panda.collision.yaml; fingers are not modelled as joints.
     Its mass: Franka's product manual, "Mechanical data of Hand" (the values to be set in Desk when the hand is
     attached; the same appear as m_ee, F_x_Cee, I_ee in Franka's robot-state examples): 0.73 kg, centre of mass
     (-0.01, 0, 0.03) m in the flange frame, inertia diag(0.001, 0.0025, 0.0017) kg m^2, flange-to-hand rotation
     -45 deg about z, hand TCP 0.1034 m along z. Gaz et al.'s link 7 does not include the hand (link 7 + hand =
     1.4655 kg, as quoted elsewhere for the Panda with its hand). The wrist torques (12 N m) see the hand.

     The <mujoco> element lets MuJoCo load this same file (one body per link). -->
<robot name="panda">
  <mujoco>
    <compiler angle="radian" fusestatic="false" discardvisual="false" inertiafromgeom="false" strippath="false"/>
  </mujoco>

  <material name="panda_white"><color rgba="0.92 0.92 0.92 1"/></material>
  <material name="panda_dark"><color rgba="0.25 0.25 0.27 1"/></material>

  <link name="panda_link0">
    <visual><origin xyz="0 0 0.07" rpy="0 0 0"/><geometry><cylinder radius="0.09" length="0.14"/></geometry>
      <material name="panda_white"/></visual>
    <!-- The base never moves; a nominal mass for MuJoCo only (it enters no joint torque). -->
    <inertial><mass value="3.0"/><origin xyz="0 0 0.07" rpy="0 0 0"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
  </link>
  <link name="panda_link1">
    <visual><origin xyz="0 0 -0.095" rpy="0 0 0"/><geometry><cylinder radius="0.06" length="0.19"/></geometry>
      <material name="panda_white"/></visual>
    <!-- Gaz et al. 2019, link 1 -->
    <inertial><mass value="4.970684"/><origin xyz="0.003875 0.002081 0" rpy="0 0 0"/>
      <inertia ixx="0.70337" ixy="-0.000139" ixz="0.006772" iyy="0.70661" iyz="0.019169" izz="0.009117"/></inertial>
  </link>
  <link name="panda_link2">
    <visual><origin xyz="0 -0.1 0" rpy="1.5707963267948966 0 0"/><geometry><cylinder radius="0.06" length="0.2"/></geometry>
      <material name="panda_white"/></visual>
    <!-- Gaz et al. 2019, link 2 -->
    <inertial><mass value="0.646926"/><origin xyz="-0.003141 -0.02872 0.003495" rpy="0 0 0"/>
      <inertia ixx="0.007962" ixy="-0.003925" ixz="0.010254" iyy="0.02811" iyz="0.000704" izz="0.025995"/></inertial>
  </link>
  <link name="panda_link3">
    <visual><origin xyz="0 0 -0.06" rpy="0 0 0"/><geometry><cylinder radius="0.055" length="0.12"/></geometry>
      <material name="panda_white"/></visual>
    <!-- Gaz et al. 2019, link 3 -->
    <inertial><mass value="3.228604"/><origin xyz="0.027518 0.039252 -0.066502" rpy="0 0 0"/>
      <inertia ixx="0.037242" ixy="-0.004761" ixz="-0.011396" iyy="0.036155" iyz="-0.012805" izz="0.01083"/></inertial>
  </link>
  <link name="panda_link4">
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><cylinder radius="0.055" length="0.12"/></geometry>
      <material name="panda_dark"/></visual>
    <!-- Gaz et al. 2019, link 4 -->
    <inertial><mass value="3.587895"/><origin xyz="-0.05317 0.104419 0.027454" rpy="0 0 0"/>
      <inertia ixx="0.025853" ixy="0.007796" ixz="-0.001332" iyy="0.019552" iyz="0.008641" izz="0.028323"/></inertial>
  </link>
  <link name="panda_link5">
    <visual><origin xyz="0 0 -0.14" rpy="0 0 0"/><geometry><cylinder radius="0.055" length="0.24"/></geometry>
      <material name="panda_white"/></visual>
    <!-- Gaz et al. 2019, link 5 -->
    <inertial><mass value="1.225946"/><origin xyz="-0.011953 0.041065 -0.038437" rpy="0 0 0"/>
      <inertia ixx="0.035549" ixy="-0.002117" ixz="-0.004037" iyy="0.029474" iyz="0.000229" izz="0.008627"/></inertial>
  </link>
  <link name="panda_link6">
    <visual><origin xyz="0.044 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.05" length="0.088"/></geometry>
      <material name="panda_dark"/></visual>
    <!-- Gaz et al. 2019, link 6 -->
    <inertial><mass value="1.666555"/><origin xyz="0.060149 -0.014117 -0.010517" rpy="0 0 0"/>
      <inertia ixx="0.001964" ixy="0.000109" ixz="-0.001158" iyy="0.004354" iyz="0.000341" izz="0.005433"/></inertial>
  </link>
  <link name="panda_link7">
    <visual><origin xyz="0 0 0.05" rpy="0 0 0"/><geometry><cylinder radius="0.045" length="0.1"/></geometry>
      <material name="panda_white"/></visual>
    <!-- Gaz et al. 2019, link 7 -->
    <inertial><mass value="0.735522"/><origin xyz="0.010517 -0.004252 0.061597" rpy="0 0 0"/>
      <inertia ixx="0.012516" ixy="-0.000428" ixz="-0.001196" iyy="0.010027" iyz="-0.000741" izz="0.004815"/></inertial>
  </link>
  <link name="panda_link8"/>
  <link name="panda_hand">
    <visual><origin xyz="0 0 0.035" rpy="1.5707963267948966 0 0"/><geometry><cylinder radius="0.03" length="0.2"/></geometry>
      <material name="panda_white"/></visual>
    <!-- Franka's nominal Franka Hand load (see the header); given here in the flange's axes: the hand frame is
         the flange frame turned by -pi/4 about z, so the centre of mass (-0.01, 0, 0.03) in the flange frame is
         (-0.00707107, -0.00707107, 0.03) in the hand frame, and the inertia diag(0.001, 0.0025, 0.0017) in
         flange axes becomes R^T diag R with R = Rz(-pi/4). -->
    <inertial><mass value="0.73"/><origin xyz="-0.0070710678 -0.0070710678 0.03" rpy="0 0 0.7853981633974483"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.0025" iyz="0" izz="0.0017"/></inertial>
  </link>
  <link name="panda_hand_tcp"/>

  <joint name="panda_joint1" type="revolute">  <!-- d1 = 0.333 -->
    <parent link="panda_link0"/><child link="panda_link1"/>
    <origin xyz="0 0 0.333" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="87" velocity="2.175"/>
  </joint>
  <joint name="panda_joint2" type="revolute">  <!-- alpha1 = -pi/2 -->
    <parent link="panda_link1"/><child link="panda_link2"/>
    <origin xyz="0 0 0" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.7628" upper="1.7628" effort="87" velocity="2.175"/>
  </joint>
  <joint name="panda_joint3" type="revolute">  <!-- alpha2 = pi/2, d3 = 0.316 -->
    <parent link="panda_link2"/><child link="panda_link3"/>
    <origin xyz="0 -0.316 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="87" velocity="2.175"/>
  </joint>
  <joint name="panda_joint4" type="revolute">  <!-- a3 = 0.0825, alpha3 = pi/2 -->
    <parent link="panda_link3"/><child link="panda_link4"/>
    <origin xyz="0.0825 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.0718" upper="-0.0698" effort="87" velocity="2.175"/>
  </joint>
  <joint name="panda_joint5" type="revolute">  <!-- a4 = -0.0825, alpha4 = -pi/2, d5 = 0.384 -->
    <parent link="panda_link4"/><child link="panda_link5"/>
    <origin xyz="-0.0825 0.384 0" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="12" velocity="2.61"/>
  </joint>
  <joint name="panda_joint6" type="revolute">  <!-- alpha5 = pi/2 -->
    <parent link="panda_link5"/><child link="panda_link6"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.0175" upper="3.7525" effort="12" velocity="2.61"/>
  </joint>
  <joint name="panda_joint7" type="revolute">  <!-- a6 = 0.088, alpha6 = pi/2 -->
    <parent link="panda_link6"/><child link="panda_link7"/>
    <origin xyz="0.088 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="12" velocity="2.61"/>
  </joint>
  <joint name="panda_joint8" type="fixed">  <!-- flange: d_F = 0.107 -->
    <parent link="panda_link7"/><child link="panda_link8"/>
    <origin xyz="0 0 0.107" rpy="0 0 0"/>
  </joint>
  <joint name="panda_hand_joint" type="fixed">  <!-- hand frame: flange turned by -pi/4 about z (Franka docs) -->
    <parent link="panda_link8"/><child link="panda_hand"/>
    <origin xyz="0 0 0" rpy="0 0 -0.7853981633974483"/>
  </joint>
  <joint name="panda_hand_tcp_joint" type="fixed">  <!-- Franka's nominal hand TCP: 0.1034 m along the hand z -->
    <parent link="panda_hand"/><child link="panda_hand_tcp"/>
    <origin xyz="0 0 0.1034" rpy="0 0 0"/>
  </joint>
</robot>
