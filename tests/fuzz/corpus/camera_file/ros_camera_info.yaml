image_width: 512
image_height: 424
camera_name: ir
camera_matrix:
  rows: 3
  cols: 3
  data: [366.9, 0, 243.0, 0, 364.8, 207.7, 0, 0, 1]
distortion_model: plumb_bob
distortion_coefficients:
  rows: 1
  cols: 5
  data: [0.0966, -0.271, 0, 0, 0.105]
rectification_matrix:
  rows: 3
  cols: 3
  data: [1, 0, 0, 0, 1, 0, 0, 0, 1]
projection_matrix:
  rows: 3
  cols: 4
  data: [366.9, 0, 243.0, 0, 0, 364.8, 207.7, 0, 0, 0, 1, 0]
