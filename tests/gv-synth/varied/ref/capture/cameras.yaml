%YAML:1.0
---
# gv-synth 0.1.0 -o capture --cameras 2 --size 48x36 --motions walk --performance varied --grid-step 0.025
units: m
up: [ 0., 0., 1. ]
floor: 0.
cameras:
   -
      name: cam00
      width: 48
      height: 36
      K: !!opencv-matrix
         rows: 3
         cols: 3
         dt: d
         data: [ 4.3200000000000003e+01, 0., 2.3500000000000000e+01, 0.,
             4.3200000000000003e+01, 1.7500000000000000e+01, 0., 0., 1. ]
      dist: !!opencv-matrix
         rows: 1
         cols: 5
         dt: d
         data: [ 0., 0., 0., 0., 0. ]
      R: !!opencv-matrix
         rows: 3
         cols: 3
         dt: d
         data: [ -1., 7.5639949359101240e-17, 0., 2.0355053539921271e-17,
             2.6910453685373981e-01, -9.6311097400285828e-01,
             -7.2849665300770873e-17, -9.6311097400285828e-01,
             -2.6910453685373981e-01 ]
      t: !!opencv-matrix
         rows: 3
         cols: 1
         dt: d
         data: [ 0., 9.1495542530271534e-01, 3.7858759316318236e+00 ]
   -
      name: cam01
      width: 48
      height: 36
      K: !!opencv-matrix
         rows: 3
         cols: 3
         dt: d
         data: [ 4.3200000000000003e+01, 0., 2.3500000000000000e+01, 0.,
             4.3200000000000003e+01, 1.7500000000000000e+01, 0., 0., 1. ]
      dist: !!opencv-matrix
         rows: 1
         cols: 5
         dt: d
         data: [ 0., 0., 0., 0., 0. ]
      R: !!opencv-matrix
         rows: 3
         cols: 3
         dt: d
         data: [ 1., -2.2691984807730372e-16, 0.,
             -6.1065160619763820e-17, -2.6910453685373981e-01,
             -9.6311097400285828e-01, 2.1854899590231259e-16,
             9.6311097400285828e-01, -2.6910453685373981e-01 ]
      t: !!opencv-matrix
         rows: 3
         cols: 1
         dt: d
         data: [ -9.8607613152626476e-32, 9.1495542530271534e-01,
             3.7858759316318236e+00 ]
