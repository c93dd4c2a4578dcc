<ui width="320" height="120">
  <materials><material name="pad-gold" extends="meter-pad" tint="#ffd080"/></materials>
  <style selector="level-meter" segments="12"/>
  <style selector="level-meter.hot, #m" accent="#ff4020"/>
  <column padding="8">
    <level-meter id="m" value="{player.volume}" material="meter-pad"/>
    <level-metr value="0.2"/>
    <row><level-meter/><button material="pad-gold"/></row>
  </column>
</ui>
