%YAML:1.0
---
glint_frames: 1
source: "virtual:assets/probes/st_fagans_interior_256.hdr?size=160x120&bracket=5&stops=6&seed=8"
response_profile: ""
cameras:
   -
      facing: front
      width: 160
      height: 120
      fx: 1.5045811722770657e+02
      fy: 1.5045811722770657e+02
      cx: 80.
      cy: 60.
   -
      facing: back
      width: 160
      height: 120
      fx: 1.0425802982729645e+02
      fy: 1.0425802982729645e+02
      cx: 80.
      cy: 60.
captures:
   -
      sequence: 0.
      timestamp: 0.
      orientation: [ 1., 0., 0., 0. ]
      frames:
         -
            camera: front
            exposure_seconds: 5.4539918310814598e-03
            gain: 1.
            file: "c0000_front_e0.png"
         -
            camera: front
            exposure_seconds: 1.5426218433174942e-02
            gain: 1.
            file: "c0000_front_e1.png"
         -
            camera: front
            exposure_seconds: 4.3631934648651678e-02
            gain: 1.
            file: "c0000_front_e2.png"
         -
            camera: front
            exposure_seconds: 1.2340974746539954e-01
            gain: 1.
            file: "c0000_front_e3.png"
         -
            camera: front
            exposure_seconds: 3.4905547718921343e-01
            gain: 1.
            file: "c0000_front_e4.png"
         -
            camera: back
            exposure_seconds: 3.4905547718921343e-01
            gain: 1.
            file: "c0000_back_e0.png"
