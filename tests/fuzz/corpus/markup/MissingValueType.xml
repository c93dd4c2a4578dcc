<ui>
  <data>
    <value name="player.volume"/>
  </data>
</ui>