<ui width="400" height="240">
  <data>
    <value name="form.user" type="text" default="ada"/>
    <value name="form.password" type="text"/>
  </data>
  <column padding="12" spacing="8" width="fill">
    <text-field id="user" width="fill" text="{form.user}" placeholder="hi &#x5E9;&#x5DC;&#x5D5;&#x5DD; &#x1F469;&#x200D;&#x1F469;&#x200D;&#x1F467; e&#x301;&#x8;&#x6;&#x2A;&#x45;&#x33;&#x2F;&#x5B;" max-length="6" on-change="h" on-submit="h"/>
    <text-field id="password" width="80" text="{form.password}" password="true" placeholder="&#x1F1EE;&#x1F1F1;&#x633;&#x644;&#x627;&#x645;&#x2;&#x3;&#x4;&#x5;&#xD;&#x1C;" on-submit="h"/>
    <text-field id="motto" width="60" text="read only, long enough to scroll" read-only="true" placeholder="&#x6;&#x4A;&#x4B;&#x31;"/>
    <button id="go" text="Go" enabled="{form.user != '' &amp;&amp; form.password != ''}" on-click="h"/>
  </column>
</ui>
