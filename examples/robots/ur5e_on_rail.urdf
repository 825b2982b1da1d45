<?xml version="1.0"?>
<robot name="ur5e_on_rail">
  <!-- A UR5e (examples/robots/ur5e.urdf) on a 3-m linear rail along x of the world frame, with the `base` frame of
       Universal Robots' descriptions (a sibling of base_link turned by pi about z, the frame the UR controller reports
       in). Written by hand for the SI-unit and chain tests: the rail joint's values are metres. -->
  <link name="world" />
  <link name="carriage" />
  <link name="base" />
  <link name="base_link" />
  <link name="link1" />
  <link name="link2" />
  <link name="link3" />
  <link name="link4" />
  <link name="link5" />
  <link name="link6" />
  <link name="tool0" />
  <joint name="rail" type="prismatic">
    <parent link="world" />
    <child link="carriage" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="1 0 0" />
    <limit lower="0.0" upper="3.0" velocity="1.0" effort="2000" />
  </joint>
  <joint name="carriage_mount" type="fixed">
    <parent link="carriage" />
    <child link="base_link" />
    <origin xyz="0.0 0.0 0.12" rpy="0.0 0.0 0.0" />
  </joint>
  <joint name="base_link-base_fixed_joint" type="fixed">
    <parent link="base_link" />
    <child link="base" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 3.141592653589793" />
  </joint>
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
