name: intrusions
cameras:
  - {name: ceiling, width: 512, height: 424, rate_hz: 30, depth_dir: depth, cloud_dir: clouds}
frame_count: 300
cell: cell.yaml
scenario: intrusions.yaml
seed: 3
duration: 10
mode: closed_loop
synthetic: true
detection_capability: 0.01
version: 0.1.0
