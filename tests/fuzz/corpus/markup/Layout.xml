<ui width="320" height="200">
  <column width="fill" height="fill" align="center" justify="center" spacing="8">
    <row width="300" spacing="8" wrap="true" justify="space-between" min-height="40">
      <button width="120" max-width="100"/>
      <button width="fill" min-width="60" max-width="140"/>
      <button width="50%" min-width="200px"/>
    </row>
    <row justify="end" width="fill" max-height="32">
      <label text="a" min-width="400"/>
      <spacer width="fill" max-width="10"/>
    </row>
  </column>
</ui>
