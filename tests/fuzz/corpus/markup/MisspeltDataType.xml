<ui>
  <data>
    <value name="player.volume" type="nubmer"/>
  </data>
</ui>