<ui>
  <data>
    <value name="player.volume" type="number" default="0.62"/>
    <value name="player.playing" type="boolean" default="true"/>
    <value name="player.muted" type="boolean"/>
    <value name="track.position" type="number" default="222"/>
    <value name="track.title" type="text" default="Night Drive"/>
    <value name="theme.accent" type="color" default="#3c7bd2"/>
    <value name="ui.dark-mode" type="boolean"/>
  </data>
  <column>
    <label text="{player.volume * 100:1} %" opacity="{clamp(player.volume * 2, 0.2, 1)}"/>
    <label text="{track.position:m:ss} / {format(track.position + 3600, 'h:mm:ss')} {{live}}"/>
    <label text="{track.title + ' (' + (player.playing ? 'playing' : 'paused') + ')'}"/>
    <button text="{player.playing ? 'Pause' : 'Play'}" visible="{player.playing &amp;&amp; !player.muted}"
            enabled="{track.position &gt;= 0 || ui.dark-mode}" tint="{mix(theme.accent, #d2453c, player.volume)}">
      <transition property="tint" duration="150ms"/>
    </button>
    <slider value="{player.volume}" width="{max(120, min(track.position, 300))}"/>
    <label text="{-(1 - 2) * 3 % 2 / 4:0.01} {1 &lt; 2 == true != false}"/>
  </column>
</ui>
