# Hands and arms entering the danger zone from several sides, at hand speed (2.0 m/s) and
# walking speed (1.6 m/s), with the robot standing still (0-25.6 s) and moving (from 25.6 s), and
# one hand entering behind the arm, where the arm hides the table from the ceiling camera
# (t ≈ 20 s). After learning and after each intrusion's retreat the operator walks to the
# buttons and presses ENABLE+GO (both touched together, then released), so that a monitor that
# halted restarts the robot before the next intrusion begins: 7 intrusions, each one starting
# with the permit high, and a near miss (t ≈ 23 s).
# Open loop: the simulated robot never stops, so every intrusion shows in full. With a
# controller in the loop (`cellguard monitor --robot ur:...`) the controller holds its program
# while the permit is low, so its script runs later than written here (the arm stays in its
# dwell for every intrusion); every intrusion still starts while the program runs.
name: intrusions
cell: ../../config/cells/engine_assembly.yaml
seed: 21
duration: 45                 # [s]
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
  trajectory:
    - {q: [0.0, -1.5708, 1.5708, -1.5708, -1.5708, 0.0], duration: 1.6}  # at rest while the monitor learns
    # still until t = 25.6 s, then sweeping between two points over the table
    - {tool: [0.30, 0.0, 0.45], duration: 2.0, dwell: 22.0}
    - {tool: [0.30, 0.30, 0.35], duration: 2.5, dwell: 0.5}
    - {tool: [-0.30, 0.30, 0.35], duration: 3.0, dwell: 0.5}
    - {tool: [0.30, 0.0, 0.45], duration: 3.0, dwell: 0.5}
    - {tool: [0.30, 0.30, 0.35], duration: 2.5, dwell: 0.5}
    - {tool: [-0.30, 0.30, 0.35], duration: 3.0, dwell: 0.5}

person:
  start: [0.0, 2.20]
  yaw: -1.5708
  actions:
    # the start-up ENABLE+GO once the monitor has learnt the cell, from in front of the buttons
    - {type: walk, at: 1.5, to: [-0.86, 1.72], speed: 1.2}
    - {type: press, button: ENABLE, hand: right, with: GO}
    # 1: right hand from the operator's side towards the arm, 2.0 m/s (static robot)
    - {type: walk, to: [0.0, 1.45], speed: 1.2}
    - {type: reach, hand: right, to: [0.05, 0.30, 0.30], speed: 2.0}
    - {type: hold, duration: 0.5}
    - {type: retract, hand: right, speed: 1.5}
    - {type: walk, to: [-0.86, 1.72], speed: 1.2}
    - {type: press, button: ENABLE, hand: right, with: GO}
    # 2: left arm reaching in at walking speed, 1.6 m/s, from the +x side
    - {type: walk, to: [0.55, 1.45], speed: 1.4}
    - {type: reach, hand: left, to: [0.40, 0.15, 0.25], speed: 1.6}
    - {type: hold, duration: 0.5}
    - {type: retract, hand: left, speed: 1.5}
    - {type: walk, to: [-0.86, 1.72], speed: 1.4}
    - {type: press, button: ENABLE, hand: right, with: GO}
    # 3: from the -x side, 2.0 m/s
    - {type: walk, to: [-0.55, 1.45], speed: 1.0}
    - {type: reach, hand: right, to: [-0.25, 0.20, 0.20], speed: 2.0}
    - {type: hold, duration: 0.5}
    - {type: retract, hand: right, speed: 1.5}
    - {type: walk, to: [-0.86, 1.72], speed: 1.0}
    - {type: press, button: ENABLE, hand: right, with: GO}
    # 4: a hand under the raised arm, behind it as the camera sees it, 2.0 m/s
    - {type: walk, to: [0.30, 1.45], speed: 1.4}
    - {type: reach, hand: right, to: [0.30, 0.10, 0.06], speed: 2.0}
    - {type: hold, duration: 0.8}
    - {type: retract, hand: right, speed: 1.5}
    # 5: a near miss: a reach over the table that stays outside the danger zone
    - {type: reach, hand: right, to: [0.30, 1.20, 0.10], speed: 1.0}
    - {type: hold, duration: 0.8}
    - {type: retract, hand: right, speed: 1.0}
    - {type: walk, to: [-0.86, 1.72], speed: 1.4}
    - {type: press, button: ENABLE, hand: right, with: GO}
    # 6: the moving robot: both hands at 2.0 m/s into its path
    - {type: walk, to: [0.0, 1.45], speed: 1.2}
    - {type: reach, hand: both, to: [0.0, 0.40, 0.25], speed: 2.0}
    - {type: hold, duration: 0.5}
    - {type: retract, hand: both, speed: 1.5}
    - {type: walk, to: [-0.86, 1.72], speed: 1.2}
    - {type: press, button: ENABLE, hand: right, with: GO}
    # 7: walking in at 1.6 m/s along the table edge while the arm sweeps towards it
    - {type: walk, to: [0.90, 1.75], speed: 1.4}
    - {type: walk, to: [0.20, 1.10], speed: 1.6}
    - {type: hold, duration: 1.0}
    - {type: walk, to: [0.20, 1.85], speed: 1.0}
    - {type: walk, to: [-0.86, 1.72], speed: 1.4}
    - {type: press, button: ENABLE, hand: right, with: GO}
    # 8: left hand at 2.0 m/s from the +x side into the moving arm's way
    - {type: walk, to: [0.50, 1.45], speed: 1.4}
    - {type: reach, hand: left, to: [0.30, 0.35, 0.30], speed: 2.0}
    - {type: hold, duration: 0.5}
    - {type: retract, hand: left, speed: 1.5}
    - {type: walk, to: [-0.86, 1.72], speed: 1.4}
    - {type: press, button: ENABLE, hand: right, with: GO}
    - {type: leave, to: [-0.86, 2.30], speed: 1.5}
