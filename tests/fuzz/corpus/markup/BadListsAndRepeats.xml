<ui>
  <data>
    <value name="player.volume" type="number"/>
    <list name="library.tracks">
      <field name="title" type="txt"/>
      <field name="length" type="number"/>
      <field name="length" type="text"/>
      <field name="index" type="number"/>
      <item length="long" titel="x"/>
    </list>
    <list name="empty"/>
    <list name="player.volume"><field name="x" type="number"/><item x="1" y="2"/><field name="y" type="text"/></list>
  </data>
  <column>
    <repeat model="{library.tracks}"><label text="{item.titel}"/></repeat>
    <repeat model="{library.tracks}"/>
    <repeat model="{empty}"><label/><label/></repeat>
    <repeat model="{player.volume}"><label id="a" text="{item.x + player.volume}"/></repeat>
    <repeat model="library"><repeat model="{x}"/></repeat>
    <label text="{item.title}"/>
    <repeat/>
  </column>
  <repeat model="{library.tracks}"><repeat model="{library.tracks}"><label/></repeat></repeat>
</ui>
