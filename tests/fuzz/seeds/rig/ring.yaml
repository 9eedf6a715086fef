%YAML:1.0
---
# gv 0.1.0
# gv-testgen ring: 2 cameras at radius 4 m, height 1.2 m, looking at (0,0,1)
units: m
up: [ 0., 0., 1. ]
floor: 0.
cameras:
   -
      name: cam00
      width: 8
      height: 6
      K: !!opencv-matrix
         rows: 3
         cols: 3
         dt: d
         data: [ 8.5780276820382344e+00, 0., 3.5000000000000000e+00, 0.,
             8.5780276820382344e+00, 2.5000000000000000e+00, 0., 0., 1. ]
      dist: !!opencv-matrix
         rows: 1
         cols: 5
         dt: d
         data: [ 0., 0., 0., 0., 0. ]
      R: !!opencv-matrix
         rows: 3
         cols: 3
         dt: d
         data: [ 0., 1., 0., 4.9937616943892219e-02, 0.,
             -9.9875233887784465e-01, -9.9875233887784465e-01, 0.,
             -4.9937616943892219e-02 ]
      t: !!opencv-matrix
         rows: 3
         cols: 1
         dt: d
         data: [ 0., 9.9875233887784476e-01, 4.0549344958440496e+00 ]
   -
      name: cam01
      width: 8
      height: 6
      K: !!opencv-matrix
         rows: 3
         cols: 3
         dt: d
         data: [ 8.5780276820382344e+00, 0., 3.5000000000000000e+00, 0.,
             8.5780276820382344e+00, 2.5000000000000000e+00, 0., 0., 1. ]
      dist: !!opencv-matrix
         rows: 1
         cols: 5
         dt: d
         data: [ 0., 0., 0., 0., 0. ]
      R: !!opencv-matrix
         rows: 3
         cols: 3
         dt: d
         data: [ -1.2246467991473532e-16, -1., 0.,
             -4.9937616943892219e-02, 6.1155942747384239e-18,
             -9.9875233887784465e-01, 9.9875233887784465e-01,
             -1.2231188549476850e-16, -4.9937616943892219e-02 ]
      t: !!opencv-matrix
         rows: 3
         cols: 1
         dt: d
         data: [ 0., 9.9875233887784476e-01, 4.0549344958440496e+00 ]
