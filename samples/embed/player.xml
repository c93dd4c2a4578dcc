<?xml version="1.0" encoding="UTF-8"?>
<!-- The embedding sample's UI: a play button and a volume slider bound to player.volume, and <level-meter>, a
     widget type of the meters plugin (samples/plugins/meters), bound to the same value: dragging along the meter
     sets the volume as the slider does. The plugin is found beside this file, in GLINT_PLUGIN_PATH or in the
     install's lib/glint/plugins; glint snap and lint also take it with plugin PATH. -->
<ui width="480" height="200" background="#101318">
  <import plugin="meters"/>
  <lighting source="default"/>
  <data><value name="player.volume" type="number" default="0.5"/></data>
  <style selector="level-meter" segments="12" accent="#ffb347"/>
  <column width="fill" height="fill" padding="24" spacing="18" align="center">
    <row spacing="18" align="center">
      <button id="play" material="gold" width="124" height="56" corner-radius="28" text="Play" font-size="20"
              color="#2e2004" on-click="play"/>
      <level-meter id="level" value="{player.volume}" width="280" height="40">
        <state name="hovered" accent="#ffe08a"/>
      </level-meter>
    </row>
    <slider id="volume" value="{player.volume}" width="420" height="28"/>
  </column>
</ui>
