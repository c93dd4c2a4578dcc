<ui>
  <button>
    <state name="pressed" opacity="0.5"/>
    <transition property="opacity" duration="150ms" easing="ease-inn"/>
  </button>
</ui>