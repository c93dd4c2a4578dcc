<ui>
  <component name="Card"><param name="title"/><label text="{title}"/></component>
  <Card/>
</ui>