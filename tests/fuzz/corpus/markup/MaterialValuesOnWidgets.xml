<ui width="320" height="200">
  <data><value name="dimmer.level" type="number" default="0.4"/></data>
  <style selector=".satin" roughness="0.45" att-reflection="0.8" anisotropy="0.6" brush-angle="90deg"/>
  <column padding="12" spacing="8" material="brushed-metal" specular="#c0c4c8" metallic="true">
    <button id="key" class="satin" material="gold" att-diffuse="0.5">
      <state name="hovered" roughness="0.05" specular="#ffe0a0"/>
      <transition property="roughness" duration="200ms"/>
      <animation property="att-reflection" from="0.2" to="1.6" duration="1s" repeat="infinite" direction="alternate"/>
    </button>
    <glass-panel id="dialog" frost="{dimmer.level}" ior="{1 + dimmer.level}"/>
    <glass-panel id="lens" material="liquid-glass" thickness="18px" dispersion="{dimmer.level / 4}">
      <state name="hovered" thickness="40"/>
      <transition property="thickness" duration="300ms"/>
    </glass-panel>
    <slider id="dimmer" value="{dimmer.level}" roughness="{1 - dimmer.level}"/>
  </column>
</ui>
