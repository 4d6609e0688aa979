# A calibration session in simulation: the robot holds a printed chessboard up to the ceiling
# camera at 30 poses (six under the projector, then a 4 x 3 grid over its reach, each place
# twice, tipped by 0.35 and 0.55 rad), each still for a second, so that the wizard can calibrate
# the depth camera's intrinsics from the IR (amplitude) images, the camera-to-robot pose from the
# robot's poses, and the projector from its pattern on the board. The camera and the projector
# as they really are differ from the cell's nominal ones by a few centimetres, a fraction of a
# degree and about a percent of focal length: the truth the calibration must recover
# (calibration: below; the simulator renders and lights the scene from it).
name: calibration
cell: ../../config/cells/engine_assembly.yaml
seed: 11
duration: 92                 # [s] 30 poses x 3 s, and the start
mode: open_loop

table:
  center: [0.0, 0.40]        # [m]
  size: [2.4, 1.9]           # [m]
  thickness: 0.05            # [m]
  floor_z: -0.75             # [m]

robot:
  start: [0.0, -1.5708, 1.5708, -1.5708, -1.5708, 0.0]
  trajectory:
    # First under the projector, tipped six ways: its pattern, shown in the middle of its image
    # until three placements calibrate it roughly, lands on the board's print.
    - {tool: [0.02, 0.35, 0.62], tool_yaw: 0.0, tool_tilt: [3.5416, 0.0], duration: 2.0, dwell: 1.0}
    - {tool: [0.02, 0.35, 0.66], tool_yaw: 0.1, tool_tilt: [2.7416, 0.0], duration: 2.0, dwell: 1.0}
    - {tool: [0.02, 0.35, 0.60], tool_yaw: -0.1, tool_tilt: [3.1416, 0.40], duration: 2.0, dwell: 1.0}
    - {tool: [0.02, 0.35, 0.70], tool_yaw: 0.05, tool_tilt: [3.1416, -0.40], duration: 2.0, dwell: 1.0}
    - {tool: [0.02, 0.35, 0.60], tool_yaw: 1.57, tool_tilt: [3.3916, 0.25], duration: 2.0, dwell: 1.0}
    - {tool: [0.02, 0.35, 0.74], tool_yaw: -1.57, tool_tilt: [2.8416, -0.30], duration: 2.0, dwell: 1.0}
    # Then over the camera's whole image (the projector's pattern follows the board).
    - {tool: [-0.45, 0.15, 0.71], tool_yaw: 1.21, tool_tilt: [3.2957, -0.53], duration: 2.0, dwell: 1.0}
    - {tool: [-0.45, 0.15, 0.79], tool_yaw: 1.20, tool_tilt: [3.4507, -0.16], duration: 2.0, dwell: 1.0}
    - {tool: [-0.15, 0.15, 0.56], tool_yaw: -0.17, tool_tilt: [3.6571, -0.19], duration: 2.0, dwell: 1.0}
    - {tool: [-0.15, 0.15, 0.71], tool_yaw: 2.00, tool_tilt: [3.4067, 0.23], duration: 2.0, dwell: 1.0}
    - {tool: [0.15, 0.15, 0.67], tool_yaw: -1.27, tool_tilt: [2.6123, -0.15], duration: 2.0, dwell: 1.0}
    - {tool: [0.15, 0.15, 0.69], tool_yaw: -2.43, tool_tilt: [3.2142, 0.34], duration: 2.0, dwell: 1.0}
    - {tool: [0.45, 0.15, 0.62], tool_yaw: 2.08, tool_tilt: [3.1958, -0.55], duration: 2.0, dwell: 1.0}
    - {tool: [0.45, 0.15, 0.59], tool_yaw: 1.49, tool_tilt: [3.3668, 0.27], duration: 2.0, dwell: 1.0}
    - {tool: [-0.45, 0.40, 0.70], tool_yaw: -1.87, tool_tilt: [3.6916, 0.01], duration: 2.0, dwell: 1.0}
    - {tool: [-0.45, 0.40, 0.77], tool_yaw: -1.45, tool_tilt: [3.2169, 0.34], duration: 2.0, dwell: 1.0}
    - {tool: [-0.15, 0.40, 0.80], tool_yaw: 1.86, tool_tilt: [3.0071, 0.53], duration: 2.0, dwell: 1.0}
    - {tool: [-0.15, 0.40, 0.79], tool_yaw: 0.20, tool_tilt: [2.9883, -0.31], duration: 2.0, dwell: 1.0}
    - {tool: [0.15, 0.40, 0.60], tool_yaw: 2.20, tool_tilt: [2.9412, -0.51], duration: 2.0, dwell: 1.0}
    - {tool: [0.15, 0.40, 0.79], tool_yaw: 1.97, tool_tilt: [3.0360, 0.33], duration: 2.0, dwell: 1.0}
    - {tool: [0.45, 0.40, 0.64], tool_yaw: -1.67, tool_tilt: [3.4768, 0.44], duration: 2.0, dwell: 1.0}
    - {tool: [0.45, 0.40, 0.57], tool_yaw: -0.99, tool_tilt: [2.8625, -0.21], duration: 2.0, dwell: 1.0}
    - {tool: [-0.45, 0.62, 0.55], tool_yaw: 0.89, tool_tilt: [2.8530, 0.47], duration: 2.0, dwell: 1.0}
    - {tool: [-0.45, 0.62, 0.63], tool_yaw: 1.59, tool_tilt: [2.7942, 0.04], duration: 2.0, dwell: 1.0}
    - {tool: [-0.15, 0.62, 0.63], tool_yaw: -0.09, tool_tilt: [2.9870, -0.53], duration: 2.0, dwell: 1.0}
    - {tool: [-0.15, 0.62, 0.56], tool_yaw: 2.38, tool_tilt: [3.4880, 0.05], duration: 2.0, dwell: 1.0}
    - {tool: [0.15, 0.62, 0.74], tool_yaw: 1.72, tool_tilt: [3.6881, 0.06], duration: 2.0, dwell: 1.0}
    - {tool: [0.15, 0.62, 0.75], tool_yaw: -0.67, tool_tilt: [2.8333, -0.17], duration: 2.0, dwell: 1.0}
    - {tool: [0.40, 0.55, 0.55], tool_yaw: -2.27, tool_tilt: [3.3729, 0.50], duration: 2.0, dwell: 1.0}
    - {tool: [0.40, 0.55, 0.79], tool_yaw: -1.52, tool_tilt: [3.1542, -0.35], duration: 2.0, dwell: 1.0}

calibration:
  board_cols: 7              # inner corners; 7 + 6 odd, so that the board's orientation is known
  board_rows: 6
  square: 0.065              # [m]: 14 px at 1.7 m from a Kinect V2
  margin: 0.03               # [m]
  mount: gripper
  # 7 cm beyond the tool tip (clear of the gripper), the print facing along the tool axis
  # (the board's z, into the plate, points back at the tool)
  board_in_tool: {xyz: [0.0, 0.0, 0.07], rpy: [3.141592653589793, 0, 0]}
  camera_position_offset: [0.023, -0.017, 0.012]     # [m] the true camera against the cell's
  camera_rotation_offset_deg: [0.6, -0.4, 0.8]       # [deg] about the camera's x, y, z axes
  fx_scale: 1.006
  fy_scale: 0.995
  cx_shift: 2.3              # [px]
  cy_shift: -1.6             # [px]
  # The projector as it really is: the cell's nominal one moved and rescaled.
  projector:
    nominal: ../../config/cells/engine_assembly_projector.yaml
    position_offset: [0.03, -0.02, 0.015]       # [m]
    rotation_offset_deg: [0.5, -0.7, 0.4]       # [deg] about its own x, y, z axes
    fx_scale: 1.01
    fy_scale: 1.008
    cx_shift: 6.0                               # [px]
    cy_shift: -5.0                              # [px]
    gain: 8000.0
