<ui width="320" height="240">
  <pages current="setings">
    <page name="home"/>
    <page name="settings"/>
    <page name="home"/>
    <button text="not a page"/>
  </pages>
</ui>
