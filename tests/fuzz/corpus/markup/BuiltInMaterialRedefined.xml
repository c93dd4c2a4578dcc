<ui>
  <materials>
    <material name="gold" roughness="0.5"/>
  </materials>
</ui>