<?xml version="1.0" encoding="UTF-8"?>
<!-- Glint's front page: a control panel of lit materials in the built-in studio. -->
<ui width="640" height="360" background="#14171c">
  <lighting source="default" tone-mapping="highlight"/>
  <column width="fill" height="fill" padding="28" align="center">
    <column id="panel" width="584" height="304" padding="28" spacing="24" align="center"
            material="brushed-metal" corner-radius="28" bevel="round" bevel-width="10" tint="#8c939c">
      <row spacing="20" align="center">
        <button id="previous" material="chrome" width="112" height="72" corner-radius="36" bevel-width="16"/>
        <button id="play" material="gold" width="176" height="72" corner-radius="36" bevel-width="18" curvature="0.35"/>
        <button id="next" material="chrome" width="112" height="72" corner-radius="36" bevel-width="16"/>
      </row>
      <row spacing="20" align="center">
        <button id="shuffle" material="plastic" tint="#d2453c" width="96" height="56" corner-radius="14" bevel="chamfer" bevel-width="6"/>
        <button id="repeat" material="plastic" tint="#3c7bd2" width="96" height="56" corner-radius="14" bevel="chamfer" bevel-width="6"/>
        <button id="like" material="ceramic" width="96" height="56" corner-radius="28" bevel-width="12"/>
        <button id="queue" material="ceramic" width="96" height="56" corner-radius="28" bevel-width="12" enabled="false" opacity="0.45"/>
      </row>
      <row spacing="16" align="center">
        <button id="volume-down" material="chrome" width="48" height="48" corner-radius="24" bevel-width="24" curvature="0"/>
        <button id="volume-bar" material="brushed-metal" width="320" height="20" corner-radius="10" bevel-width="10" curvature="0"/>
        <button id="volume-up" material="chrome" width="48" height="48" corner-radius="24" bevel-width="24" curvature="0"/>
      </row>
    </column>
  </column>
</ui>
