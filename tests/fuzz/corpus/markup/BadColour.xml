<ui>
  <button tint="#12345"/>
</ui>