<?xml version="1.0" encoding="UTF-8"?>
<!-- Two pages and motion that runs by itself: a player page with a spinner while the library loads and a glow that
     pulses while it plays, and a settings page reached from a button, with no C++: the buttons set the data the
     <pages> follows, and the pages slide by their order. -->
<ui width="480" height="320" background="#14171c">
  <lighting source="default"/>
  <data>
    <value name="nav.page" type="text" default="player"/>
    <value name="player.playing" type="boolean" default="true"/>
    <value name="library.loading" type="boolean" default="true"/>
    <value name="audio.volume" type="number" default="0.6"/>
    <value name="display.night" type="boolean" default="true"/>
  </data>
  <style selector="label" font-size="16" color="#e6e8eb"/>
  <style selector=".heading" font-size="22"/>
  <style selector="button" height="44" corner-radius="22" font-size="16" color="#1c1c1c">
    <state name="hovered" tint="#fff6e6"/>
    <state name="pressed" opacity="0.8"/>
    <transition property="opacity" duration="150ms" easing="ease-out"/>
  </style>
  <stack width="fill" height="fill">
    <!-- The album covers the glass pages slide over. -->
    <grid columns="4" spacing="14" padding="20" width="fill" height="fill">
      <button material="plastic" tint="#e0523f" width="fill" height="130" corner-radius="16" curvature="0"/>
      <button material="plastic" tint="#f2b233" width="fill" height="130" corner-radius="16" curvature="0"/>
      <button material="plastic" tint="#3f8ee0" width="fill" height="130" corner-radius="16" curvature="0"/>
      <button material="plastic" tint="#46b86a" width="fill" height="130" corner-radius="16" curvature="0"/>
      <button material="gold" width="fill" height="130" corner-radius="16"/>
      <button material="plastic" tint="#8a4fd0" width="fill" height="130" corner-radius="16" curvature="0"/>
      <button material="ceramic" width="fill" height="130" corner-radius="16"/>
      <button material="chrome" width="fill" height="130" corner-radius="16"/>
    </grid>
    <pages id="pages" current="{nav.page}" width="fill" height="fill" padding="40" transition="slide" duration="400ms"
           easing="ease-in-out">
      <page name="player" width="fill" height="fill">
        <glass-panel width="fill" height="fill">
          <column width="fill" height="fill" spacing="16" padding="8">
            <row width="fill" spacing="12" align="center" justify="space-between">
              <label class="heading" text="Now playing"/>
              <image id="spinner" src="spinner.png" width="28" height="28" visible="{library.loading}">
                <animation property="rotation" from="0deg" to="360deg" duration="1.2s" easing="linear" repeat="infinite"/>
              </image>
            </row>
            <label text="{player.playing ? 'Glass Harmonica, Op. 3' : 'Paused'}"/>
            <spacer height="fill"/>
            <row width="fill" spacing="12" align="center" justify="space-between">
              <button id="play" material="gold" width="120" text="{player.playing ? 'Pause' : 'Play'}"
                      emission="#ffb45a" on-click="set(player.playing, !player.playing)">
                <animation property="emission-strength" from="0.05" to="0.9" duration="1.4s" easing="ease-in-out"
                           repeat="infinite" direction="alternate" running="{player.playing}"/>
              </button>
              <button id="open-settings" material="brushed-metal" width="120" text="Settings"
                      on-click="set(nav.page, 'settings')"/>
            </row>
          </column>
        </glass-panel>
      </page>
      <page name="settings" width="fill" height="fill">
        <glass-panel width="fill" height="fill">
          <column width="fill" height="fill" spacing="12" padding="8">
            <label class="heading" text="Settings"/>
            <row width="fill" spacing="12" align="center">
              <label text="Volume" width="120"/>
              <slider id="volume" width="fill" value="{audio.volume}"/>
            </row>
            <row width="fill" spacing="12" align="center">
              <label text="Night mode" width="120"/>
              <toggle id="night" checked="{display.night}"/>
            </row>
            <spacer height="fill"/>
            <row width="fill" align="center" justify="end">
              <button id="back" material="gold" width="120" text="Back" on-click="set(nav.page, 'player')"/>
            </row>
          </column>
        </glass-panel>
      </page>
    </pages>
  </stack>
</ui>
