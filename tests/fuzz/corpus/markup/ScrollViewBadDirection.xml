<ui>
  <scroll-view direction="diagonal" scroll-y="-5">
    <label text="x"/>
  </scroll-view>
</ui>
