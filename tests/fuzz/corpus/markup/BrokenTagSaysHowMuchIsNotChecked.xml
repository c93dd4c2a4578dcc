<ui>
  <button id=a/>
  <buton/>
</ui>