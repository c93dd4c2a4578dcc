<ui width="320" height="160" frame-budget="16ms" reduce-transparency="false">
  <row spacing="8" padding="8">
    <glass-panel material="liquid-glass" width="120" height="80" dispersion="0.04"/>
    <glass-panel material="frosted-glass" width="120" height="80"/>
  </row>
</ui>
