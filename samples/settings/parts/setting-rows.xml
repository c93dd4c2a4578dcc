<?xml version="1.0" encoding="UTF-8"?>
<!-- The rows of the settings screen: a label beside a slider (and its value as a percentage, computed from the
     data the slider edits) or a toggle. Included by ../settings.xml. -->
<ui-fragment>
  <component name="SettingSlider">
    <param name="label"/>
    <param name="value" default="0.5"/>
    <row width="fill" spacing="16" align="center">
      <label text="{label}" width="140"/>
      <slider value="{value}" width="fill" height="28" on-change="settingChanged"/>
      <label text="{value * 100:1} %" width="52"/>
    </row>
  </component>
  <component name="SettingToggle">
    <param name="id"/>
    <param name="label"/>
    <param name="checked" default="false"/>
    <row width="fill" spacing="16" align="center" justify="space-between">
      <label text="{label}" width="140"/>
      <toggle id="{id}" checked="{checked}" on-change="settingChanged"/>
    </row>
  </component>
</ui-fragment>
