<ui>
  <data>
    <value name="nav.page" type="text" default="home"/>
    <value name="n" type="number"/>
    <list name="l"><field name="f" type="text"/><item f="x"/></list>
  </data>
  <column>
    <button on-click="set(nav.pge, 'settings')"/>
    <button on-click="set(nav.page, 3)"/>
    <button on-click="set(nav.page, n +)"/>
    <button on-click="set(nav.page)"/>
    <button on-click="set(, 1)"/>
    <button on-click="set(item.x, 1)"/>
    <repeat model="{l}"><button on-click="set(n, 1)"/></repeat>
  </column>
  <pages transition="swipe" duration="2" easing="bouncy"><page name="a"/></pages>
</ui>
