<ui viewer-distance="1200px">
  <materials><material name="tile" extends="gold" bump-depth="2px"/></materials>
  <label font-size="48px" relief-depth="2px"/>
  <scroll-view scroll-y="10px" padding="4px"/>
  <label font-size="48pt"/>
</ui>