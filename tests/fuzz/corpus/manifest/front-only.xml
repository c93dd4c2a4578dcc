<?xml version="1.0"?>
<opencv_storage>
<glint_frames>1</glint_frames>
<cameras>
  <_><facing>front</facing><width>64</width><height>48</height><fx>60.</fx><fy>60.</fy><cx>32.</cx><cy>24.</cy></_></cameras>
<captures>
  <_><sequence>0.</sequence><timestamp>0.</timestamp><orientation>1. 0. 0. 0.</orientation>
    <frames>
      <_><camera>front</camera><exposure_seconds>1.0e-2</exposure_seconds><gain>1.</gain><file>c0000_front_e0.png</file></_></frames></_></captures>
</opencv_storage>
