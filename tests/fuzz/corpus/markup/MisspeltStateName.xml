<ui>
  <button>
    <state name="presed" opacity="0.5"/>
  </button>
</ui>