%YAML:1.0
---
cameraMatrix: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 366.95, 0., 242.99, 0., 364.79, 207.70, 0., 0., 1. ]
distortionCoefficients: !!opencv-matrix
   rows: 1
   cols: 5
   dt: d
   data: [ 9.6e-02, -2.7e-01, 0., 0., 1.05e-01 ]
