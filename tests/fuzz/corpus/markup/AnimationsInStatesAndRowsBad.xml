<ui>
  <data>
    <value name="player.on" type="boolean"/>
    <list name="tracks"><field name="playing" type="boolean"/></list>
  </data>
  <style selector="button"><state name="pressed"><animation property="lift" to="4" duration="1s"/></state></style>
  <column>
    <button>
      <state name="hovered"><animation property="lift" to="4" duration="1s" running="{player.on}"/><label/></state>
      <state name="focused"><animation property="lfit" to="4" duration="1s"/></state>
    </button>
    <repeat model="{tracks}"><row>
      <button><animation property="lift" to="4" duration="1s" running="{item.playing || player.on}"/></button>
      <button><animation property="lift" to="4" duration="1s" running="{item.plying}"/></button>
    </row></repeat>
  </column>
</ui>
