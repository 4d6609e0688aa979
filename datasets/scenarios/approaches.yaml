# Eight approaches to the working arm from every side the operator can reach (the operator's
# front side and both table ends; behind the table is the robot's side): hands at 2.0 m/s from
# the front and from both ends, a hand coming down onto the arm from above, and walks at 1.6 m/s
# towards the table's +x front corner, straight at the front edge and along it. The arm sweeps over the table without pause; after each approach the operator steps
# back, walks to the buttons and restarts it with ENABLE+GO, so it is moving again when the next
# approach starts. Closed loop: the monitor's decisions, delayed by the cell's safety chain (camera
# latency, processing, link latency) and followed by the robot's stopping ramp, stop and resume
# the robot (docs/simulator.md, "The safety chain").
#
# Each approach starts at least 2.7 s after the restart before it: under the truth-based stand-in
# and under the monitor the robot is back at full speed by then.
name: approaches
cell: ../../config/cells/engine_assembly.yaml
seed: 61
duration: 62                 # [s]
mode: closed_loop

table:
  center: [0.0, 0.1]         # [m]
  size: [2.2, 1.3]           # [m] the top spans x in [-1.1, 1.1], y in [-0.55, 0.75]
  thickness: 0.05            # [m]
  floor_z: -0.75             # [m]

objects:
  - {name: frame_fixture, shape: box, pose: {xyz: [-0.50, 0.10, 0.01], rpy: [0, 0, 0]},
     size: [0.46, 0.36, 0.02]}
  - {name: column, shape: cylinder, pose: {xyz: [0.90, -0.40, 0.30], rpy: [0, 0, 0]},
     radius: 0.05, length: 0.60}

robot:
  start: [0.0, -1.5708, 1.5708, -1.5708, -1.5708, 0.0]
  repeat: true               # the loop runs without a pause
  trajectory:
    # +x front, the front edge's middle, -x, the middle again: the tool comes within 0.2 m of
    # the table's front edge; the danger zone never reaches the buttons at the -x front corner,
    # where the operator's hands must be out of it for a restart
    - {tool: [0.55, 0.45, 0.30], duration: 2.0}
    - {tool: [0.00, 0.55, 0.30], duration: 2.0}
    - {tool: [-0.30, 0.30, 0.30], duration: 2.0}
    - {tool: [0.00, 0.55, 0.30], duration: 2.0}

person:
  start: [-0.80, 2.20]       # [m] out of view while the monitor learns
  yaw: -1.5708               # facing -y, towards the robot, throughout
  # Between approaches the operator walks along y = 1.30, clear of the danger zone, and restarts
  # the robot from (-0.80, 1.00), in front of ENABLE and GO.
  actions:
    # the start-up ENABLE+GO
    - {type: walk, at: 1.5, to: [-0.80, 1.00], speed: 1.2}
    - {type: press, button: ENABLE, hand: right, with: GO}
    # 1: front, right hand at 2.0 m/s towards the arm's path
    - {type: walk, to: [-0.80, 1.30], speed: 1.2}
    - {type: walk, to: [0.10, 1.30], speed: 1.2}
    - {type: walk, to: [0.10, 1.15], speed: 1.0}
    - {type: reach, hand: right, to: [0.05, 0.35, 0.20], speed: 2.0}
    - {type: hold, duration: 0.3}
    - {type: retract, hand: right, speed: 1.5}
    - {type: walk, to: [-0.80, 1.00], speed: 1.2}
    - {type: press, button: ENABLE, hand: right, with: GO}
    # 2: front, both hands at 2.0 m/s
    - {type: walk, to: [-0.80, 1.30], speed: 1.2}
    - {type: walk, to: [0.30, 1.30], speed: 1.2}
    - {type: walk, to: [0.30, 1.15], speed: 1.0}
    - {type: reach, hand: both, to: [0.30, 0.40, 0.25], speed: 2.0}
    - {type: hold, duration: 0.3}
    - {type: retract, hand: both, speed: 1.5}
    - {type: walk, to: [-0.80, 1.00], speed: 1.2}
    - {type: press, button: ENABLE, hand: right, with: GO}
    # 3: the +x end of the table, right hand at 2.0 m/s
    - {type: walk, to: [-0.80, 1.30], speed: 1.4}
    - {type: walk, to: [1.25, 1.30], speed: 1.4}
    - {type: walk, to: [1.25, 0.30], speed: 1.4}
    - {type: reach, hand: right, to: [0.55, 0.25, 0.25], speed: 2.0}
    - {type: hold, duration: 0.3}
    - {type: retract, hand: right, speed: 1.5}
    - {type: walk, to: [1.25, 1.30], speed: 1.4}
    - {type: walk, to: [-0.80, 1.00], speed: 1.4}
    - {type: press, button: ENABLE, hand: right, with: GO}
    # 4: the -x end of the table, left hand at 2.0 m/s
    - {type: walk, to: [-0.80, 1.30], speed: 1.4}
    - {type: walk, to: [-1.30, 1.30], speed: 1.4}
    - {type: walk, to: [-1.30, 0.15], speed: 1.4}
    - {type: reach, hand: left, to: [-0.55, 0.15, 0.25], speed: 2.0}
    - {type: hold, duration: 0.3}
    - {type: retract, hand: left, speed: 1.5}
    - {type: walk, to: [-1.30, 1.30], speed: 1.4}
    - {type: walk, to: [-0.80, 1.00], speed: 1.4}
    - {type: press, button: ENABLE, hand: right, with: GO}
    # 5: a hand from above: raised outside the zone, then down onto the arm at 2.0 m/s
    - {type: walk, to: [-0.80, 1.30], speed: 1.2}
    - {type: walk, to: [0.00, 1.30], speed: 1.2}
    - {type: walk, to: [0.00, 1.15], speed: 1.0}
    - {type: reach, hand: right, to: [0.00, 0.95, 0.95], speed: 1.0}
    - {type: reach, hand: right, to: [0.00, 0.35, 0.55], speed: 2.0}
    - {type: hold, duration: 0.3}
    - {type: retract, hand: right, speed: 1.5}
    - {type: walk, to: [-0.80, 1.00], speed: 1.2}
    - {type: press, button: ENABLE, hand: right, with: GO}
    # 6: walking at 1.6 m/s towards the table's +x front corner while the arm works there (the
    # torso stops at the table's edge)
    - {type: walk, to: [-0.80, 1.30], speed: 1.4}
    - {type: walk, to: [1.60, 1.60], speed: 1.4}
    - {type: walk, at: 41.9, to: [0.95, 0.88], speed: 1.6}
    - {type: hold, duration: 1.0}
    - {type: walk, to: [1.40, 1.40], speed: 1.2}
    - {type: walk, to: [-0.80, 1.30], speed: 1.4}
    - {type: walk, to: [-0.80, 1.00], speed: 1.0}
    - {type: press, button: ENABLE, hand: right, with: GO}
    # 7: walking at 1.6 m/s straight at the front edge, towards the arm
    - {type: walk, to: [-0.80, 1.30], speed: 1.2}
    - {type: walk, to: [0.10, 1.70], speed: 1.4}
    - {type: walk, to: [0.10, 0.88], speed: 1.6}
    - {type: hold, duration: 0.5}
    - {type: walk, to: [0.10, 1.30], speed: 1.2}
    - {type: walk, to: [-0.80, 1.30], speed: 1.2}
    - {type: walk, to: [-0.80, 1.00], speed: 1.0}
    - {type: press, button: ENABLE, hand: right, with: GO}
    # 8: walking at 1.6 m/s along the front edge, from the -x front corner to the +x side
    - {type: walk, to: [-0.80, 1.30], speed: 1.2}
    - {type: walk, to: [-1.20, 0.90], speed: 1.0}
    - {type: walk, at: 54.9, to: [0.80, 0.90], speed: 1.6}
    - {type: hold, duration: 0.3}
    - {type: walk, to: [0.80, 1.30], speed: 1.2}
    - {type: walk, to: [-0.80, 1.30], speed: 1.4}
    - {type: walk, to: [-0.80, 1.00], speed: 1.0}
    - {type: press, button: ENABLE, hand: right, with: GO}
    - {type: leave, to: [-0.80, 2.20], speed: 1.5}
