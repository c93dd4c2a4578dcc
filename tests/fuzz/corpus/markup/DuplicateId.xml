<ui>
  <button id="play"/>
  <button id="play"/>
</ui>