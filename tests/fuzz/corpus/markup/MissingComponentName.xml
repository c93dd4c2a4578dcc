<ui>
  <component><button/></component>
</ui>