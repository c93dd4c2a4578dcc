<ui>
  <component name="Card"><button/></component>
  <Crad/>
</ui>