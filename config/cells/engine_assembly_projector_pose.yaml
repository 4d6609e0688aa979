%YAML:1.0
---
# T_robot_projector [m] and the table homography robot (x, y) at z = 0 -> projector pixels of the
# nominal projector in engine_assembly_projector.yaml (computed from its pose, not measured).
T_robot_projector: !!opencv-matrix
   rows: 4
   cols: 4
   dt: d
   data: [ 1.0, 0.0, 0.0, 0.0, 0.0, -0.9987502603949663, 0.04997916927067803, 0.2648873873860453, 0.0, -0.04997916927067803, -0.9987502603949663, 2.7, 0.0, 0.0, 0.0, 1.0 ]
H_projector_table: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 521.728724734653, 17.880389655009058, 960.0, 0.0, -511.0189805033258, 748.4306798737069, 0.0, 0.018625405890634432, 1.0 ]
method: "nominal"
views: 0
rms_reprojection_px: 0
max_residual_mm: -1
max_residual_deg: -1
table_plane: !!opencv-matrix
   rows: 1
   cols: 4
   dt: d
   data: [ 0.0, 0.0, 1.0, 0.0 ]
