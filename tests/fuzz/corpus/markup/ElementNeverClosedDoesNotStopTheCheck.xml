<ui>
  <column>
    <slider valeu="1"/>
