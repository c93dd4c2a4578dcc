<ui>
  <toggle>On</toggle>
</ui>
