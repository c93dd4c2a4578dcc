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
    <include src="parts/variants.xml"/>
  </stack>
</ui>
