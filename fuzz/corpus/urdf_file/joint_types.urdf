<robot name="types">
  <link name="a"/><link name="b"/><link name="c"/><link name="d"/><link name="e"/>
  <joint name="slide" type="prismatic"><parent link="a"/><child link="b"/><origin xyz="0.1 0 0.2" rpy="0 0.3 0"/>
    <axis xyz="0 1 0"/><limit lower="-0.1" upper="0.25" velocity="0.5" effort="1"/></joint>
  <joint name="fix" type="fixed"><parent link="b"/><child link="c"/><origin xyz="0 0 0.1"/></joint>
  <joint name="spin" type="continuous"><parent link="c"/><child link="d"/><axis xyz="1 1 0"/>
    <limit velocity="3" effort="1"/></joint>
  <joint name="tool" type="fixed"><parent link="d"/><child link="e"/><origin rpy="0 0 1.5"/></joint>
</robot>
