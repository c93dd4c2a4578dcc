<ui width="320" height="240">
  <data>
    <value name="player.on" type="boolean" default="true"/>
    <list name="tracks">
      <field name="title" type="text"/>
      <field name="playing" type="boolean"/>
      <item title="So What" playing="true"/>
      <item title="Blue in Green" playing="false"/>
    </list>
  </data>
  <column padding="12" spacing="8">
    <toggle id="play" opacity="0.9">
      <state name="checked" tint="#ffd080">
        <animation property="opacity" from="0.4" to="1" duration="0.8s" repeat="infinite" direction="alternate"/>
      </state>
      <state name="hovered">
        <animation property="lift" to="8" duration="0.2s" easing="cubic-bezier(0.3, 1.8, 0.6, -0.8)"/>
        <animation property="lift" to="2" duration="0.1s" delay="0.05s"/>
      </state>
      <state name="disabled"><animation property="opacity" to="0.2" duration="10ms" repeat="1000000"/></state>
    </toggle>
    <repeat model="{tracks}">
      <button text="{item.title}" lift="2">
        <state name="pressed"><animation property="lift" to="0" duration="0.1s"/></state>
        <animation property="emission-strength" from="0" to="1.2" duration="1s" repeat="infinite"
                   running="{item.playing &amp;&amp; item.index &lt; 1}"/>
        <animation property="opacity" to="0.5" duration="1s" running="{!player.on}"/>
      </button>
    </repeat>
    <list-view model="{tracks}" width="200" height="80" row-height="40">
      <label text="{item.title}" opacity="1">
        <animation property="opacity" from="0.2" duration="0.5s" repeat="infinite" running="{item.playing}"/>
      </label>
    </list-view>
  </column>
</ui>
