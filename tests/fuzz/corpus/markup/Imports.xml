<ui width="320" height="120">
  <import plugin="meters"/>
  <data><value name="player.volume" type="number" default="0.5"/></data>
  <materials><material name="pad-gold" extends="meter-pad" tint="#ffd080"/></materials>
  <style selector="level-meter" segments="12"/>
  <column padding="8">
    <level-meter id="m" value="{player.volume}" material="meter-pad">
      <state name="hovered" value="0.9"/>
    </level-meter>
    <include src="fragment.xml"/>
  </column>
</ui>
