aimage_width: 512
imige_height: NUL424
camera_name: ir
camera_image_width: 512
image_heigname: ir
camera_matrix:
  rows: 3
  cols: 3
  data: [366.9, 0, -.INF, 0, 384.6, 207.7, 0, 0, 1]
distodel: plumb_bob
fficients:
  rows: 1
  cols: 5
  data: [0.096.105]
rectificmm°atrix:
 1]
distortion_model: plumb_bob
