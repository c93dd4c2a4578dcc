<?xml version="1.0" encoding="UTF-8"?>
<!-- The glass variants as an accessibility setting asks for them: every glass an opaque lit plate, the tinted
     tiles plates of their tints. -->
<ui width="640" height="360" background="#0b0d10" reduce-transparency="true">
  <lighting source="default"/>
  <materials>
    <material name="tile-glass" extends="liquid-glass" thickness="22"/>
  </materials>
  <style selector="glass-panel" material="tile-glass" width="128" height="128" corner-radius="34" align="center"/>
  <style selector="label" font-size="15" color="#ffffff"/>
  <style selector=".dark-text" color="#1c1c1e"/>
  <stack width="fill" height="fill" align="center">
    <image src="sunset.png" width="fill" height="fill"/>
    <include src="parts/variants.xml"/>
  </stack>
</ui>
