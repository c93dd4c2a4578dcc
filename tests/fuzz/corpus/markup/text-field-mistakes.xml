<ui width="300" height="120">
  <data><value name="form.n" type="number"/></data>
  <column>
    <text-field text="{form.n}" max-length="-1" password="maybe" on-submit="not a name" placeholder="{form.missing}"/>
    <text-field text="{form.n + 1}" read-only="yes"><label text="child"/></text-field>
    <label on-submit="h" placeholder="x"/>
  </column>
</ui>
