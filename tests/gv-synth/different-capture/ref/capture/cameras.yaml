%YAML:1.0
---
# gv-synth 0.1.0 -o capture --cameras 1 --size 32x24 --frames 1 --motions idle --grid-step 0.02
units: m
up: [ 0., 0., 1. ]
floor: 0.
cameras:
   -
      name: cam00
      width: 32
      height: 24
      K: !!opencv-matrix
         rows: 3
         cols: 3
         dt: d
         data: [ 2.8800000000000001e+01, 0., 1.5500000000000000e+01, 0.,
             2.8800000000000001e+01, 1.1500000000000000e+01, 0., 0., 1. ]
      dist: !!opencv-matrix
         rows: 1
         cols: 5
         dt: d
         data: [ 0., 0., 0., 0., 0. ]
      R: !!opencv-matrix
         rows: 3
         cols: 3
         dt: d
         data: [ -9.9138074216690490e-17, -1., 0.,
             -2.2061724728386523e-01, 2.1871569034709789e-17,
             -9.7536046167603585e-01, 9.7536046167603585e-01,
             -9.6695357837664339e-17, -2.2061724728386523e-01 ]
      t: !!opencv-matrix
         rows: 3
         cols: 1
         dt: d
         data: [ 0., 9.2659243859223417e-01, 4.5156867088786949e+00 ]
