<ui width="240" height="200" legibility-guard="false">
  <data>
    <value name="selected" type="number" default="-1"/>
    <list name="tracks">
      <field name="title" type="text"/>
      <field name="lit" type="boolean"/>
      <item title="So What"/><item title="Freddie Freeloader"/><item title="Blue in Green"/><item title="All Blues"/>
      <item title="Flamenco Sketches"/><item title="Milestones"/><item title="Kind of Blue"/><item title="Sketches"/>
    </list>
  </data>
  <column padding="8" width="fill" height="fill">
    <list-view id="tracks" model="{tracks}" row-height="36" spacing="6" width="fill" height="184"
               selected-index="{selected}">
      <row spacing="8">
        <state name="selected" material="gold"/>
        <toggle checked="{item.lit}" width="50" height="28"/><label text="{item.title}"/>
      </row>
    </list-view>
  </column>
</ui>
