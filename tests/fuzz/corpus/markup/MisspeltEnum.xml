<ui>
  <button bevel="rounded"/>
</ui>