<?xml version="1.0" encoding="UTF-8"?>
<!-- A media library: 3,000 tracks (data/tracks.xml, written by generate_tracks.py) in a <list-view> on frosted glass,
     which builds widgets only for the rows near its viewport; the selected row is gold, and the now-playing bar
     holds the showcase's controls. An application with a real library fills library.tracks from C++ through
     Ui::list instead (docs/embedding.md) and sets player.* when on-select calls "play". -->
<ui width="960" height="600" background="#0c0f14">
  <lighting source="default"/>
  <data>
    <include src="data/tracks.xml"/>
    <value name="library.selected" type="number" default="3"/>
    <value name="player.title" type="text" default="Paper Quiet"/>
    <value name="player.artist" type="text" default="Glint Ensemble"/>
    <value name="player.cover" type="text" default="covers/album-16.png"/>
    <value name="player.volume" type="number" default="0.62"/>
  </data>
  <style selector=".length">
    <state name="selected" color="#3a2a08"/>
  </style>
  <stack width="fill" height="fill">
    <!-- What the frosted glass blurs: album sleeves behind it. -->
    <grid columns="6" spacing="18" padding="18" width="fill" height="fill">
      <image src="covers/album-00.png" width="fill" height="170"/>
      <image src="covers/album-05.png" width="fill" height="170"/>
      <image src="covers/album-09.png" width="fill" height="170"/>
      <image src="covers/album-14.png" width="fill" height="170"/>
      <image src="covers/album-18.png" width="fill" height="170"/>
      <image src="covers/album-22.png" width="fill" height="170"/>
      <image src="covers/album-03.png" width="fill" height="170"/>
      <image src="covers/album-07.png" width="fill" height="170"/>
      <image src="covers/album-11.png" width="fill" height="170"/>
      <image src="covers/album-16.png" width="fill" height="170"/>
      <image src="covers/album-20.png" width="fill" height="170"/>
      <image src="covers/album-01.png" width="fill" height="170"/>
      <image src="covers/album-13.png" width="fill" height="170"/>
      <image src="covers/album-02.png" width="fill" height="170"/>
      <image src="covers/album-19.png" width="fill" height="170"/>
      <image src="covers/album-06.png" width="fill" height="170"/>
      <image src="covers/album-23.png" width="fill" height="170"/>
      <image src="covers/album-10.png" width="fill" height="170"/>
    </grid>
    <column padding="28" spacing="16" width="fill" height="fill">
      <glass-panel id="library" width="fill" height="fill" padding="14">
        <column width="fill" height="fill" spacing="8">
          <row width="fill" spacing="12" align="center" padding="6" justify="space-between">
            <label text="Library" font-size="26"/>
            <label text="3,000 tracks" font-size="15" color="#c8d0da"/>
          </row>
          <list-view id="tracks" model="{library.tracks}" row-height="50" spacing="4" width="fill" height="fill"
                     selected-index="{library.selected}" on-select="play">
            <row width="fill" height="fill" padding="5" spacing="14" align="center" corner-radius="10" material="glass"
                 tint="#7d8896">
              <state name="selected" material="gold" tint="#ffffff"/>
              <image src="{item.cover}" width="40" height="40" material="plastic"/>
              <label text="{item.title}" font-size="17" width="300">
                <state name="selected" color="#2b1f05"/>
              </label>
              <label text="{item.artist}" font-size="15" color="#c0c8d2" width="fill">
                <state name="selected" color="#4a3810"/>
              </label>
              <label class="length" text="{item.length}" font-size="15" color="#c0c8d2"/>
              <spacer width="8"/>
            </row>
          </list-view>
        </column>
      </glass-panel>
      <!-- Now playing: the showcase's controls. -->
      <glass-panel id="now-playing" width="fill" height="96" padding="12">
        <row width="fill" height="fill" spacing="14" align="center">
          <image src="{player.cover}" width="72" height="72"/>
          <column spacing="4" width="190">
            <label text="{player.title}" font-size="20"/>
            <label text="{player.artist}" font-size="15" color="#c8d0da"/>
          </column>
          <button id="previous" material="chrome" width="72" height="48" corner-radius="24" text="◀◀" font-size="16"
                  color="#1c1c1c"/>
          <button id="play" material="gold" width="104" height="48" corner-radius="24" text="Pause" font-size="18"
                  color="#2e2004">
            <state name="hovered" lift="6"/>
            <state name="pressed" emission="#ffc95e" emission-strength="1.4"/>
            <transition property="lift" duration="120ms" easing="ease-out"/>
          </button>
          <button id="next" material="chrome" width="72" height="48" corner-radius="24" text="▶▶" font-size="16"
                  color="#1c1c1c"/>
          <slider id="volume" value="{player.volume}" width="fill" height="28"/>
          <toggle id="shuffle" checked="true"/>
        </row>
      </glass-panel>
    </column>
  </stack>
</ui>
