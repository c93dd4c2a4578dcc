<ui width="320" height="200">
  <glass-panel variant="frosty"/>
  <glass-panel variant="" tint="blue-ish"/>
  <glass-panel varient="clear"><state name="hovered" variant="3"/></glass-panel>
</ui>
