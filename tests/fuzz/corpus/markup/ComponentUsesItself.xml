<ui>
  <component name="Loop"><column><Loop/></column></component>
  <Loop/>
</ui>