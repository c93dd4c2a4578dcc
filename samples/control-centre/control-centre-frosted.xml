<?xml version="1.0" encoding="UTF-8"?>
<!-- The control centre in today's frosted glass, to set beside control-centre.xml's liquid glass (docs/gallery.md). -->
<ui width="640" height="360" background="#0b0d10">
  <lighting source="default"/>
  <materials>
    <material name="tile-glass" extends="frosted-glass"/>
    <material name="wide-glass" extends="frosted-glass"/>
  </materials>
  <style selector="label" font-size="15" color="#ffffff"/>
  <stack width="fill" height="fill" align="center">
    <image src="sunset.png" width="fill" height="fill"/>
    <include src="parts/tiles.xml"/>
  </stack>
</ui>
