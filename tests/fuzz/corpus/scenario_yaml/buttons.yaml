# Presses of every virtual button: GO, STOP, CONFIRM, ENABLE alone, ENABLE+GO, ENABLE+CONFIRM
# (two hands at once), and single-hand GO and CONFIRM that must not count as a restart or a
# confirmation. Each press holds the hand in the button's height band for longer than its
# debounce (0.3 s). The robot works at standby far from the buttons.
name: buttons
cell: ../../config/cells/engine_assembly.yaml
seed: 41
duration: 36                 # [s]
mode: closed_loop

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
  repeat: true
  trajectory:
    - {q: [0.0, -1.5708, 1.5708, -1.5708, -1.5708, 0.0], duration: 9.0}  # at rest while the monitor learns
    - {tool: [0.30, -0.35, 0.35], duration: 2.5, dwell: 0.5}
    - {tool: [-0.30, -0.35, 0.35], duration: 2.5, dwell: 0.5}

person:
  start: [-0.86, 2.20]
  yaw: -1.5708
  actions:
    - {type: walk, at: 1.5, to: [-0.86, 1.72], speed: 1.2}
    - {type: press, at: 2.0, button: GO, hand: left}
    - {type: press, at: 4.0, button: CONFIRM, hand: right}
    - {type: press, at: 6.0, button: ENABLE, hand: left}
    - {type: press, at: 8.0, button: ENABLE, hand: right, with: GO}
    - {type: press, at: 11.0, button: ENABLE, hand: right, with: CONFIRM}
    - {type: walk, at: 14.0, to: [0.95, 1.10], speed: 1.2}
    - {type: press, at: 17.0, button: STOP, hand: left, duration: 0.6}
    - {type: walk, at: 19.0, to: [-0.86, 1.72], speed: 1.2}
    # single-hand GO after STOP: must not restart the robot
    - {type: press, at: 23.0, button: GO, hand: left, duration: 1.0}
    # single-hand CONFIRM: must not confirm anything
    - {type: press, at: 26.0, button: CONFIRM, hand: right, duration: 1.0}
    # ENABLE+GO: the restart
    - {type: press, at: 29.0, button: ENABLE, hand: right, with: GO, duration: 0.8}
    - {type: leave, at: 32.0, to: [-0.86, 2.20], speed: 1.2}
