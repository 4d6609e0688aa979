camera_matrix:
  rows: 65536
  cols: 65536
  data: [1, 2, 3]
