<?xml version="1.0"?>
<robot name="ur5e">
  <!-- Universal Robots UR5e: published DH parameters (no spherical wrist: axes 2-4 parallel); ranges +-360 deg (elbow +-180 deg), speeds 180 deg/s; written by examples/robots/dh_to_urdf.py -->
  <link name="base_link" />
  <link name="link1">
    <inertial>
      <origin xyz="0.0 -0.0019300000000000016 0.13689" rpy="0.0 0.0 0.0" />
      <mass value="3.761" />
      <inertia ixx="0.013565065104166668" ixy="0.0" ixz="0.0" iyy="0.013565065104166668" iyz="0.0" izz="0.0105778125" />
    </inertial>
    <collision>
      <geometry>
        <sphere radius="0.075" />
      </geometry>
    </collision>
    <collision>
      <origin xyz="0.0 0.0 0.08125" rpy="0.0 0.0 0.0" />
      <geometry>
        <cylinder radius="0.075" length="0.1625" />
      </geometry>
    </collision>
  </link>
  <link name="link2">
    <inertial>
      <origin xyz="-0.2125 0.0 0.11336" rpy="0.0 0.0 0.0" />
      <mass value="8.058" />
      <inertia ixx="0.014504399999999999" ixy="0.0" ixz="0.0" iyy="0.12854188749999998" iyz="0.0" izz="0.12854188749999998" />
    </inertial>
    <collision>
      <geometry>
        <sphere radius="0.06" />
      </geometry>
    </collision>
    <collision>
      <origin xyz="-0.2125 0.0 0.0" rpy="0.0 -1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.06" length="0.425" />
      </geometry>
    </collision>
  </link>
  <link name="link3">
    <inertial>
      <origin xyz="-0.2422 0.0 0.0265" rpy="0.0 0.0 0.0" />
      <mass value="2.846" />
      <inertia ixx="0.0035575000000000003" ixy="0.0" ixz="0.0" iyy="0.038259925886666664" iyz="0.0" izz="0.038259925886666664" />
    </inertial>
    <collision>
      <geometry>
        <sphere radius="0.05" />
      </geometry>
    </collision>
    <collision>
      <origin xyz="-0.1961 0.0 0.0" rpy="0.0 -1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.05" length="0.3922" />
      </geometry>
    </collision>
  </link>
  <link name="link4">
    <inertial>
      <origin xyz="0.0 -0.01634 0.1315" rpy="0.0 0.0 0.0" />
      <mass value="1.37" />
      <inertia ixx="0.0027221774416666665" ixy="0.0" ixz="0.0" iyy="0.0027221774416666665" iyz="0.0" izz="0.0013871250000000001" />
    </inertial>
    <collision>
      <geometry>
        <sphere radius="0.045" />
      </geometry>
    </collision>
    <collision>
      <origin xyz="0.0 0.0 0.06665" rpy="0.0 0.0 0.0" />
      <geometry>
        <cylinder radius="0.045" length="0.1333" />
      </geometry>
    </collision>
  </link>
  <link name="link5">
    <inertial>
      <origin xyz="0.0 0.01634 0.0979" rpy="0.0 0.0 0.0" />
      <mass value="1.3" />
      <inertia ixx="0.0017349680833333332" ixy="0.0" ixz="0.0" iyy="0.0017349680833333332" iyz="0.0" izz="0.00131625" />
    </inertial>
    <collision>
      <geometry>
        <sphere radius="0.045" />
      </geometry>
    </collision>
    <collision>
      <origin xyz="0.0 0.0 0.04985" rpy="0.0 0.0 0.0" />
      <geometry>
        <cylinder radius="0.045" length="0.0997" />
      </geometry>
    </collision>
  </link>
  <link name="link6">
    <inertial>
      <origin xyz="0.0 0.0 0.098441" rpy="0.0 0.0 0.0" />
      <mass value="0.365" />
      <inertia ixx="0.00044773819999999995" ixy="0.0" ixz="0.0" iyy="0.00044773819999999995" iyz="0.0" izz="0.000292" />
    </inertial>
    <collision>
      <geometry>
        <sphere radius="0.04" />
      </geometry>
    </collision>
    <collision>
      <origin xyz="0.0 0.0 0.0498" rpy="0.0 0.0 0.0" />
      <geometry>
        <cylinder radius="0.04" length="0.0996" />
      </geometry>
    </collision>
  </link>
  <link name="tool0" />
  <joint name="joint1" type="revolute">
    <parent link="base_link" />
    <child link="link1" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0 0 1" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" velocity="3.141592653589793" effort="150.0" />
  </joint>
  <joint name="joint2" type="revolute">
    <parent link="link1" />
    <child link="link2" />
    <origin xyz="0.0 0.0 0.1625" rpy="1.5707963267948966 0.0 0.0" />
    <axis xyz="0 0 1" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" velocity="3.141592653589793" effort="150.0" />
  </joint>
  <joint name="joint3" type="revolute">
    <parent link="link2" />
    <child link="link3" />
    <origin xyz="-0.425 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0 0 1" />
    <limit lower="-3.141592653589793" upper="3.141592653589793" velocity="3.141592653589793" effort="150.0" />
  </joint>
  <joint name="joint4" type="revolute">
    <parent link="link3" />
    <child link="link4" />
    <origin xyz="-0.3922 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0 0 1" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" velocity="3.141592653589793" effort="28.0" />
  </joint>
  <joint name="joint5" type="revolute">
    <parent link="link4" />
    <child link="link5" />
    <origin xyz="0.0 0.0 0.1333" rpy="1.5707963267948966 0.0 0.0" />
    <axis xyz="0 0 1" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" velocity="3.141592653589793" effort="28.0" />
  </joint>
  <joint name="joint6" type="revolute">
    <parent link="link5" />
    <child link="link6" />
    <origin xyz="0.0 0.0 0.0997" rpy="-1.5707963267948966 0.0 0.0" />
    <axis xyz="0 0 1" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" velocity="3.141592653589793" effort="28.0" />
  </joint>
  <joint name="flange" type="fixed">
    <parent link="link6" />
    <child link="tool0" />
    <origin xyz="0.0 0.0 0.0996" rpy="0.0 0.0 0.0" />
  </joint>
</robot>
