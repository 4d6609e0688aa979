# The two-camera engine cell (config/cells/engine_assembly_2cam.yaml): the arm holds its tool
# raised over the table, and the operator reaches in under it, where the arm hides the table from
# the ceiling camera; the second camera, in the operator's corner, sees under the arm. Three
# reaches from the operator's side at hand speed (2.0 m/s), each held under the arm, then a
# retreat and ENABLE+GO at the buttons. The monitor fuses both cameras: it sees the hand under
# the arm (an intrusion seen, not only a change running into unseen cells), and halts on each
# reach. tests/run/multicam_scenario_test.cpp runs it with both cameras, with the ceiling camera
# alone, and without the person (no false halt).
name: behind_the_arm_2cam
cell: ../../config/cells/engine_assembly_2cam.yaml
seed: 23
duration: 18                 # [s]
mode: closed_loop

table:
  center: [0.0, 0.40]        # [m]
  size: [2.4, 1.9]           # [m] the top spans y in [-0.55, 1.35]: the buttons lie at y = 1.28
  thickness: 0.05            # [m]
  floor_z: -0.75             # [m]

objects:
  - {name: engine_block, shape: box, pose: {xyz: [0.60, 0.55, 0.10], rpy: [0, 0, 0]},
     size: [0.40, 0.25, 0.20], material: matte}
  - {name: parts_tray, shape: box, pose: {xyz: [0.60, 0.95, 0.02], rpy: [0, 0, 0]},
     size: [0.30, 0.20, 0.04], material: dark}

robot:
  start: [0.0, -1.5708, 1.5708, -1.5708, -1.5708, 0.0]
  trajectory:
    - {q: [0.0, -1.5708, 1.5708, -1.5708, -1.5708, 0.0], duration: 1.6}  # at rest while learning
    # to a raised pose toward the operator, held there: the gripper 0.50 m over (0.10, 0.50)
    - {tool: [0.10, 0.50, 0.50], duration: 3.0, dwell: 30.0, signal: raised}

person:
  start: [0.0, 2.20]
  yaw: -1.5708
  actions:
    # the start-up ENABLE+GO once the monitor has learnt the cell
    - {type: walk, at: 1.5, to: [-0.86, 1.72], speed: 1.2}
    - {type: press, button: ENABLE, hand: right, with: GO}
    # back out of the zone of the rising arm (it reaches y ≈ 1.4 m once the arm is up)
    - {type: walk, to: [-0.86, 2.20], speed: 1.2}
    - {type: wait, signal: raised}
    # 1: once the arm is up, the right hand under it, to the table
    - {type: walk, to: [0.10, 1.45], speed: 1.4}
    - {type: reach, hand: right, to: [0.10, 0.62, 0.06], speed: 2.0}
    - {type: hold, duration: 0.8}
    - {type: retract, hand: right, speed: 1.5}
    - {type: walk, to: [-0.86, 1.72], speed: 1.4}
    - {type: press, button: ENABLE, hand: right, with: GO}
    # 2: nearer the base, just over the table
    - {type: walk, to: [0.05, 1.45], speed: 1.4}
    - {type: reach, hand: right, to: [0.02, 0.58, 0.10], speed: 2.0}
    - {type: hold, duration: 0.8}
    - {type: retract, hand: right, speed: 1.5}
    - {type: walk, to: [-0.86, 1.72], speed: 1.4}
    - {type: press, button: ENABLE, hand: right, with: GO}
