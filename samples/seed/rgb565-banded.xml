<?xml version="1.0" encoding="UTF-8"?>
<!-- The seed's section 6.2: RGB565 output bands smooth reflections; without dither the steps show. -->
<ui width="320" height="200" background="#30343a" output="rgb565" dither="false" bloom="0">
  <lighting source="default"/>
  <column width="fill" height="fill" align="center" padding="20">
    <button id="dome" material="brushed-metal" width="280" height="160" corner-radius="40" bevel-width="40" curvature="0.6"/>
  </column>
</ui>
