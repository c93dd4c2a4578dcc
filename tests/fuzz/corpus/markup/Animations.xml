<ui width="320" height="200">
  <data>
    <value name="player.playing" type="boolean" default="true"/>
    <value name="level" type="number" default="0.4"/>
  </data>
  <column padding="12" spacing="8">
    <image id="spinner" width="32" height="32">
      <animation property="rotation" from="0deg" to="360deg" duration="1.2s" easing="linear" repeat="infinite"/>
    </image>
    <button id="glow" material="gold" emission="#ffb060" opacity="0.9">
      <state name="hovered" opacity="1"/>
      <transition property="opacity" duration="150ms"/>
      <animation property="emission-strength" from="0.1" to="1.4" duration="1.2s" easing="ease-in-out"
                 repeat="infinite" direction="alternate" running="{player.playing &amp;&amp; level &gt; 0.2}"/>
      <animation property="lift" duration="2s" delay="0.5s" repeat="3" easing="cubic-bezier(0.3, 1.8, 0.6, -0.8)">
        <keyframe at="0.25" value="12"/>
        <keyframe at="0.75" value="2"/>
      </animation>
      <animation property="emission" to="#4080ff" duration="10ms"/>
    </button>
    <glass-panel width="100" height="20">
      <animation property="width" from="40px" to="100px" duration="1s" running="{!player.playing}"/>
      <animation property="opacity" to="0" duration="0.01s" repeat="1000000" direction="alternate"/>
    </glass-panel>
  </column>
</ui>
