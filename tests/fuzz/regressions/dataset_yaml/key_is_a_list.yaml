name: fuzz
cameras:
  - {name: cam, width: 4, height: 3}
? [frame_count]
: 3
