# The robot working alone, nobody in the cell: the false-halt test. It moves a motor frame back
# and forth between two fixtures for the whole run (run it for 10 minutes with --duration 600).
name: empty_cell
cell: ../../config/cells/engine_assembly.yaml
seed: 7
duration: 60                 # [s]; override with `cellguard simulate ... --duration 600`
mode: open_loop

table:
  center: [0.0, 0.40]        # [m]
  size: [2.4, 1.9]           # [m] the top spans y in [-0.55, 1.35]: the buttons lie at y = 1.28
  thickness: 0.05            # [m]
  floor_z: -0.75             # [m]

objects:
  - {name: engine_block, shape: box, pose: {xyz: [0.35, 0.45, 0.10], rpy: [0, 0, 0]},
     size: [0.40, 0.25, 0.20], material: matte}
  - {name: frame_fixture, shape: box, pose: {xyz: [-0.50, 0.10, 0.01], rpy: [0, 0, 0]},
     size: [0.46, 0.36, 0.02]}
  - {name: shaft_rest, shape: box, pose: {xyz: [-0.20, -0.40, 0.01], rpy: [0, 0, 0]},
     size: [0.62, 0.08, 0.02]}
  - {name: parts_tray, shape: box, pose: {xyz: [-0.35, 0.60, 0.02], rpy: [0, 0, 0]},
     size: [0.30, 0.20, 0.04], material: dark}
  - {name: column, shape: cylinder, pose: {xyz: [0.90, -0.40, 0.30], rpy: [0, 0, 0]},
     radius: 0.05, length: 0.60}

robot:
  start: [0.0, -1.5708, 1.5708, -1.5708, -1.5708, 0.0]
  objects:
    - {name: motor_frame, pose: {xyz: [-0.50, 0.10, 0.06], rpy: [0, 0, 0]}}
  repeat: true
  trajectory:
    - {q: [0.0, -1.5708, 1.5708, -1.5708, -1.5708, 0.0], duration: 2.5}  # at rest while the monitor learns
    - {tool: [-0.50, 0.10, 0.35], duration: 2.5}
    - {tool: [-0.50, 0.10, 0.10], duration: 1.5, attach: motor_frame, dwell: 0.5}
    - {tool: [-0.50, 0.10, 0.35], duration: 1.5}
    - {tool: [0.10, -0.45, 0.40], duration: 2.5}
    - {tool: [0.10, -0.45, 0.12], duration: 1.5, release: true, dwell: 0.5}
    - {tool: [0.10, -0.45, 0.40], duration: 1.5}
    - {tool: [0.10, -0.45, 0.12], duration: 1.5, attach: motor_frame, dwell: 0.5}
    - {tool: [0.10, -0.45, 0.40], duration: 1.5}
    - {tool: [-0.50, 0.10, 0.35], duration: 2.5}
    - {tool: [-0.50, 0.10, 0.10], duration: 1.5, release: true, dwell: 0.5}
