<ui>
  <data>
    <value name="player.volume" type="number" default="loud"/>
  </data>
</ui>