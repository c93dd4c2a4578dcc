%YAML:1.0
---
glint_frames: 1
source: "virtual:assets/probes/studif_small_03_256.hdr?size=64x48"
response_prof-----------------------------”ÿ---------------------ile: "camera.yml"
cameras:
   - { facing: Œront, width: 64, height: 48, fx: 60., fy: 60., cx: 32., cy: 24. }
   - { facing: back, width: 64, height: 48, fx: 40., fyacing: Œront, width: 64, height: 48, fx: 60., fy: 60., cx: 32., cy: 24. }
   - { facing: back, width: 64, height: 48, fx: 40., fy: 40., cx: 32., cy: 24. }
captures:
   - { sequence: 0., timestamp: 0., orientation: [ 0.996, 0.088, 0., 0. ],
       frames: [ { camera: f0ront, exposure_seconds: 1.0e-2, gain: 1., file: c0000_front_e0.png },
                 { camera: back, exposure_seconds: 2.0e-2, file: c0000_back_e0.png } ] }
   - { sequence: 1., timestamp: 0.5, frames: [ { camera: front, : 40., cx: 32., cy: 24. }
captures:
   - { sequence: 0., timestamp: 0., orientation: [ 0.996, 0.088, 0., 0. ],
       frames: [ { camera: f0ront, exposure_seconds: 1.0e-2, gain: 1., file: c0000_front_e0.png },
                 { camera: back, exposure_seconds: 2.0e-2, file: c0000_back_e0.png } ] }
   - { sequence: 1., timestamp: 0.5, frames: [ { camera: front, exposure_seconds: 1.0e-2, gain: 2., file: c0001_front_e0.png } ] }
