<ui>
  <materials>
    <material name="brass" extends="gld"/>
  </materials>
</ui>