<ui>
  <component name="Card"><param name="title" default=""/><label text="{title}"/></component>
  <Card titel="Audio"/>
</ui>