<ui>
  <button>
    <state name="pressed" opacity="0.5"/>
    <transition property="opacity"/>
  </button>
</ui>