<?xml version="1.0" encoding="UTF-8"?>
<!-- A settings screen built from reusable parts: components from an included fragment, styles with states and
     transitions, materials that extend the built-ins, and controls bound to declared data. -->
<ui width="480" height="360" background="#15181d">
  <lighting source="default"/>
  <materials>
    <material name="brass" extends="gold" roughness="0.28" tint="#f0d8a8"/>
    <material name="satin" extends="brushed-metal" roughness="0.42" anisotropy="0.6" brush-angle="90deg"/>
  </materials>
  <data>
    <value name="audio.volume" type="number" default="0.7"/>
    <value name="audio.muted" type="boolean" default="false"/>
    <value name="display.night" type="boolean" default="true"/>
    <value name="display.brightness" type="number" default="0.4"/>
  </data>
  <style selector="label" font-size="16" color="#e6e8eb"/>
  <style selector=".heading" font-size="22"/>
  <style selector="button" width="112" height="44" corner-radius="22" font-size="16" color="#1c1c1c">
    <state name="hovered" tint="#fff6e6"/>
    <state name="pressed" opacity="0.8"/>
    <state name="disabled" opacity="0.45"/>
    <transition property="opacity" duration="150ms" easing="ease-out"/>
    <transition property="tint" duration="120ms" easing="cubic-bezier(0.2, 0, 0.2, 1)"/>
  </style>
  <include src="parts/setting-rows.xml"/>
  <glass-panel id="settings" width="fill" height="fill">
    <column width="fill" height="fill" spacing="14" padding="8">
      <label class="heading" text="Settings"/>
      <SettingSlider label="Volume" value="{audio.volume}"/>
      <SettingToggle id="mute" label="Mute" checked="{audio.muted}"/>
      <SettingToggle id="night" label="Night mode" checked="{display.night}"/>
      <SettingSlider label="Brightness" value="{display.brightness}"/>
      <row width="fill" spacing="12" align="center" justify="end">
        <button id="reset" material="satin" text="Reset" on-click="resetSettings"/>
        <button id="done" material="brass" text="Done" on-click="closeSettings"/>
      </row>
    </column>
  </glass-panel>
</ui>
