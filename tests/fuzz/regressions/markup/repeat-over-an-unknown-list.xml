<ui width="320" height="240">
  <data>
    <value name="player.on" type="boolean" default="true"/>
    <list name="library.tracks">
      <field name="title" type="text"/>
      <field name="length" type="number"/>
      <field name="liked" type="boolean"/>
      <field name="accent" type="color"/>
      <field name="cover" type="image"/>
      <item title="So What" length="562" liked="true" accent="#ff8800" cover="covers/a.png"/>
      <item title="Blue in Green"/>
    </list>
    <list name="library.formats"><field name="name" type="text"/><item name="LP"/><item name="CD"/></list>
  </data>
  <column>
    <label text="Tracks"/>
    <repeat model="{library.tracks}">
      <row>
        <label text="{item.index + 1}. {item.title} ({item.length:m:ss})" color="{item.accent}"/>
        <toggle checked="{player.on}"/>
        <image src="{item.cover}"/>
        <row><repeat model="{library.formats}"><label text="{item.name}"/></repeat></row>
      </row>
    </repeat>
    <repeat model="{l.byfiarrormats}"><button text="{item.name}" visible="{item.index == 1}"/></repeat>
  </column>
</ui>
