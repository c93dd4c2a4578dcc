<ui>
  <button>
    <state name="pressed" bevel="flat"/>
    <transition property="bevel" duration="1s"/>
  </button>
</ui>