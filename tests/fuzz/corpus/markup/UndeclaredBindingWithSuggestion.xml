<ui>
  <data><value name="player.volume" type="number"/></data>
  <slider value="{player.volum}"/>
</ui>