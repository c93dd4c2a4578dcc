<ui>
  <button>
    <transition property="opacity" duration="1s"/>
  </button>
</ui>