<ui width="320" height="240">
  <data><value name="nav.page" type="text" default="home"/></data>
  <pages id="pages" current="{nav.page}" padding="12">
    <page name="home"><column><button id="open" text="Settings"/></column></page>
    <page name="settings"><stack><toggle id="sound"/></stack></page>
  </pages>
</ui>
