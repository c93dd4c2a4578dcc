<ui>
  <materials>
    <material extends="gold"/>
  </materials>
</ui>