<ui width="320" height="200">
  <button roughness="1.5" att-diffuse="-1" ior="0.5" brush-angle="90" specular="shiny" metallic="yes"/>
  <button roughnes="0.2" frosted="0.4"/>
  <glass-panel thickness="300" dispersion="-0.1" thicknes="4"/>
  <button><state name="hovered" anisotropy="2"/><transition property="metallic" duration="1s"/></button>
</ui>
