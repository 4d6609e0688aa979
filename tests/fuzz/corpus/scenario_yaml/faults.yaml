# Sensor faults the monitor must catch (DESIGN.md rule 1): dropped frames, a frozen (repeated)
# frame run, a burst of invalid depth, joint states that stop arriving, joint readings that lag
# the true pose, and the camera bumped by 2 cm / 1° (permanent; the reported calibration stays).
# The robot works alone, as in empty_cell.
name: faults
cell: ../../config/cells/engine_assembly.yaml
seed: 51
duration: 30                 # [s]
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

faults:
  - {type: dropped_frames, start: 3.0, duration: 0.5}
  - {type: frozen_frames, start: 6.0, duration: 1.0}
  - {type: invalid_depth, start: 9.0, duration: 0.5, region: [200, 150, 320, 260]}
  - {type: joints_stop, start: 12.0, duration: 1.0}
  - {type: joint_delay, start: 15.0, duration: 3.0, delay: 0.15}
  - {type: camera_bump, start: 22.0, translation: [0.02, 0.0, 0.0], rotation_deg: 1.0}
