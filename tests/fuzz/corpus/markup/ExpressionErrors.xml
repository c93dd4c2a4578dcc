<ui>
  <style selector="label" text="{player.volume}"/>
  <data>
    <value name="player.volume" type="number"/>
    <value name="track.title" type="text"/>
  </data>
  <column>
    <label text="{track.title - 1}"/>
    <label text="{player.volum} km/h"/>
    <label text="{clmp(player.volume, 0, 1)}"/>
    <label text="{player.volume:0.5}"/>
    <slider value="{player.volume * 2}"/>
    <button width="{player.volume}px" visible="{player.volume}"/>
    <label text="{player.volume ? 1 : 2} }"/>
    <label text="{'open}"/>
    <label opacity="{1e999}" color="{#12345}" visible="{a = 1}" enabled="{a &amp; b}"/>
    <label text="{player.volume ? 1 : 2}" opacity="{(player.volume}" visible="{player.volume &lt; 1 ?}"/>
  </column>
</ui>
