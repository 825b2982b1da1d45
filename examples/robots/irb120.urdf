<?xml version="1.0"?>
<robot name="irb120">
  <!-- ABB IRB 120: link lengths 290/270/70/302/72 mm from the product specification (spherical wrist); axis ranges and maximum speeds from the same; written by examples/robots/dh_to_urdf.py -->
  <link name="base_link" />
  <link name="link1">
    <collision>
      <geometry>
        <sphere radius="0.07" />
      </geometry>
    </collision>
    <collision>
      <origin xyz="0.0 0.0 0.145" rpy="0.0 0.0 0.0" />
      <geometry>
        <cylinder radius="0.07" length="0.29" />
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
      <origin xyz="0.0 -0.135 0.0" rpy="1.5707963267948966 0.0 0.0" />
      <geometry>
        <cylinder radius="0.06" length="0.27" />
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
      <origin xyz="0.035 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.05" length="0.07" />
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
      <origin xyz="0.0 0.0 0.151" rpy="0.0 0.0 0.0" />
      <geometry>
        <cylinder radius="0.045" length="0.302" />
      </geometry>
    </collision>
  </link>
  <link name="link5">
    <collision>
      <geometry>
        <sphere radius="0.04" />
      </geometry>
    </collision>
  </link>
  <link name="link6">
    <collision>
      <geometry>
        <sphere radius="0.03" />
      </geometry>
    </collision>
    <collision>
      <origin xyz="0.0 0.0 0.036" rpy="0.0 0.0 0.0" />
      <geometry>
        <cylinder radius="0.03" length="0.072" />
      </geometry>
    </collision>
  </link>
  <link name="tool0" />
  <joint name="joint1" type="revolute">
    <parent link="base_link" />
    <child link="link1" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0 0 1" />
    <limit lower="-2.8797932657906435" upper="2.8797932657906435" velocity="4.363323129985824" effort="0.0" />
  </joint>
  <joint name="joint2" type="revolute">
    <parent link="link1" />
    <child link="link2" />
    <origin xyz="0.0 0.0 0.29" rpy="-1.5707963267948966 0.0 0.0" />
    <axis xyz="0 0 1" />
    <limit lower="-1.9198621771937625" upper="1.9198621771937625" velocity="4.363323129985824" effort="0.0" />
  </joint>
  <joint name="joint3" type="revolute">
    <parent link="link2" />
    <child link="link3" />
    <origin xyz="0.0 -0.27 0.0" rpy="0.0 0.0 -1.5707963267948966" />
    <axis xyz="0 0 1" />
    <limit lower="-1.9198621771937625" upper="1.2217304763960306" velocity="4.363323129985824" effort="0.0" />
  </joint>
  <joint name="joint4" type="revolute">
    <parent link="link3" />
    <child link="link4" />
    <origin xyz="0.07 0.0 0.0" rpy="-1.5707963267948966 0.0 0.0" />
    <axis xyz="0 0 1" />
    <limit lower="-2.792526803190927" upper="2.792526803190927" velocity="5.585053606381854" effort="0.0" />
  </joint>
  <joint name="joint5" type="revolute">
    <parent link="link4" />
    <child link="link5" />
    <origin xyz="0.0 0.0 0.302" rpy="1.5707963267948966 0.0 0.0" />
    <axis xyz="0 0 1" />
    <limit lower="-2.0943951023931953" upper="2.0943951023931953" velocity="5.585053606381854" effort="0.0" />
  </joint>
  <joint name="joint6" type="revolute">
    <parent link="link5" />
    <child link="link6" />
    <origin xyz="0.0 0.0 0.0" rpy="-1.5707963267948966 0.0 0.0" />
    <axis xyz="0 0 1" />
    <limit lower="-6.981317007977318" upper="6.981317007977318" velocity="7.3303828583761845" effort="0.0" />
  </joint>
  <joint name="flange" type="fixed">
    <parent link="link6" />
    <child link="tool0" />
    <origin xyz="0.0 0.0 0.072" rpy="0.0 0.0 0.0" />
  </joint>
</robot>
