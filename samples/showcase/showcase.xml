<?xml version="1.0" encoding="UTF-8"?>
<!-- Glint's front page: a media player whose frosted glass panel floats over album covers. Chrome buttons,
     a brushed-metal slider, toggles and labels, all lit by the built-in studio. -->
<ui width="720" height="420" background="#101318">
  <lighting source="default"/>
  <!-- An application sets and observes player.volume by name; samples/embed does. -->
  <data><value name="player.volume" type="number" default="0.62"/></data>
  <stack width="fill" height="fill" align="center">
    <grid columns="4" spacing="16" padding="24" width="fill" height="fill">
      <button id="cover-1" material="plastic" tint="#e0523f" width="fill" height="170" corner-radius="18" curvature="0"/>
      <button id="cover-2" material="plastic" tint="#f2b233" width="fill" height="170" corner-radius="18" curvature="0"/>
      <button id="cover-3" material="plastic" tint="#3f8ee0" width="fill" height="170" corner-radius="18" curvature="0"/>
      <button id="cover-4" material="plastic" tint="#46b86a" width="fill" height="170" corner-radius="18" curvature="0"/>
      <button id="cover-5" material="gold" width="fill" height="170" corner-radius="18"/>
      <button id="cover-6" material="chrome" width="fill" height="170" corner-radius="18"/>
      <button id="cover-7" material="ceramic" width="fill" height="170" corner-radius="18"/>
      <button id="cover-8" material="plastic" tint="#8a4fd0" width="fill" height="170" corner-radius="18" curvature="0"/>
    </grid>
    <glass-panel id="player" width="560" height="256">
      <column width="fill" height="fill" spacing="14" padding="8" align="center">
        <label id="title" text="Night Drive — Glint Ensemble" font-size="24"/>
        <row spacing="18" align="center">
          <button id="previous" material="chrome" width="84" height="56" corner-radius="28" text="◀◀" font-size="18" color="#1c1c1c"/>
          <button id="play" material="gold" width="124" height="56" corner-radius="28" text="Play" font-size="20" color="#2e2004" on-click="play">
            <!-- The seed's lighting cue: the pressed button glows, the hovered one lifts toward the viewer. -->
            <state name="hovered" lift="6"/>
            <state name="pressed" emission="#ffc95e" emission-strength="1.4"/>
            <transition property="lift" duration="120ms" easing="ease-out"/>
          </button>
          <button id="next" material="chrome" width="84" height="56" corner-radius="28" text="▶▶" font-size="18" color="#1c1c1c"/>
        </row>
        <slider id="volume" value="{player.volume}" width="440" height="28"/>
        <row spacing="14" align="center">
          <label text="Shuffle" font-size="16"/>
          <toggle id="shuffle" checked="true"/>
          <spacer width="24"/>
          <label text="Repeat" font-size="16"/>
          <toggle id="repeat"/>
        </row>
      </column>
    </glass-panel>
  </stack>
</ui>
