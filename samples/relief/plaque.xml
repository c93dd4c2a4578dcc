<?xml version="1.0" encoding="UTF-8"?>
<!-- Relief: a brushed-steel plaque with its title engraved and its buttons' captions embossed, the letters lit through
     the plate's own material; and a hammered tile whose bump map keeps its depth as the viewer moves (parallax). -->
<ui width="360" height="260" background="#1d2026" viewer-distance="520">
  <lighting source="default"/>
  <materials>
    <material name="steel" extends="brushed-metal" roughness="0.34" anisotropy="0.5"/>
    <material name="deep-hammered" extends="chrome" roughness="0.16" bump-map="../../assets/textures/hammered-height.png"
              bump-depth="8" parallax="true"/>
  </materials>
  <column width="fill" height="fill" padding="16" spacing="14" align="center">
    <column id="plaque" material="steel" width="328" height="120" padding="14" spacing="8" align="center"
            corner-radius="14" bevel-width="8" curvature="0.15">
      <label id="title" text="GLINT WORKS" font-size="34" relief="engraved" relief-depth="2.5"/>
      <row spacing="12">
        <button id="open" text="OPEN" material="steel" width="96" height="36" corner-radius="8" font-size="18"
                relief="embossed" relief-depth="1.5"/>
        <button id="close" text="CLOSE" material="steel" width="96" height="36" corner-radius="8" font-size="18"
                relief="embossed" relief-depth="1.5"/>
      </row>
    </column>
    <button id="tile" material="deep-hammered" width="328" height="80" corner-radius="12" bevel-width="6"
            curvature="0.1"/>
  </column>
</ui>
