<ui>
  <slider value="{mixer.gain}"/>
</ui>