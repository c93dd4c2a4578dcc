<ui>
  <button>
    <state name="pressed" opacity="0.5"/>
    <transition property="opacity" duration="1s" easing="cubic-bezier(1.5,0,1,1)"/>
  </button>
</ui>