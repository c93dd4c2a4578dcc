<ui width="320" height="200">
  <data><value name="glass.kind" type="text" default="regular"/></data>
  <style selector=".tile" variant="regular" thickness="20" dispersion="0.05"/>
  <row padding="12" spacing="8" background="#f0f0f0">
    <glass-panel class="tile" material="liquid-glass"><label text="Regular" color="#ffffff"/></glass-panel>
    <glass-panel variant="clear" material="liquid-glass"><label text="Clear"/></glass-panel>
    <glass-panel variant="tinted" tint="#2f6fd8">
      <state name="hovered" variant="{glass.kind}" tint="#d82f6f"/>
      <transition property="tint" duration="200ms"/>
      <label text="Tinted" color="#1c1c1e"/>
    </glass-panel>
    <button material="liquid-glass" variant="regular" text="Go"/>
  </row>
</ui>
