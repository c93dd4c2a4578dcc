<ui width="320" height="160">
  <materials>
    <material name="lens" extends="liquid-glass" thickness="32" ior="1.6" dispersion="0.08"/>
    <material name="thin" extends="glass" thickness="2px"/>
    <material name="bad" extends="liquid-glass" thickness="-1" dispersion="0.9"/>
  </materials>
  <stack width="fill" height="fill">
    <button material="plastic" width="40" height="fill"/>
    <glass-panel material="lens" width="200" height="100"/>
    <glass-panel material="liquid-glass" width="80" height="60" corner-radius="30"/>
  </stack>
</ui>
