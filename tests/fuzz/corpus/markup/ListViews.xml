<ui width="320" height="240">
  <data>
    <value name="library.selected" type="number" default="1"/>
    <list name="library.tracks">
      <field name="title" type="text"/>
      <field name="length" type="number"/>
      <field name="cover" type="image"/>
      <item title="So What" length="562"/>
      <item title="Blue in Green" length="337"/>
      <item title="Flamenco Sketches" length="566"/>
    </list>
    <list name="library.tags"><field name="name" type="text"/><item name="modal"/></list>
  </data>
  <column padding="8" spacing="8" width="fill" height="fill">
    <list-view id="tracks" model="{library.tracks}" row-height="32" spacing="4" width="fill" height="fill"
               selected-index="{library.selected}" on-select="picked" on-scroll="scrolled" scroll-y="10">
      <row width="fill" padding="4" material="chrome">
        <state name="selected" material="gold"/>
        <label text="{item.index + 1}: {item.title}"/>
        <label text="{item.length / 60:1} min" visible="{item.length > 400}"/>
        <repeat model="{library.tags}"><label text="{item.name}"/></repeat>
      </row>
    </list-view>
    <list-view id="measured" model="{library.tracks}" width="fill" height="80">
      <column width="fill"><label text="{item.title}"/><image src="{item.cover}" height="{item.length / 10}"/></column>
    </list-view>
  </column>
</ui>
