<?xml version="1.0" encoding="UTF-8"?>
<!DOCTYPE root [
  <!ENTITY a0 "laugh">
  <!ENTITY a1 "&a0;&a0;&a0;&a0;&a0;&a0;&a0;&a0;&a0;&a0;">
  <!ENTITY a2 "&a1;&a1;&a1;&a1;&a1;&a1;&a1;&a1;&a1;&a1;">
  <!ENTITY a3 "&a2;&a2;&a2;&a2;&a2;&a2;&a2;&a2;&a2;&a2;">
  <!ENTITY a4 "&a3;&a3;&a3;&a3;&a3;&a3;&a3;&a3;&a3;&a3;">
  <!ENTITY a5 "&a4;&a4;&a4;&a4;&a4;&a4;&a4;&a4;&a4;&a4;">
  <!ENTITY a6 "&a5;&a5;&a5;&a5;&a5;&a5;&a5;&a5;&a5;&a5;">
  <!ENTITY a7 "&a6;&a6;&a6;&a6;&a6;&a6;&a6;&a6;&a6;&a6;">
  <!ENTITY a8 "&a7;&a7;&a7;&a7;&a7;&a7;&a7;&a7;&a7;&a7;">
  <!ENTITY a9 "&a8;&a8;&a8;&a8;&a8;&a8;&a8;&a8;&a8;&a8;">
  <!ENTITY a10 "&a9;&a9;&a9;&a9;&a9;&a9;&a9;&a9;&a9;&a9;">
  <!ENTITY a11 "&a10;&a10;&a10;&a10;&a10;&a10;&a10;&a10;&a10;&a10;">
  <!ENTITY a12 "&a11;&a11;&a11;&a11;&a11;&a11;&a11;&a11;&a11;&a11;">
]>
<root>
  <instruction text="&a12;"/>
  <world time="0">
    <object id="o0" object_type="robot" object_color="na" position="0,0,0" orientation="0,0,0,1"/>
    <object id="o1" object_type="box" object_color="na" position="1,0,0" orientation="0,0,0,1"/>
  </world>
  <NP>
    <grounding_set>
      <object id="o1"/>
    </grounding_set>
    <DT text="the" order="0"/>
    <NN text="box" order="1"/>
  </NP>
</root>
