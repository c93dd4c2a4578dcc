<ui>
  <button>
    <state name="pressed" enabled="false"/>
  </button>
</ui>