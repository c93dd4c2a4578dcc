<ui width="200" height="100">
  <data><value name="mix.gain" type="number" default="0.25"/></data>
  <style selector=".big" value="0.75" accent="#00ff00" width="90">
    <state name="hovered" accent="#ff0000" lit="true"/>
    <transition property="accent" duration="100ms"/>
  </style>
  <style selector="dial" label="gain"/>
  <row>
    <dial id="gain" class="big" value="{mix.gain}" on-change="h"/>
    <slider class="big"/>
    <card padding="6" align="center"><dial id="inner" class="big"/><label text="in a card"/></card>
  </row>
</ui>
