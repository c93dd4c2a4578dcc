<?xml version="1.0" encoding="UTF-8"?>
<!-- The control centre's tiles, laid over a sunset photograph (../sunset.png, taken by Glint's simulated camera
     rig from assets/probes/venice_sunset_256.hdr) by the files that include them: ../control-centre.xml (liquid
     glass), ../control-centre-frosted.xml (today's frosted glass) and ../control-centre-reduced.xml
     (reduce-transparency); each defines the tiles' materials, tile-glass and wide-glass. -->
<ui-fragment>
  <row spacing="18" align="center">
    <grid columns="2" spacing="14" width="262">
      <glass-panel id="wifi" material="tile-glass" width="124" height="124" corner-radius="36">
        <column width="fill" height="fill" spacing="10" align="center">
          <toggle id="wifi-on" checked="true"/>
          <label text="Wi-Fi"/>
        </column>
      </glass-panel>
      <glass-panel id="bluetooth" material="tile-glass" width="124" height="124" corner-radius="36">
        <column width="fill" height="fill" spacing="10" align="center">
          <toggle id="bluetooth-on"/>
          <label text="Bluetooth"/>
        </column>
      </glass-panel>
      <glass-panel id="focus" material="tile-glass" width="124" height="124" corner-radius="62">
        <column width="fill" height="fill" align="center">
          <label text="Focus"/>
        </column>
      </glass-panel>
      <glass-panel id="torch" material="tile-glass" width="124" height="124" corner-radius="62">
        <column width="fill" height="fill" align="center">
          <label text="Torch"/>
        </column>
      </glass-panel>
    </grid>
    <glass-panel id="sound" material="wide-glass" width="200" height="262" corner-radius="40">
      <column width="fill" height="fill" spacing="22" align="center">
        <label text="Now playing" font-size="17"/>
        <label text="Night Drive"/>
        <slider id="volume" value="0.6" width="150" height="26"/>
        <slider id="brightness" value="0.35" width="150" height="26"/>
      </column>
    </glass-panel>
  </row>
</ui-fragment>
