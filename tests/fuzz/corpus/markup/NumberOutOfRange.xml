<ui>
  <button opacity="1.5"/>
</ui>