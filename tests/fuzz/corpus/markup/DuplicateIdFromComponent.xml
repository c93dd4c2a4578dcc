<ui>
  <component name="Card"><button id="ok"/></component>
  <Card/>
  <Card/>
</ui>