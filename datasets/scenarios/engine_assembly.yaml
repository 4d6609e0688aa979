# The paper's engine assembly task (Hietanen et al., section 5), as a script for one operator and
# the UR5: Task 1 the operator installs 8 rocker arms (H); Task 2 the robot installs the motor
# frame (R); Task 3 the operator inserts 4 frame screws (H); Task 4 the robot brings the rocker
# shaft and holds it while the operator positions it (R+H, both hands in the danger zone while
# the arm holds still); Task 5 the operator inserts the nuts (H). There are real intrusions: a
# walk-in at 1.6 m/s and a reach at 2.0 m/s over the engine as the robot lowers the frame onto it
# (t ≈ 43 s), the shaft positioning (Task 4, t ≈ 81 s) and a walk-in and reach across the
# robot's way back (t ≈ 92 s).
#
# The danger zone is sized from the cell's timing and stopping data (ω + Δω = 0.80 m around the
# robot's body, docs/separation.md), so the layout keeps the operator's work out of it: the
# engine block stands with its far end 1.07 m from the base, the robot sets parts down on its
# near end, the operator works on its far end from y ≈ 1.5 m and waits at y ≈ 1.95 m while the
# robot works at the engine, and the buttons lie on the operator's edge of the table.
#
# Each halt needs a manual restart (DESIGN.md rule 4): after every intrusion the operator steps
# back, walks to the buttons and presses ENABLE+GO with both hands, and the robot goes on where it
# stopped. The later `at` times assume the halts of the truth-based stand-in controller (the robot
# stopped from the first frame a person is in the danger zone until that restart): the robot then
# finishes its path at t ≈ 101 s (tests/app/scenarios_test.cpp).
name: engine_assembly
cell: ../../config/cells/engine_assembly.yaml
seed: 11
duration: 110                 # [s]
mode: closed_loop

table:
  center: [0.0, 0.40]        # [m]
  size: [2.4, 1.9]           # [m] the top spans y in [-0.55, 1.35]: the buttons lie at y = 1.28
  thickness: 0.05            # [m]
  floor_z: -0.75             # [m]

objects:
  # The engine block stands on the operator's side with its far end 1.07 m from the robot's base:
  # the robot sets parts down on its near end (the tool reaches 0.7 m), the operator works on its
  # far end, outside the danger zone of the robot at standby (ω + Δω = 0.8 m from its body).
  - {name: engine_block, shape: box, pose: {xyz: [0.30, 0.82, 0.10], rpy: [0, 0, 0]},
     size: [0.25, 0.50, 0.20], material: matte}
  - {name: frame_fixture, shape: box, pose: {xyz: [-0.50, 0.10, 0.01], rpy: [0, 0, 0]},
     size: [0.46, 0.36, 0.02]}
  - {name: shaft_rest, shape: box, pose: {xyz: [-0.20, -0.40, 0.01], rpy: [0, 0, 0]},
     size: [0.62, 0.08, 0.02]}
  - {name: parts_tray, shape: box, pose: {xyz: [-0.10, 1.15, 0.02], rpy: [0, 0, 0]},
     size: [0.30, 0.20, 0.04], material: dark}
  - {name: column, shape: cylinder, pose: {xyz: [0.90, -0.40, 0.30], rpy: [0, 0, 0]},
     radius: 0.05, length: 0.60}

robot:
  start: [0.0, -1.5708, 1.5708, -1.5708, -1.5708, 0.0]
  objects:
    - {name: motor_frame, pose: {xyz: [-0.50, 0.10, 0.06], rpy: [0, 0, 0]}}
    - {name: rocker_shaft, pose: {xyz: [-0.20, -0.40, 0.0425], rpy: [0, 0, 0]}, material: dark}
  trajectory:
    - {q: [0.0, -1.5708, 1.5708, -1.5708, -1.5708, 0.0], duration: 6.5}  # at rest while the monitor learns
    # standby behind the table while the operator installs the rocker arms (Task 1)
    - {tool: [-0.15, -0.45, 0.40], duration: 2.0, dwell: 26.0}
    # Task 2: the motor frame from its fixture onto the near end of the engine block
    - {tool: [-0.50, 0.10, 0.35], duration: 2.0}
    - {tool: [-0.50, 0.10, 0.10], duration: 1.5, attach: motor_frame, dwell: 0.5}
    - {tool: [-0.50, 0.10, 0.40], duration: 1.5}
    - {tool: [0.28, 0.60, 0.40], duration: 3.0}
    - {tool: [0.30, 0.64, 0.36], duration: 1.5, release: true, dwell: 0.5}
    - {tool: [0.28, 0.60, 0.40], duration: 1.0}
    - {tool: [-0.15, -0.45, 0.40], duration: 3.0, dwell: 18.0}
    # Task 4: the rocker shaft from its rest, held over the engine while the operator positions it
    - {tool: [-0.20, -0.40, 0.30], duration: 1.5}
    - {tool: [-0.20, -0.40, 0.065], duration: 1.5, attach: rocker_shaft, dwell: 0.5}
    - {tool: [-0.20, -0.40, 0.40], duration: 1.5}
    - {tool: [0.28, 0.60, 0.40], duration: 3.0}
    - {tool: [0.30, 0.64, 0.40], duration: 1.5, dwell: 3.0}
    - {tool: [0.30, 0.64, 0.40], duration: 0.5, release: true}
    - {tool: [0.28, 0.60, 0.40], duration: 1.0}
    - {tool: [0.10, -0.10, 0.50], duration: 2.0}
    - {tool: [-0.15, -0.45, 0.40], duration: 2.0}

person:
  start: [0.30, 2.20]          # [m] out of view, beyond the +y side
  yaw: -1.5708                 # facing -y, towards the robot
  actions:
    # out of view while the monitor learns, then ENABLE+GO before the robot first moves
    - {type: walk, at: 1.5, to: [-0.86, 1.72], speed: 1.2}
    - {type: press, button: ENABLE, hand: right, with: GO}
    - {type: walk, to: [0.30, 1.50], speed: 1.2}
    # Task 1: 8 rocker arms from the tray onto the far end of the engine block
    - {type: reach, at: 4.0, hand: right, to: [-0.10, 1.15, 0.08], speed: 1.0}
    - {type: hold, duration: 0.4}
    - {type: reach, hand: right, to: [0.20, 1.04, 0.24], speed: 0.8}
    - {type: hold, duration: 0.8}
    - {type: retract, hand: right, speed: 1.0}
    - {type: reach, at: 7.2, hand: right, to: [-0.10, 1.15, 0.08], speed: 1.0}
    - {type: hold, duration: 0.4}
    - {type: reach, hand: right, to: [0.23, 1.04, 0.24], speed: 0.8}
    - {type: hold, duration: 0.8}
    - {type: retract, hand: right, speed: 1.0}
    - {type: reach, at: 10.4, hand: right, to: [-0.10, 1.15, 0.08], speed: 1.0}
    - {type: hold, duration: 0.4}
    - {type: reach, hand: right, to: [0.26, 1.04, 0.24], speed: 0.8}
    - {type: hold, duration: 0.8}
    - {type: retract, hand: right, speed: 1.0}
    - {type: reach, at: 13.6, hand: right, to: [-0.10, 1.15, 0.08], speed: 1.0}
    - {type: hold, duration: 0.4}
    - {type: reach, hand: right, to: [0.29, 1.04, 0.24], speed: 0.8}
    - {type: hold, duration: 0.8}
    - {type: retract, hand: right, speed: 1.0}
    - {type: reach, at: 16.8, hand: right, to: [-0.10, 1.15, 0.08], speed: 1.0}
    - {type: hold, duration: 0.4}
    - {type: reach, hand: right, to: [0.32, 1.04, 0.24], speed: 0.8}
    - {type: hold, duration: 0.8}
    - {type: retract, hand: right, speed: 1.0}
    - {type: reach, at: 20.0, hand: right, to: [-0.10, 1.15, 0.08], speed: 1.0}
    - {type: hold, duration: 0.4}
    - {type: reach, hand: right, to: [0.35, 1.04, 0.24], speed: 0.8}
    - {type: hold, duration: 0.8}
    - {type: retract, hand: right, speed: 1.0}
    - {type: reach, at: 23.2, hand: right, to: [-0.10, 1.15, 0.08], speed: 1.0}
    - {type: hold, duration: 0.4}
    - {type: reach, hand: right, to: [0.38, 1.04, 0.24], speed: 0.8}
    - {type: hold, duration: 0.8}
    - {type: retract, hand: right, speed: 1.0}
    - {type: reach, at: 26.4, hand: right, to: [-0.10, 1.15, 0.08], speed: 1.0}
    - {type: hold, duration: 0.4}
    - {type: reach, hand: right, to: [0.41, 1.04, 0.24], speed: 0.8}
    - {type: hold, duration: 0.8}
    - {type: retract, hand: right, speed: 1.0}
    # the operator steps back, out of the danger zone of the robot at the engine ...
    - {type: walk, at: 27.0, to: [0.30, 1.95], speed: 1.0}
    # ... but walks in at 1.6 m/s and reaches over the engine at 2.0 m/s as the robot lowers
    # the frame onto it (intrusion 1) ...
    - {type: walk, at: 43.3, to: [0.30, 1.50], speed: 1.6}
    - {type: reach, hand: left, to: [0.32, 0.80, 0.35], speed: 2.0}
    - {type: hold, duration: 0.6}
    - {type: retract, hand: left, speed: 1.0}
    # ... and restarts the robot with both hands (ENABLE+GO), away from the danger zone
    - {type: walk, to: [0.30, 1.95], speed: 1.2}
    - {type: walk, to: [-0.86, 1.72], speed: 1.2}
    - {type: press, button: ENABLE, hand: right, with: GO}
    - {type: walk, to: [0.30, 1.95], speed: 1.2}
    # Task 3: 4 frame screws, once the robot has put the frame down and gone back to standby
    - {type: walk, at: 55.0, to: [0.30, 1.50], speed: 1.0}
    - {type: reach, hand: left, to: [0.20, 1.04, 0.30], speed: 0.8}
    - {type: hold, duration: 1.5}
    - {type: retract, hand: left, speed: 1.0}
    - {type: reach, hand: left, to: [0.40, 1.04, 0.30], speed: 0.8}
    - {type: hold, duration: 1.5}
    - {type: retract, hand: left, speed: 1.0}
    - {type: reach, hand: left, to: [0.40, 1.01, 0.30], speed: 0.8}
    - {type: hold, duration: 1.5}
    - {type: retract, hand: left, speed: 1.0}
    - {type: reach, hand: left, to: [0.20, 1.01, 0.30], speed: 0.8}
    - {type: hold, duration: 1.5}
    - {type: retract, hand: left, speed: 1.0}
    - {type: walk, to: [0.30, 1.95], speed: 1.0}
    # Task 4: both hands guide the shaft the arm holds still over the engine (the monitor halts
    # the arm: hands in Z_d), then ENABLE+GO so that it lets go and leaves
    - {type: walk, at: 80.6, to: [0.30, 1.50], speed: 1.0}
    - {type: reach, hand: both, to: [0.30, 0.70, 0.40], speed: 0.6}
    - {type: hold, duration: 3.0}
    - {type: retract, hand: both, speed: 1.0}
    - {type: walk, to: [0.30, 1.95], speed: 1.2}
    - {type: walk, to: [-0.86, 1.72], speed: 1.2}
    - {type: press, button: ENABLE, hand: right, with: GO}
    - {type: walk, to: [0.30, 1.95], speed: 1.2}
    # intrusion 2: walking in at 1.6 m/s and reaching across the robot's way back at 2.0 m/s,
    # then ENABLE+GO again
    - {type: walk, at: 91.6, to: [0.30, 1.50], speed: 1.6}
    - {type: reach, hand: right, to: [0.25, 0.55, 0.30], speed: 2.0}
    - {type: hold, duration: 0.5}
    - {type: retract, hand: right, speed: 1.0}
    - {type: walk, to: [0.30, 1.95], speed: 1.2}
    - {type: walk, to: [-0.86, 1.72], speed: 1.2}
    - {type: press, button: ENABLE, hand: right, with: GO}
    - {type: walk, to: [0.30, 1.95], speed: 1.2}
    # Task 5: the nuts, on the engine's far end, once the robot is back at standby
    - {type: walk, at: 100.6, to: [0.30, 1.50], speed: 1.2}
    - {type: reach, hand: right, to: [0.22, 1.04, 0.30], speed: 0.8}
    - {type: hold, duration: 0.8}
    - {type: retract, hand: right, speed: 1.0}
    - {type: reach, hand: left, to: [0.40, 1.04, 0.30], speed: 0.8}
    - {type: hold, duration: 0.8}
    - {type: retract, hand: left, speed: 1.0}
    - {type: reach, hand: right, to: [0.24, 1.02, 0.30], speed: 0.8}
    - {type: hold, duration: 0.8}
    - {type: retract, hand: right, speed: 1.0}
    - {type: reach, hand: left, to: [0.38, 1.02, 0.30], speed: 0.8}
    - {type: hold, duration: 0.8}
    - {type: retract, hand: left, speed: 1.0}
    - {type: leave, to: [0.30, 2.20], speed: 1.2}
