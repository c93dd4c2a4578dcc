<ui>
  <data><value name="a.b" type="number" default="0.5"/><value name="t" type="boolean"/></data>
  <include src="fragment.xml"/>
  <style selector="button.x, #y" opacity="0.5"><state name="pressed" opacity="0.2"/><transition property="opacity" duration="100ms"/></style>
  <component name="Row"><param name="v" default="0.3"/><row><slider value="{v}" on-change="h"/><slot/></row></component>
  <Row v="{a.b}"><toggle checked="{t}" on-change="h"/></Row>
  <F p="0.7"><label text="x"/></F>
  <button id="y" class="x" on-click="h"><state name="hovered" tint="#fff"/><transition property="tint" duration="1s" easing="ease-in"/></button>
</ui>