%YAML:1.0
---
T_robot_camera: !!opencv-matrix
   rows: 4
   cols: 4
   dt: d
   data: [ 1., 0., 0., 0.1, 0., -1., 0., 0.4, 0., 0., -1., 2.5, 0., 0., 0., 1. ]
method: "eye_to_hand park + refinement"
views: 14
rms_reprojection_px: 0.31
max_residual_mm: 1.2
max_residual_deg: 0.15
