<ui width="320" height="160" frame-budget="16">
  <glass-panel material="liquid-glass" width="120" height="80"/>
  <ui frame-budget="2s"/>
  <glass-panel frame-budget="-1ms" material="frosted-glass"/>
</ui>
