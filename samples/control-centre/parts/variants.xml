<?xml version="1.0" encoding="UTF-8"?>
<!-- The glass variants side by side, laid over the sunset photograph by the files that include them:
     ../control-centre-variants.xml (as drawn) and ../control-centre-variants-reduced.xml (reduce-transparency); each
     defines the tiles' material, tile-glass, and their styles. -->
<ui-fragment>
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
</ui-fragment>
