# A calibration session in simulation for the second camera of the two-camera engine cell
# (config/cells/engine_assembly_2cam.yaml): the robot holds a printed chessboard up to
# kinect_second, high in the operator's corner, at 24 poses spread over its view of the table
# and 0.35-1.05 m above it, the print turned to face that camera and tipped from there by up to 0.35 rad,
# each still for a second. `cellguard calibrate wizard config/cells/engine_assembly_2cam.yaml
# --camera kinect_second --source sim:datasets/scenarios/calibration_2cam.yaml@max` calibrates its
# intrinsics from the IR images and its pose from the robot's. The camera 2.5-3 m away sees a
# larger board than the ceiling camera's session: 9 cm squares are 11-13 px there. The camera as it
# really is differs from the cell's nominal one by a few centimetres, a fraction of a degree and
# about a percent of focal length (calibration: below). No projector: the cell's projector is
# calibrated through the ceiling camera (datasets/scenarios/calibration.yaml).
name: calibration_2cam
cell: ../../config/cells/engine_assembly_2cam.yaml
seed: 13
duration: 78                 # [s] 24 poses x 3 s, back to the start (6 s)
mode: open_loop

table:
  center: [0.0, 0.40]        # [m]
  size: [2.4, 1.9]           # [m]
  thickness: 0.05            # [m]
  floor_z: -0.75             # [m]

robot:
  start: [0.0, -1.5708, 1.5708, -1.5708, -1.5708, 0.0]
  trajectory:
    # tool_tilt [a, b] near the print's normal towards the camera (a = pi - asin(n_y),
    # b = atan2(n_x, n_z) for the unit vector n from the print to the camera), then tipped.
    - {tool: [-0.65, 0.35, 0.35], tool_yaw: 0.00, tool_tilt: [2.8493, 0.9586], duration: 2.0, dwell: 1.0}
    - {tool: [-0.65, 0.35, 0.60], tool_yaw: 0.50, tool_tilt: [2.2256, 1.0369], duration: 2.0, dwell: 1.0}
    - {tool: [-0.35, 0.65, 0.35], tool_yaw: -1.00, tool_tilt: [2.8083, 1.1398], duration: 2.0, dwell: 1.0}
    - {tool: [-0.35, 0.05, 0.60], tool_yaw: 0.30, tool_tilt: [2.1828, 0.7222], duration: 2.0, dwell: 1.0}
    - {tool: [-0.35, 0.05, 0.85], tool_yaw: -0.30, tool_tilt: [2.5943, 0.8150], duration: 2.0, dwell: 1.0}
    - {tool: [-0.05, 0.65, 0.35], tool_yaw: -1.00, tool_tilt: [2.7655, 1.0571], duration: 2.0, dwell: 1.0}
    - {tool: [-0.05, 0.65, 0.60], tool_yaw: 0.30, tool_tilt: [2.2901, 0.6424], duration: 2.0, dwell: 1.0}
    - {tool: [-0.05, -0.25, 0.85], tool_yaw: -0.50, tool_tilt: [2.2485, 1.3412], duration: 2.0, dwell: 1.0}
    - {tool: [0.25, -0.25, 0.85], tool_yaw: -0.50, tool_tilt: [2.1853, 1.2461], duration: 2.0, dwell: 1.0}
    - {tool: [0.55, -0.25, 0.60], tool_yaw: 0.50, tool_tilt: [1.8759, 0.6683], duration: 2.0, dwell: 1.0}
    - {tool: [0.25, 0.65, 0.35], tool_yaw: -1.00, tool_tilt: [2.7208, 0.9571], duration: 2.0, dwell: 1.0}
    - {tool: [0.25, 0.65, 0.60], tool_yaw: 0.30, tool_tilt: [2.2360, 0.5429], duration: 2.0, dwell: 1.0}
    - {tool: [0.25, 0.65, 0.85], tool_yaw: -0.30, tool_tilt: [2.6307, 0.6461], duration: 2.0, dwell: 1.0}
    - {tool: [0.25, 0.35, 1.05], tool_yaw: 1.00, tool_tilt: [2.2874, 0.6431], duration: 2.0, dwell: 1.0}
    - {tool: [0.25, 0.35, 0.35], tool_yaw: 0.00, tool_tilt: [2.7142, 0.7071], duration: 2.0, dwell: 1.0}
    - {tool: [0.25, 0.35, 0.60], tool_yaw: 0.50, tool_tilt: [2.0682, 0.7929], duration: 2.0, dwell: 1.0}
    - {tool: [0.25, 0.35, 0.85], tool_yaw: -0.50, tool_tilt: [2.3224, 1.2461], duration: 2.0, dwell: 1.0}
    - {tool: [0.25, 0.05, 0.85], tool_yaw: -0.30, tool_tilt: [2.4680, 0.6461], duration: 2.0, dwell: 1.0}
    - {tool: [0.55, 0.65, 0.35], tool_yaw: -1.00, tool_tilt: [2.6765, 0.8365], duration: 2.0, dwell: 1.0}
    - {tool: [0.55, 0.65, 0.60], tool_yaw: 0.30, tool_tilt: [2.1807, 0.4183], duration: 2.0, dwell: 1.0}
    - {tool: [0.55, 0.35, 0.35], tool_yaw: 0.00, tool_tilt: [2.6688, 0.5865], duration: 2.0, dwell: 1.0}
    - {tool: [0.55, 0.35, 0.60], tool_yaw: 0.50, tool_tilt: [2.0124, 0.6683], duration: 2.0, dwell: 1.0}
    - {tool: [0.55, 0.35, 0.85], tool_yaw: -0.50, tool_tilt: [2.2541, 1.1213], duration: 2.0, dwell: 1.0}
    - {tool: [0.55, 0.05, 0.60], tool_yaw: 0.30, tool_tilt: [2.0183, 0.4183], duration: 2.0, dwell: 1.0}
    # Last, back to the start for the check frame: the arm folded up, the board under the tool
    # facing the table, so that the camera sees the arm rather than the board in front of it.
    - {q: [0.0, -1.5708, 1.5708, -1.5708, -1.5708, 0.0], duration: 5.0, dwell: 1.0}
calibration:
  camera: kinect_second      # the cell camera calibrated: its IR images, its truth
  board_cols: 6              # inner corners; 6 + 5 odd, so that the board's orientation is known
  board_rows: 5
  square: 0.09               # [m]: 11-13 px at 2.5-3 m from a Kinect V2
  margin: 0.03               # [m]
  mount: gripper
  board_in_tool: {xyz: [0.0, 0.0, 0.07], rpy: [3.141592653589793, 0, 0]}
  camera_position_offset: [-0.018, 0.021, -0.011]    # [m] the true camera against the cell's
  camera_rotation_offset_deg: [-0.5, 0.7, -0.6]      # [deg] about the camera's x, y, z axes
  fx_scale: 0.994
  fy_scale: 1.005
  cx_shift: -1.8             # [px]
  cy_shift: 2.1              # [px]
