<ui>
  <button width="12em"/>
</ui>