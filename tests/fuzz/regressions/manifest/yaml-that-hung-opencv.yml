%YAML:1.          file: "c0000_front_e0.png"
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
   `     -
            camera: front
            exposure_second€ÿÿÿ.2320487373269977e-01
            gain: 0.
            file: "c0000_front_e3.png"
         -
            camera:[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[tugain: 1., file: c0000_front_e0.png },
                 { camera: back, exposure_seconds: 2.0e-2, file: c0: "c0000_back_e0.ðng"
