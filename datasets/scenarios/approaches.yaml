# Eight approaches to the working arm from every side the operator can reach (the operator's
# front side and both table ends; behind the table is the robot's side): hands at 2.0 m/s from
# the front and from beside both ends, a hand coming down onto the arm from above, and walks at
# 1.6 m/s from beyond the table's +x front corner, straight at the front edge and along it. The
# arm sweeps over the front half of the table without pause; after each approach the operator steps back,
# walks to the buttons and restarts it with ENABLE+GO (both touched together, then released), so
# it is moving again when the next approach starts. Closed loop: the monitor's decisions, delayed
# by the cell's safety chain (camera latency, processing, link latency) and followed by the
# robot's stopping ramp, stop and resume the robot (docs/simulator.md, "The safety chain").
#
# The cell's danger zone reaches ω + Δω = 0.80 m beyond the robot's body (docs/separation.md):
# with the arm at the front of its sweep it covers the table up to y ≈ 1.54 m, past the front
# edge (y = 1.35 m). The operator waits and walks between approaches at y = 1.85 m, outside the
# zone of every pose of the sweep, and starts each approach from y = 1.72-1.80 m or from beside a
# table end (x = ±1.50 m, y = 0.05 m). A hand raised 1.0 m over the table at y ≈ 1.6 m is outside
# the camera's view (docs/simulator.md, "Approaches to the moving arm").
name: approaches
cell: ../../config/cells/engine_assembly.yaml
seed: 61
duration: 56                 # [s]
mode: closed_loop

table:
  center: [0.0, 0.40]        # [m]
  size: [2.4, 1.9]           # [m] the top spans x in [-1.2, 1.2], y in [-0.55, 1.35]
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
    # -x front, the front edge's middle, +x front, the middle again: the tool comes to 0.68 m
    # from the base (the cell's safety planes allow 0.72 m) and within 0.67 m of the table's front
    # edge; the segments are timed so that no point of the robot moves faster than 0.25 m/s, the
    # cell's tool and elbow limit (0.234 m/s measured). The danger zone never reaches the buttons
    # at the -x front corner, where the operator's hands must be out of it for a restart.
    - {tool: [-0.25, 0.48, 0.30], duration: 4.0}
    - {tool: [0.00, 0.68, 0.30], duration: 2.4}
    - {tool: [0.45, 0.52, 0.30], duration: 2.8}
    - {tool: [0.00, 0.68, 0.30], duration: 2.8}

person:
  start: [-0.86, 2.30]       # [m] out of view while the monitor learns
  yaw: -1.5708               # facing -y, towards the robot, throughout
  actions:
    # the start-up ENABLE+GO, from in front of ENABLE and GO
    - {type: walk, at: 1.5, to: [-0.86, 1.72], speed: 1.2}
    - {type: press, button: ENABLE, hand: right, with: GO}
    # 1: front, right hand at 2.0 m/s towards the arm
    - {type: walk, to: [-0.86, 1.85], speed: 1.2}
    - {type: walk, to: [0.10, 1.85], speed: 1.4}
    - {type: walk, to: [0.10, 1.72], speed: 1.0}
    - {type: reach, hand: right, to: [0.05, 0.66, 0.25], speed: 2.0}
    - {type: hold, duration: 0.3}
    - {type: retract, hand: right, speed: 1.5}
    - {type: walk, to: [0.10, 1.85], speed: 1.2}
    - {type: walk, to: [-0.86, 1.85], speed: 1.4}
    - {type: walk, to: [-0.86, 1.72], speed: 1.0}
    - {type: press, button: ENABLE, hand: right, with: GO}
    # 2: front, both hands at 2.0 m/s
    - {type: walk, to: [-0.86, 1.85], speed: 1.2}
    - {type: walk, to: [0.30, 1.85], speed: 1.4}
    - {type: walk, to: [0.30, 1.72], speed: 1.0}
    - {type: reach, hand: both, to: [0.25, 0.60, 0.25], speed: 2.0}
    - {type: hold, duration: 0.3}
    - {type: retract, hand: both, speed: 1.5}
    - {type: walk, to: [0.30, 1.85], speed: 1.2}
    - {type: walk, to: [-0.86, 1.85], speed: 1.4}
    - {type: walk, to: [-0.86, 1.72], speed: 1.0}
    - {type: press, button: ENABLE, hand: right, with: GO}
    # 3: beside the +x end of the table, right hand at 2.0 m/s (down x = 1.65, outside the zone)
    - {type: walk, to: [-0.86, 1.85], speed: 1.2}
    - {type: walk, to: [1.65, 1.85], speed: 1.4}
    - {type: walk, to: [1.65, 0.05], speed: 1.4}
    - {type: walk, to: [1.50, 0.05], speed: 1.0}
    - {type: reach, hand: right, to: [0.50, 0.35, 0.25], speed: 2.0}
    - {type: hold, duration: 0.3}
    - {type: retract, hand: right, speed: 1.5}
    - {type: walk, to: [1.65, 0.05], speed: 1.0}
    - {type: walk, to: [1.65, 1.85], speed: 1.4}
    - {type: walk, to: [-0.86, 1.85], speed: 1.4}
    - {type: walk, to: [-0.86, 1.72], speed: 1.0}
    - {type: press, button: ENABLE, hand: right, with: GO}
    # 4: beside the -x end of the table, left hand at 2.0 m/s
    - {type: walk, to: [-0.86, 1.85], speed: 1.2}
    - {type: walk, to: [-1.65, 1.85], speed: 1.4}
    - {type: walk, to: [-1.65, 0.05], speed: 1.4}
    - {type: walk, to: [-1.50, 0.05], speed: 1.0}
    - {type: reach, hand: left, to: [-0.40, 0.35, 0.25], speed: 2.0}
    - {type: hold, duration: 0.3}
    - {type: retract, hand: left, speed: 1.5}
    - {type: walk, to: [-1.65, 0.05], speed: 1.0}
    - {type: walk, to: [-1.65, 1.85], speed: 1.4}
    - {type: walk, to: [-0.86, 1.85], speed: 1.4}
    - {type: walk, to: [-0.86, 1.72], speed: 1.0}
    - {type: press, button: ENABLE, hand: right, with: GO}
    # 5: a hand from above: raised outside the zone, then down onto the arm at 2.0 m/s
    - {type: walk, to: [-0.86, 1.85], speed: 1.2}
    - {type: walk, to: [0.00, 1.85], speed: 1.4}
    - {type: walk, to: [0.00, 1.80], speed: 1.0}
    - {type: reach, hand: right, to: [0.00, 1.62, 1.00], speed: 1.0}
    - {type: reach, hand: right, to: [0.00, 0.68, 0.50], speed: 2.0}
    - {type: hold, duration: 0.3}
    - {type: retract, hand: right, speed: 1.5}
    - {type: walk, to: [0.00, 1.85], speed: 1.2}
    - {type: walk, to: [-0.86, 1.85], speed: 1.4}
    - {type: walk, to: [-0.86, 1.72], speed: 1.0}
    - {type: press, button: ENABLE, hand: right, with: GO}
    # 6: walking at 1.6 m/s from beyond the table's +x front corner to its front edge (the torso
    # stops at the edge)
    - {type: walk, to: [-0.86, 1.85], speed: 1.2}
    - {type: walk, to: [1.50, 2.10], speed: 1.4}
    - {type: walk, to: [0.30, 1.48], speed: 1.6}
    - {type: hold, duration: 1.0}
    - {type: walk, to: [0.30, 1.85], speed: 1.2}
    - {type: walk, to: [-0.86, 1.85], speed: 1.4}
    - {type: walk, to: [-0.86, 1.72], speed: 1.0}
    - {type: press, button: ENABLE, hand: right, with: GO}
    # 7: walking at 1.6 m/s straight at the front edge, towards the arm
    - {type: walk, to: [-0.86, 1.85], speed: 1.2}
    - {type: walk, to: [0.00, 2.30], speed: 1.4}
    - {type: walk, to: [0.00, 1.48], speed: 1.6}
    - {type: hold, duration: 0.5}
    - {type: walk, to: [0.00, 1.85], speed: 1.2}
    - {type: walk, to: [-0.86, 1.85], speed: 1.4}
    - {type: walk, to: [-0.86, 1.72], speed: 1.0}
    - {type: press, button: ENABLE, hand: right, with: GO}
    # 8: walking at 1.6 m/s along the front edge, from the -x front corner to the +x side
    - {type: walk, to: [-0.86, 1.85], speed: 1.2}
    - {type: walk, to: [-1.45, 1.48], speed: 1.0}
    - {type: walk, to: [0.80, 1.48], speed: 1.6}
    - {type: hold, duration: 0.3}
    - {type: walk, to: [0.80, 1.85], speed: 1.2}
    - {type: walk, to: [-0.86, 1.85], speed: 1.4}
    - {type: walk, to: [-0.86, 1.72], speed: 1.0}
    - {type: press, button: ENABLE, hand: right, with: GO}
    - {type: leave, to: [-0.86, 2.30], speed: 1.5}
