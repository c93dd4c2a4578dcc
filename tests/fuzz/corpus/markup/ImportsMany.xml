<ui>
  <import plugin="meters"/>
  <import plugin="meters"/>
  <import plugin="gauges"/>
  <import plugin="broken"/>
  <import plugin="builtin"/>
  <import plugin="nowhere"/>
  <import plugin="../lib/meters.so"/>
  <import/>
  <import plugin="meters" extra="1">text</import>
  <import plugin="meters"><level-meter/></import>
  <level-meter segmnts="3" value="2"/>
</ui>
