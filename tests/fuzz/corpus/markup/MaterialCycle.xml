<ui>
  <materials>
    <material name="a" extends="b"/>
    <material name="b" extends="a"/>
  </materials>
</ui>