<ui-fragment>
  <level-meter/>
  <import plugin="meters"/>
  <row><import plugin="meters"/><level-meter value="0.2"/></row>
  <component name="Meter"><import plugin="gauges"/><level-meter/></component>
  <Meter/>
  <materials><import plugin="meters"/></materials>
  <data><import plugin="meters"/></data>
  <style selector="level-meter"><import plugin="meters"/></style>
  <level-meter><import plugin="meters"/><state name="pressed"><import plugin="meters"/></state></level-meter>
</ui-fragment>
