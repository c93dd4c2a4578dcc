<ui>
  <row>
    <button material="chrome">
  </row>
  <buton/>
</ui>