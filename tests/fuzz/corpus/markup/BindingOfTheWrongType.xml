<ui>
  <data><value name="title" type="text"/></data>
  <slider value="{title}"/>
</ui>