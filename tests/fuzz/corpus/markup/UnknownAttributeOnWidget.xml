<ui>
  <slider valeu="0.5"/>
</ui>