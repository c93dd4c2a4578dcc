<ui>
  <row>
    <button/>
  </column>
</ui>