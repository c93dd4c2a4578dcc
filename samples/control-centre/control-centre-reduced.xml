<?xml version="1.0" encoding="UTF-8"?>
<!-- The control centre as an accessibility setting asks for it: every glass an opaque lit plate. -->
<ui width="640" height="360" background="#0b0d10" reduce-transparency="true">
  <lighting source="default"/>
  <materials>
    <material name="tile-glass" extends="liquid-glass" thickness="22"/>
    <material name="wide-glass" extends="liquid-glass" thickness="30" frost="0.12"/>
  </materials>
  <style selector="label" font-size="15" color="#ffffff"/>
  <stack width="fill" height="fill" align="center">
    <image src="sunset.png" width="fill" height="fill"/>
    <include src="parts/tiles.xml"/>
  </stack>
</ui>
