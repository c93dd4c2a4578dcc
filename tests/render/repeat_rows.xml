<ui width="240" height="200" legibility-guard="false">
  <data>
    <list name="tracks">
      <field name="title" type="text"/>
      <field name="lit" type="boolean"/>
      <item title="So What"/><item title="Freddie Freeloader"/><item title="Blue in Green"/><item title="All Blues"/>
    </list>
  </data>
  <column padding="8" spacing="6">
    <repeat model="{tracks}">
      <row spacing="8" height="36"><toggle checked="{item.lit}" width="50" height="28"/><label text="{item.title}"/></row>
    </repeat>
  </column>
</ui>
