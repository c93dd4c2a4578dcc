<ui width="320" height="240">
  <column width="fill" background="#1b2330cc" corner-radius="14" padding="10" spacing="6">
    <label wrap="true" max-lines="2" line-height="1.3" text-align="center" font-weight="normal">
      A caption long enough to break onto a second line and be cut with an ellipsis after it
    </label>
    <label wrap="true" width="60">Donaudampfschifffahrtsgesellschaft</label>
    <label text-align="end">&#x05E9;&#x05DC;&#x05D5;&#x05DD; Glint &#x0633;&#x0644;&#x0627;&#x0645;</label>
    <row background="#ffffff20" wrap="true" spacing="4">
      <button font-weight="normal" text-align="start">OK</button>
      <button text="Cancel"><state name="hovered" font-weight="normal"/></button>
    </row>
    <label wrap="true" height="20" max-lines="0">one&#10;two&#10;three</label>
  </column>
</ui>
