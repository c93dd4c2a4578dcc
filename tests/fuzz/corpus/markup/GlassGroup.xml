<ui width="320" height="160" reduce-transparency="false">
  <style selector="#pair"><transition property="spacing" duration="300ms"/></style>
  <stack width="fill" height="fill">
    <glass-group id="group" spacing="24">
      <row id="pair" spacing="{true ? 8 : 40}">
        <button material="liquid-glass" text="A" width="60" height="60" corner-radius="30"/>
        <button material="frosted-glass" text="B" width="60" height="60" opacity="0.5"/>
        <button material="chrome" width="30" height="30"/>
        <glass-panel material="liquid-glass" width="60" height="60"><toggle/></glass-panel>
        <glass-group spacing="4"><button material="glass" width="10" height="10"/></glass-group>
      </row>
    </glass-group>
    <glass-group spacing="0"/>
    <glass-group spacing="4096"><scroll-view height="20"><button material="glass"/></scroll-view></glass-group>
  </stack>
</ui>
