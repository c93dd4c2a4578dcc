<?xml version="1.0" encoding="UTF-8"?>
<!-- The seed's figure 2.6 and section 4.2: a white diffuse teapot whose diffuse map is made by the sh9 method
     (convolution: exact cosine convolution; sh9: nine spherical harmonics; approx: the seed's 8x8 downsample). -->
<ui width="240" height="240" background="#1c1d20">
  <lighting source="default" diffuse="sh9"/>
  <model id="teapot" src="../../assets/models/teapot.obj" material="ceramic" width="240" height="240"/>
</ui>
