%YAML:1.0
---
# The engine_assembly cell's nominal projector: 1920 x 1080, fx = fy = 1400 px, 2.7 m above the
# table, tilted 0.05 rad towards the operator (+y) so that it lights the whole table top (centre
# (0, 0.40), 2.4 x 1.9 m), the buttons included. Replace it with what
# `cellguard calibrate projector` or the wizard writes for your projector.
image_width: 1920
image_height: 1080
camera_matrix: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 1400.0, 0.0, 960.0, 0.0, 1400.0, 540.0, 0.0, 0.0, 1.0 ]
distortion_coefficients: !!opencv-matrix
   rows: 1
   cols: 5
   dt: d
   data: [ 0.0, 0.0, 0.0, 0.0, 0.0 ]
