<?xml version="1.0" encoding="UTF-8"?>
<!-- The glass variants side by side over the sunset photograph: the liquid glass as its material has it, regular
     (veiled just enough for its white captions' 4.5:1), clear (a quarter of the frost, no veil) and tinted (its tint
     over what is behind, then veiled); the lower row carries dark captions, which regular and tinted glass veil
     toward white. Making `dusk` visible dims the photograph, the dark backdrop of the snapshot cases. -->
<ui width="640" height="360" background="#0b0d10">
  <lighting source="default"/>
  <materials>
    <material name="tile-glass" extends="liquid-glass" thickness="22"/>
  </materials>
  <style selector="glass-panel" material="tile-glass" width="128" height="128" corner-radius="34" align="center"/>
  <style selector="label" font-size="15" color="#ffffff"/>
  <style selector=".dark-text" color="#1c1c1e"/>
  <stack width="fill" height="fill" align="center">
    <image src="sunset.png" width="fill" height="fill"/>
    <stack id="dusk" width="fill" height="fill" corner-radius="0" background="#05070cd0" visible="false"/>
    <column spacing="20" align="center">
      <row spacing="18" align="center">
        <glass-panel id="plain"><label text="As it is"/></glass-panel>
        <glass-panel id="regular" variant="regular"><label text="Regular"/></glass-panel>
        <glass-panel id="clear" variant="clear"><label text="Clear"/></glass-panel>
        <glass-panel id="tinted" variant="tinted" tint="#2f6fd8"><label text="Tinted"/></glass-panel>
      </row>
      <row spacing="18" align="center">
        <glass-panel height="64" corner-radius="32"><label class="dark-text" text="As it is"/></glass-panel>
        <glass-panel height="64" corner-radius="32" variant="regular"><label class="dark-text" text="Regular"/></glass-panel>
        <glass-panel height="64" corner-radius="32" variant="clear"><label class="dark-text" text="Clear"/></glass-panel>
        <glass-panel height="64" corner-radius="32" variant="tinted" tint="#ffd75e"><label class="dark-text" text="Tinted"/></glass-panel>
      </row>
    </column>
  </stack>
</ui>
