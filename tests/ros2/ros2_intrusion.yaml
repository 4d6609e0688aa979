# The ROS 2 end-to-end test's recording (tests/ros2/ros2_monitor_test.cpp): the robot stands at
# rest; the monitor learns the empty cell, the operator restarts it with ENABLE+GO (both buttons
# touched together), steps to the front of the table and reaches towards the arm at 2.0 m/s: a
# live monitor goes HALT -> RUN -> HALT. Closed loop (the robot obeys the monitor).
name: ros2_intrusion
cell: ../../config/cells/engine_assembly.yaml
seed: 7
duration: 6.5                # [s]
mode: closed_loop

table:
  center: [0.0, 0.40]        # [m]
  size: [2.4, 1.9]           # [m] the top spans y in [-0.55, 1.35]: the buttons lie at y = 1.28
  thickness: 0.05            # [m]
  floor_z: -0.75             # [m]

objects:
  - {name: engine_block, shape: box, pose: {xyz: [0.35, 0.45, 0.10], rpy: [0, 0, 0]},
     size: [0.40, 0.25, 0.20], material: matte}

robot:
  start: [0.0, -1.5708, 1.5708, -1.5708, -1.5708, 0.0]
  trajectory:
    - {q: [0.0, -1.5708, 1.5708, -1.5708, -1.5708, 0.0], duration: 6.5}  # at rest throughout

person:
  start: [-0.86, 2.30]       # [m] out of view while the monitor learns
  yaw: -1.5708               # facing -y, towards the robot
  actions:
    - {type: walk, at: 1.2, to: [-0.86, 1.72], speed: 1.2}
    - {type: press, button: ENABLE, hand: right, with: GO}
    - {type: walk, to: [-0.86, 1.85], speed: 1.2}
    - {type: walk, to: [0.0, 1.85], speed: 1.4}
    - {type: walk, to: [0.0, 1.45], speed: 1.0}
    - {type: reach, hand: right, to: [0.05, 0.30, 0.30], speed: 2.0}
    - {type: hold, duration: 0.5}
    - {type: retract, hand: right, speed: 1.5}
