<ui width="320" height="240">
  <data>
    <value name="nav.page" type="text" default="home"/>
    <value name="count" type="number"/>
    <value name="on" type="boolean"/>
  </data>
  <pages id="pages" current="{nav.page}" transition="zoom" duration="300ms" easing="cubic-bezier(0.2, 1.6, 0.4, -0.5)">
    <page name="home"><column>
      <button id="open" text="Settings" on-click="set(nav.page, 'settings')"/>
      <button id="nowhere" text="Nowhere" on-click="set(nav.page, 'setings')"/>
      <button id="more" text="More" on-click="set(count, clamp(count + 1, 0, 3))"/>
      <toggle id="flag" on-change="set(on, !on)"/>
    </column></page>
    <page name="settings"><stack>
      <pages current="{on ? 'b' : 'a'}" transition="slide" duration="0s"><page name="a"/><page name="b"/></pages>
      <button id="back" text="Back" on-click="set(nav.page, 'home')"/>
    </stack></page>
    <page name="about"><label text="{count}"/></page>
  </pages>
</ui>
