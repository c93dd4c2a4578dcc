<ui>
  <button>Play</button>
</ui>