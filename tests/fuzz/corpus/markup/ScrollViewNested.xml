<ui width="320" height="240">
  <data>
    <value name="view.y" type="number" default="40"/>
  </data>
  <scroll-view id="outer" height="200" direction="both" scroll-y="{view.y}" on-scroll="scrolled" padding="8">
    <column spacing="6">
      <glass-panel width="400" height="80"/>
      <scroll-view id="inner" direction="horizontal" width="200" height="60" scroll-x="30">
        <button text="A"/>
        <button text="B" emission-strength="4"/>
      </scroll-view>
    </column>
  </scroll-view>
</ui>
