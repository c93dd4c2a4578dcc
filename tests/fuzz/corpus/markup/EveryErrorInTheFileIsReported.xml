<ui>
  <button width="wide"/>
  <buton/>
  <slider value="{volume}"/>
</ui>