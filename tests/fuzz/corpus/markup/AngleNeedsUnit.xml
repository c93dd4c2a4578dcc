<ui>
  <image rotation="90"/>
</ui>