<ui-fragment>
  <material name="brass" extends="bronze" tint="#c08040"/>
  <value name="player.volume" type="number" default="0.5"/>
  <style selector=".primary" opacity="0.5"/>
  <column>
    <label text="Salt &amp; pepper &#x1F336; &lt;hot&gt;"/>
    <slider value="{player.volume}" material="brass"/>
    <Card title="Audio"/>
  </column>
</ui-fragment>
