<?xml version="1.0" encoding="UTF-8"?>
<!-- The seed's figures 5.4 and 5.5: chrome without bump mapping: smooth, every distortion of the reflection shows. -->
<ui width="320" height="200" background="#30343a">
  <lighting source="default"/>
  <materials>
    <material name="hammered-chrome" extends="chrome" roughness="0.12"/>
  </materials>
  <column width="fill" height="fill" align="center" padding="20">
    <button id="plate" material="hammered-chrome" width="280" height="160" corner-radius="40" bevel-width="30" curvature="0.4"/>
  </column>
</ui>
