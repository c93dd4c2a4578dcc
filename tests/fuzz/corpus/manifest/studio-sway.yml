%YAML:1.0
---
glint_frames: 1
source: "virtual:assets/probes/studio_small_03_256.hdr?size=160x120&path=sway&interval=0.5&seed=7"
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
      orientation: [ 9.96120155e-01, 8.80046487e-02, 0., 0. ]
      frames:
         -
            camera: front
            exposure_seconds: 4.2026027650335879e-01
            gain: 1.
            file: "c0000_front_e0.png"
         -
            camera: front
            exposure_seconds: 6.7241644240537406e+00
            gain: 1.
            file: "c0000_front_e1.png"
         -
            camera: back
            exposure_seconds: 6.7241644240537406e+00
            gain: 1.
            file: "c0000_back_e0.png"
   -
      sequence: 1.
      timestamp: 5.0000000000000000e-01
      orientation: [ 9.90418017e-01, 1.02248169e-01, 9.21311751e-02,
          1.13789113e-02 ]
      frames:
         -
            camera: front
            exposure_seconds: 4.2026027650335879e-01
            gain: 1.
            file: "c0001_front_e0.png"
         -
            camera: front
            exposure_seconds: 6.7241644240537406e+00
            gain: 1.
            file: "c0001_front_e1.png"
         -
            camera: back
            exposure_seconds: 6.7241644240537406e+00
            gain: 1.
            file: "c0001_back_e0.png"
   -
      sequence: 2.
      timestamp: 1.
      orientation: [ 9.80082393e-01, 1.08591460e-01, 1.65575862e-01,
          1.51979309e-02 ]
      frames:
         -
            camera: front
            exposure_seconds: 4.2026027650335879e-01
            gain: 1.
            file: "c0002_front_e0.png"
         -
            camera: front
            exposure_seconds: 6.7241644240537406e+00
            gain: 1.
            file: "c0002_front_e1.png"
         -
            camera: back
            exposure_seconds: 6.7241644240537406e+00
            gain: 1.
            file: "c0002_back_e0.png"
