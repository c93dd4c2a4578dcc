<?xml version="1.0" encoding="UTF-8"?>
<!-- The foundation slice: one chrome button in the built-in studio. -->
<ui width="320" height="180" background="#1b1e23">
  <lighting source="default"/>
  <column width="fill" height="fill" align="center" padding="58">
    <button id="play" material="chrome" width="200" height="64" corner-radius="24" bevel="round" bevel-width="14"/>
  </column>
</ui>
