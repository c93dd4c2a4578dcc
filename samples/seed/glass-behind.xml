<?xml version="1.0" encoding="UTF-8"?>
<!-- The seed's "glass shows what is behind the device": clear and frosted glass panels over nothing show the back
     camera's hemisphere through refraction; where a widget lies behind the glass it shows that instead. -->
<ui width="480" height="240" background="#15171a">
  <lighting source="default"/>
  <row width="fill" height="fill" padding="20" spacing="20">
    <glass-panel id="clear" material="glass" width="fill" height="fill"/>
    <stack width="fill" height="fill" align="center">
      <button material="plastic" tint="#e0523f" width="120" height="120" corner-radius="60"/>
      <glass-panel id="frosted" width="fill" height="fill"/>
    </stack>
  </row>
</ui>
