<ui>
  <label text="Hi">Hello</label>
  <row>stray words</row>
  <slider>50</slider>
  <label font-weight="heavy" text-align="left" max-lines="-1" line-height="9"/>
  <column text-align="center" background="#12"/>
  <button background="#fff"/>
</ui>
