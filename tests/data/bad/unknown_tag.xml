<?xml version="1.0" encoding="UTF-8"?>
<root>
  <instruction text="the box"/>
  <world time="0">
    <object id="o0" object_type="robot" object_color="na" position="0,0,0" orientation="0,0,0,1"/>
    <object id="o1" object_type="box" object_color="na" position="1,0,0" orientation="0,0,0,1"/>
  </world>
  <NP>
    <FOO text="x"/>
  </NP>
</root>
