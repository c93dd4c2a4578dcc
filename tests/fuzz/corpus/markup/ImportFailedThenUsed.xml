<ui width="320" height="240">
  <import plugin="nowhere"/>
  <import plugin="broken"/>
  <import plugin="meters"/>
  <data>
    <value name="player.volume" type="number" default="0.5"/>
    <list name="tracks"><field name="title" type="text"/><item title="One"/><item title="Two"/></list>
  </data>
  <style selector="peak-light" glow="1"/>
  <style selector="peak-light, level-meter" segments="4"/>
  <style selector="peak-lite.hot"/>
  <component name="Peak"><param name="v" default="0"/><peak-light value="{v}"/></component>
  <column padding="8">
    <peak-light id="p" value="{player.volume}"><state name="hovered" glow="2"/></peak-light>
    <Peak v="0.3"/>
    <Peek/>
    <peak-lihgt/>
    <labl text="x"/>
    <repeat model="{tracks}"><row><peak-light value="0.1"/><label text="{item.title}"/></row></repeat>
    <list-view model="{tracks}" width="200" height="80"><row height="40"><peak-light/></row></list-view>
    <level-meter value="0.9"/>
  </column>
</ui>
