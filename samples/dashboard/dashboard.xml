<?xml version="1.0" encoding="UTF-8"?>
<!-- A home dashboard a product would ship: climate, lights and energy tiles on ceramic, with brushed-metal
     sliders and chrome toggles, over a dark backplate. Snapshot cases render it in a light studio and at sunset. -->
<ui width="640" height="400" background="#0e1014">
  <lighting source="default"/>
  <!-- The slider sets the climate target across 16-26 °C; the label computes the temperature from it. -->
  <data>
    <value name="climate.level" type="number" default="0.55"/>
    <value name="energy.today" type="number" default="7.2"/>
  </data>
  <grid columns="3" spacing="16" padding="20" width="fill" height="fill">
    <column id="climate" material="ceramic" tint="#dfe6ee" corner-radius="18" padding="14" spacing="10" width="fill" height="170">
      <label text="Climate" font-size="18" color="#1d2430"/>
      <label text="{16 + climate.level * 10:0.1} °C" font-size="30" color="#1d2430"/>
      <slider id="target-temperature" value="{climate.level}" width="fill" height="24"/>
    </column>
    <column id="lights" material="ceramic" tint="#efe6d6" corner-radius="18" padding="14" spacing="12" width="fill" height="170">
      <label text="Lights" font-size="18" color="#2a2010"/>
      <row spacing="10"><label text="Kitchen" font-size="15" color="#2a2010"/><spacer width="fill"/><toggle id="kitchen" checked="true"/></row>
      <row spacing="10"><label text="Hall" font-size="15" color="#2a2010"/><spacer width="fill"/><toggle id="hall"/></row>
    </column>
    <column id="energy" material="ceramic" tint="#dde9df" corner-radius="18" padding="14" spacing="10" width="fill" height="170">
      <label text="Energy today" font-size="18" color="#13281a"/>
      <label text="{energy.today:0.1} kWh" font-size="30" color="#13281a"/>
      <slider id="budget" value="0.72" width="fill" height="24"/>
    </column>
    <button id="scene-morning" material="gold" corner-radius="22" text="Morning" font-size="18" color="#2e2004" width="fill" height="64"/>
    <button id="scene-away" material="chrome" corner-radius="22" text="Away" font-size="18" color="#15181c" width="fill" height="64"/>
    <button id="scene-night" material="plastic" tint="#2a3a6a" corner-radius="22" text="Night" font-size="18" color="#e8ecff" width="fill" height="64"/>
  </grid>
</ui>
