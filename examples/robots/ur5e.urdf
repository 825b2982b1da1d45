<?xml version="1.0"?>
<robot name="ur5e">
  <!-- Universal Robots UR5e: published DH parameters (no spherical wrist: axes 2-4 parallel); ranges +-360 deg (elbow +-180 deg), speeds 180 deg/s; written by examples/robots/dh_to_urdf.py -->
  <link name="base_link" />
  <link name="link1">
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
    <limit lower="-6.283185307179586" upper="6.283185307179586" velocity="3.141592653589793" effort="0" />
  </joint>
  <joint name="joint2" type="revolute">
    <parent link="link1" />
    <child link="link2" />
    <origin xyz="0.0 0.0 0.1625" rpy="1.5707963267948966 0.0 0.0" />
    <axis xyz="0 0 1" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" velocity="3.141592653589793" effort="0" />
  </joint>
  <joint name="joint3" type="revolute">
    <parent link="link2" />
    <child link="link3" />
    <origin xyz="-0.425 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0 0 1" />
    <limit lower="-3.141592653589793" upper="3.141592653589793" velocity="3.141592653589793" effort="0" />
  </joint>
  <joint name="joint4" type="revolute">
    <parent link="link3" />
    <child link="link4" />
    <origin xyz="-0.3922 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0 0 1" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" velocity="3.141592653589793" effort="0" />
  </joint>
  <joint name="joint5" type="revolute">
    <parent link="link4" />
    <child link="link5" />
    <origin xyz="0.0 0.0 0.1333" rpy="1.5707963267948966 0.0 0.0" />
    <axis xyz="0 0 1" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" velocity="3.141592653589793" effort="0" />
  </joint>
  <joint name="joint6" type="revolute">
    <parent link="link5" />
    <child link="link6" />
    <origin xyz="0.0 0.0 0.0997" rpy="-1.5707963267948966 0.0 0.0" />
    <axis xyz="0 0 1" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" velocity="3.141592653589793" effort="0" />
  </joint>
  <joint name="flange" type="fixed">
    <parent link="link6" />
    <child link="tool0" />
    <origin xyz="0.0 0.0 0.0996" rpy="0.0 0.0 0.0" />
  </joint>
</robot>
