<ui>
  <column>
    <buton/>
  </column>
</ui>