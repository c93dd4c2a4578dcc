<?xml version="1.0" encoding="UTF-8"?>
<!-- The control centre's media controls as a glass group over the photograph: three liquid-glass drops that fuse
     into one glass when they come closer than the group's spacing. Click Play in glint view: the row closes up
     (a transition on its spacing) and the drops run together; click again and they part. -->
<ui width="640" height="360" background="#0b0d10">
  <lighting source="default"/>
  <data>
    <value name="media.together" type="boolean" default="false"/>
  </data>
  <materials>
    <material name="drop-glass" extends="liquid-glass" thickness="22"/>
  </materials>
  <style selector="label" font-size="15" color="#ffffff"/>
  <style selector="button" material="drop-glass" font-size="15" color="#ffffff"/>
  <style selector="#drops">
    <transition property="spacing" duration="800ms" easing="linear"/>
  </style>
  <stack width="fill" height="fill" align="center">
    <image src="sunset.png" width="fill" height="fill"/>
    <column spacing="28" align="center">
      <label text="Night Drive"/>
      <glass-group id="media" spacing="22">
        <row id="drops" spacing="{media.together ? 0 : 56}" align="center">
          <button id="previous" text="Prev" width="92" height="92" corner-radius="46"/>
          <button id="play" text="Play" width="124" height="124" corner-radius="62"
                  on-click="set(media.together, !media.together)"/>
          <button id="next" text="Next" width="92" height="92" corner-radius="46"/>
        </row>
      </glass-group>
    </column>
  </stack>
</ui>
