<ui>
  <component name="Card"><param name="id"/><button id="{id}"/></component>
  <Card id="a"/>
  <Card id="a"/>
</ui>