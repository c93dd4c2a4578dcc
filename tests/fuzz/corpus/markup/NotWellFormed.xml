<ui>
  <!-- a -- b -->
  <label text="fish & chips &nbsp; café &#0;"/>
</ui>
