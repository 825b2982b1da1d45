<?xml version="1.0"?>
<robot name="paper_arm">
  <!-- The paper's casting-sorting arm: Table 1 read as standard DH, Table 2 ranges and speeds (the same arm as examples/paper_robot.yaml); written by examples/robots/dh_to_urdf.py -->
  <link name="base_link" />
  <link name="link1">
    <inertial>
      <origin xyz="0.016 0.0 0.04" rpy="0.0 0.0 0.0" />
      <mass value="1.2" />
      <inertia ixx="0.0009472413793103447" ixy="0.0" ixz="-0.00016289655172413794" iyy="0.0010123999999999999" iyz="0.0" izz="0.000605158620689655" />
    </inertial>
    <collision>
      <geometry>
        <sphere radius="0.03" />
      </geometry>
    </collision>
    <collision>
      <origin xyz="0.016 0.0 0.04" rpy="0.0 0.38050637711236496 0.0" />
      <geometry>
        <cylinder radius="0.03" length="0.08616263691415206" />
      </geometry>
    </collision>
  </link>
  <link name="link2">
    <inertial>
      <origin xyz="0.0 -0.054 0.0" rpy="0.0 0.0 0.0" />
      <mass value="1.0" />
      <inertia ixx="0.001197" ixy="0.0" ixz="0.0" iyy="0.00045" iyz="0.0" izz="0.001197" />
    </inertial>
    <collision>
      <geometry>
        <sphere radius="0.03" />
      </geometry>
    </collision>
    <collision>
      <origin xyz="0.0 -0.054 0.0" rpy="1.5707963267948966 0.0 0.0" />
      <geometry>
        <cylinder radius="0.03" length="0.108" />
      </geometry>
    </collision>
  </link>
  <link name="link3">
    <inertial>
      <origin xyz="0.01 0.0 0.0" rpy="0.0 0.0 0.0" />
      <mass value="0.6" />
      <inertia ixx="0.0001875" ixy="0.0" ixz="0.0" iyy="0.00021875" iyz="0.0" izz="0.00021875" />
    </inertial>
    <collision>
      <geometry>
        <sphere radius="0.025" />
      </geometry>
    </collision>
    <collision>
      <origin xyz="0.01 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.025" length="0.02" />
      </geometry>
    </collision>
  </link>
  <link name="link4">
    <inertial>
      <origin xyz="0.0 0.0 0.0875" rpy="0.0 0.0 0.0" />
      <mass value="0.5" />
      <inertia ixx="0.0013260416666666666" ixy="0.0" ixz="0.0" iyy="0.0013260416666666666" iyz="0.0" izz="0.0001" />
    </inertial>
    <collision>
      <geometry>
        <sphere radius="0.02" />
      </geometry>
    </collision>
    <collision>
      <origin xyz="0.0 0.0 0.0875" rpy="0.0 0.0 0.0" />
      <geometry>
        <cylinder radius="0.02" length="0.175" />
      </geometry>
    </collision>
  </link>
  <link name="link5">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <mass value="0.3" />
      <inertia ixx="7e-05" ixy="0.0" ixz="0.0" iyy="7e-05" iyz="0.0" izz="6e-05" />
    </inertial>
    <collision>
      <geometry>
        <sphere radius="0.02" />
      </geometry>
    </collision>
  </link>
  <link name="link6">
    <inertial>
      <origin xyz="0.0 0.0 0.01" rpy="0.0 0.0 0.0" />
      <mass value="0.1" />
      <inertia ixx="1.3125e-05" ixy="0.0" ixz="0.0" iyy="1.3125e-05" iyz="0.0" izz="1.1249999999999999e-05" />
    </inertial>
    <collision>
      <geometry>
        <sphere radius="0.015" />
      </geometry>
    </collision>
    <collision>
      <origin xyz="0.0 0.0 0.01" rpy="0.0 0.0 0.0" />
      <geometry>
        <cylinder radius="0.015" length="0.02" />
      </geometry>
    </collision>
  </link>
  <link name="tool0" />
  <joint name="joint1" type="revolute">
    <parent link="base_link" />
    <child link="link1" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0 0 1" />
    <limit lower="-1.92" upper="2.79" velocity="1.48" effort="12.0" />
  </joint>
  <joint name="joint2" type="revolute">
    <parent link="link1" />
    <child link="link2" />
    <origin xyz="0.032 0.0 0.08" rpy="-1.5707963267948966 0.0 0.0" />
    <axis xyz="0 0 1" />
    <limit lower="-1.75" upper="1.75" velocity="1.05" effort="12.0" />
  </joint>
  <joint name="joint3" type="revolute">
    <parent link="link2" />
    <child link="link3" />
    <origin xyz="0.0 -0.108 0.0" rpy="0.0 0.0 -1.5707963267948966" />
    <axis xyz="0 0 1" />
    <limit lower="-2.09" upper="1.05" velocity="1.13" effort="6.0" />
  </joint>
  <joint name="joint4" type="revolute">
    <parent link="link3" />
    <child link="link4" />
    <origin xyz="0.02 0.0 0.0" rpy="-1.5707963267948966 0.0 0.0" />
    <axis xyz="0 0 1" />
    <limit lower="-3.14" upper="3.14" velocity="3.49" effort="2.0" />
  </joint>
  <joint name="joint5" type="revolute">
    <parent link="link4" />
    <child link="link5" />
    <origin xyz="0.0 0.0 0.175" rpy="1.5707963267948966 0.0 0.0" />
    <axis xyz="0 0 1" />
    <limit lower="-3.49" upper="2.09" velocity="3.49" effort="2.0" />
  </joint>
  <joint name="joint6" type="revolute">
    <parent link="link5" />
    <child link="link6" />
    <origin xyz="0.0 0.0 0.0" rpy="-1.5707963267948966 0.0 0.0" />
    <axis xyz="0 0 1" />
    <limit lower="-6.28" upper="6.28" velocity="7.85" effort="1.0" />
  </joint>
  <joint name="flange" type="fixed">
    <parent link="link6" />
    <child link="tool0" />
    <origin xyz="0.0 0.0 0.02" rpy="0.0 0.0 0.0" />
  </joint>
</robot>
