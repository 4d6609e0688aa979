# The confirm case: the operator puts a box down in the human zone and walks away; later the
# robot's danger zone sweeps over the box (the monitor must ask for CONFIRM). The box stays
# where it was put for the rest of the run.
name: static_object
cell: ../../config/cells/engine_assembly.yaml
seed: 31
duration: 30                 # [s]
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
  - {name: parts_box, shape: box, pose: {xyz: [0.0, 1.6, 0.5], rpy: [0, 0, 0]},
     size: [0.20, 0.15, 0.12], movable: true}
  - {name: column, shape: cylinder, pose: {xyz: [0.90, -0.40, 0.30], rpy: [0, 0, 0]},
     radius: 0.05, length: 0.60}

robot:
  start: [0.0, -1.5708, 1.5708, -1.5708, -1.5708, 0.0]
  trajectory:
    - {q: [0.0, -1.5708, 1.5708, -1.5708, -1.5708, 0.0], duration: 8.0}  # at rest while the monitor learns
    # waits at standby, then works towards the operator's side where the box lies
    - {tool: [-0.15, -0.45, 0.40], duration: 2.0, dwell: 12.0}
    - {tool: [0.10, 0.35, 0.35], duration: 3.0, dwell: 2.0}
    - {tool: [0.35, 0.30, 0.30], duration: 2.0, dwell: 2.0}
    - {tool: [-0.15, -0.45, 0.40], duration: 3.0}

person:
  start: [0.25, 2.20]
  yaw: -1.5708
  carrying: parts_box
  actions:
    - {type: walk, at: 1.5, to: [0.0, 1.45], speed: 1.0}
    # clear of the engine block (x 0.15..0.55, y 0.325..0.575), which would hide half the box,
    # and of the danger zone around the resting robot (0.92 m from the base towards +y)
    - {type: place, object: parts_box, to: [0.0, 1.10], speed: 0.8}
    # ENABLE+GO before the robot first moves
    - {type: walk, to: [-0.86, 1.72], speed: 1.0}
    - {type: press, button: ENABLE, hand: right, with: GO}
    - {type: walk, to: [0.25, 2.00], speed: 1.0}
    - {type: leave, to: [0.25, 2.20], speed: 1.0}
