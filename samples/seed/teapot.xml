<?xml version="1.0" encoding="UTF-8"?>
<!-- The seed's figure 5.6: the Utah teapot lit by the environment, a mirror and a diffuse one side by side.
     Snapped with the environment area-light (glint snap's env option), one conventional area light lights them
     instead. -->
<ui width="480" height="240" background="#1c1d20">
  <lighting source="default"/>
  <row width="fill" height="fill">
    <model id="mirror-teapot" src="../../assets/models/teapot.obj" material="chrome" width="240" height="240"/>
    <model id="diffuse-teapot" src="../../assets/models/teapot.obj" material="ceramic" width="240" height="240"/>
  </row>
</ui>
