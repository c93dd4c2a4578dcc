<ui>
  <button material="crome"/>
</ui>