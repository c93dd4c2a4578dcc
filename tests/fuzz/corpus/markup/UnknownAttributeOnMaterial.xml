<ui>
  <materials>
    <material name="brass" extends="gold" roughnes="0.2"/>
  </materials>
</ui>