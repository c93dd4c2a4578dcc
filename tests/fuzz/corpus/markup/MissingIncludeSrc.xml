<ui>
  <include/>
</ui>