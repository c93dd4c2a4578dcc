<?xml version="1.0" encoding="UTF-8"?>
<!-- The seed's figures 2.5 and 2.8: a mirror teapot with a 32x16 reflection map. Smaller maps blur and
     band the reflection; the seed used this to find how far a map can be undersampled. -->
<ui width="240" height="240" background="#1c1d20">
  <lighting source="default" reflection-size="32" specular-levels="3"/>
  <model id="teapot" src="../../assets/models/teapot.obj" material="chrome" width="240" height="240"/>
</ui>
