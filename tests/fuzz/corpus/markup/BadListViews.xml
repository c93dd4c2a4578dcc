<ui>
  <data>
    <value name="count" type="number"/>
    <list name="tracks"><field name="title" type="text"/></list>
  </data>
  <column>
    <list-view model="{tracks}"><label text="{item.title}"/></list-view>
    <list-view model="{tracks}" height="fill"><label text="{item.titel}"/></list-view>
    <list-view model="{count}" height="100"><label/></list-view>
    <list-view model="{tracks}" height="100"/>
    <list-view model="{tracks}" height="100"><label/><label/></list-view>
    <list-view model="tracks" height="100" row-height="-4" selected-index="x"><label/></list-view>
    <repeat model="{tracks}"><list-view model="{tracks}" height="40"><label/></list-view></repeat>
    <list-view model="{trakcs}" height="40" direction="both"><label/></list-view>
  </column>
</ui>
