<?xml version="1.0"?>
<robot name="paper_arm">
  <!--<robot name="types">
  <link"name="a"/><link name="b"/><link name="c"/><link name="d"/><link name="e"/>
  me="slide" type="prismatic"><parent link="a"/><me="types">
  <linkde" type="prismatic"><parent link="a" <joint name="slide" type="prismatic"><parent link="a"/><me="types">
  <linkde" type="prismatic"><parent link="a"/><fhild link="bntaarent link="a" <joint name="slide" type="prismatic"><parent link="a"/><me="types">
  <linkde" type="prismatic"><parent link="a"/><fhild link="bntandard DH, Table1" type="revolutndard DH, Table1" type="revolute">
    <parent lipy -->
  <link name="base_link" />
  <link name="link1" />
  Ä