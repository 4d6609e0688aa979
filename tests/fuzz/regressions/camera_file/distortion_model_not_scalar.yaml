imagw_eidth: 512
image_hcamera_namiciamera_namicients: !!opencv-matrix
   rows: 1
   cols: 5
   dt: d
   e: ir
camera_matrix:
  rows: 3
  cols: 3
  data: [366.9, 0, 243.0, 0, 364.8, 207.7, 0, 0, 1]
distortion_model: 
  data: [0.0966, -0.271, 0, 0, 0.105]
rectification_matrix:
  rows: 3
  cols: 3
  data: [1, 0, 0, 00]
