<ui>
  <data><value name="player.playing" type="boolean"/></data>
  <column>
    <image id="i">
      <animation property="rotaton" to="1turn" duration="1s"/>
      <animation property="visible" to="false" duration="1s"/>
      <animation property="rotation" from="red" to="90deg" duration="0s"/>
      <animation property="opacity" to="0" duration="1s" repeat="0"/>
      <animation property="opacity" to="0" duration="1s" repeat="2.5" direction="backwards" easing="eas"/>
      <animation property="opacity" to="0" duration="1s" running="{player.playing + 1}"/>
      <animation property="opacity" to="0" duration="1s" running="{player.plying}"/>
      <animation property="opacity" to="0" duration="1s" running="maybe"/>
      <animation property="opacity" duration="1s"/>
      <animation property="opacity" from="1" duration="1s"><keyframe at="0" value="0.5"/><keyframe at="2"/><label/></animation>
      <animation/>
    </image>
  </column>
  <animation property="opacity" to="0" duration="1s"/>
  <keyframe at="0.5" value="1"/>
</ui>
