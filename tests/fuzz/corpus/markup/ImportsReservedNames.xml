<ui>
  <import plugin="reserved"/>
  <import plugin="builtin"/>
  <data><list name="rows"><field name="n" type="number"/><item n="1"/></list></data>
  <column>
    <repeat model="{rows}"><label text="{item.n}"/></repeat>
    <item/>
  </column>
</ui>
