# The engine assembly cell (config/cells/engine_assembly.yaml) watched by two Kinect V2 cameras
# (issue #17): the ceiling camera of the reference cell and a second one that sees what the arm
# hides from it. Everything but `name` and `cameras` is a copy of engine_assembly.yaml and must
# stay one (tests/config/engine_cells_sync_test.cpp checks it on the parsed configs).
#
# The reference cell of Hietanen et al. (section 5): a UR5 mounted on a table it shares with an
# operator who assembles a diesel-engine rocker group, watched by a Kinect V2 on the ceiling.
#
# Frames: everything is in the robot base frame (UR's DH base frame: z up along the base axis,
# origin at the base's mounting face on the table). The operator works on the +y side.
# Units: metres, radians, seconds, pixels, kilograms. Every key is checked: an unknown key, a
# wrong type or an out-of-range value is an error that names this file and the key.
# `cellguard config config/cells/engine_assembly_2cam.yaml` prints it with every default filled in.
name: engine_assembly_2cam

robot:
  model: ur5                 # ur3, ur5, ur10, ur3e, ur5e, ur10e, ur16e
  # Capsule radii [m] around the links; 0 uses the model's published default (docs/geometry.md).
  base_radius: 0
  upper_arm_radius: 0
  forearm_radius: 0
  wrist_radius: 0
  gripper_length: 0.16       # [m] flange to fingertips (a two-finger parallel gripper)
  gripper_radius: 0.055      # [m]
  tool:                      # T_flange_tool: the tool centre point between the fingertips
    xyz: [0, 0, 0.15]        # [m]
    rpy: [0, 0, 0]           # [rad]
  max_joint_speed: 0         # [rad/s] 0 uses the model's limit (UR5: 3.14)
  # [m] The controller's safety planes (a restricted tool position: vertical planes around the
  # base, all corners within 0.72 m of the base axis) keep the tool flange within 0.72 m of the
  # base axis horizontally (the scenarios' program goes to 0.707 m); the arm alone could reach
  # 1.00 m. This only sizes the reachable zone the workspace grid must hold
  # (docs/separation.md); 0 would use the arm's full reach.
  max_reach: 0.72

cameras:
  - name: kinect_ceiling
    # Kinect V2 depth camera (512x424, ~70.6° x 60°). Replace with your unit's calibration,
    # inline or as `intrinsics_file: my_camera.yaml` (OpenCV FileStorage or ROS camera_info).
    intrinsics:
      width: 512             # [px]
      height: 424            # [px]
      fx: 365.0              # [px]
      fy: 365.0              # [px]
      cx: 256.0              # [px]
      cy: 212.0              # [px]
      distortion: [0.09, -0.27, 0.0, 0.0, 0.09]   # k1, k2, p1, p2, k3
    pose:                    # T_robot_camera: 2.5 m above the table, looking straight down
      xyz: [0.0, 0.1, 2.5]   # [m]
      rpy: [3.141592653589793, 0, 0]   # [rad] camera z (optical axis) points to robot -z
    min_range: 0.5           # [m] nearest valid depth
    max_range: 4.5           # [m] farthest valid depth
    rate_hz: 30              # [Hz]
  - name: kinect_second
    # Mounted high in the operator's corner of the cell, 1.6 m to the +x side of the base and
    # 0.85 m beyond the table's operator edge (y = 1.35), 2.0 m above the table (2.75 m above the
    # floor, over the operator's head), looking at (0, 0.3) on the table: it sees under and
    # behind the arm from the operator's side, where the ceiling camera looks straight down onto
    # the arm. It sits on the +x side, away from the buttons at x = -1.04 .. -0.68 where the
    # operator stands to restart the robot, so the operator is rarely between it and the table.
    # Chosen with `cellguard config CELL --coverage map.png --scenario
    # datasets/scenarios/engine_assembly.yaml` over 45 corner and edge mounts 1.6-2.5 m high:
    # lower, farther mounts see more under the arm but lose table corners (depth > 4.5 m) or
    # hang lower than a head. Table cells (2.4 x 1.9 m) shadowed by the robot at some pose of
    # that scenario: ceiling alone 38.4 %, this camera alone 29.8 %, fused 12.8 % (Z_d at rest:
    # 45.3 % -> 10.3 % fused); it sees 100 % of the table. What stays shadowed in the fused view
    # lies under the arm and its loads, which no camera above the table sees past. The fused
    # map also works while one camera is blind: each alone sees the whole table.
    intrinsics:              # the same Kinect V2 model as the ceiling camera
      width: 512             # [px]
      height: 424            # [px]
      fx: 365.0              # [px]
      fy: 365.0              # [px]
      cx: 256.0              # [px]
      cy: 212.0              # [px]
      distortion: [0.09, -0.27, 0.0, 0.0, 0.09]   # k1, k2, p1, p2, k3
    pose:                    # T_robot_camera
      xyz: [1.6, 2.2, 2.0]   # [m]
      rpy: [-2.248682, 0, 2.441700]   # [rad] optical axis at (0, 0.3, 0), image x level
    min_range: 0.5           # [m] nearest valid depth
    max_range: 4.5           # [m] farthest valid depth
    rate_hz: 30              # [Hz]

workspace:
  # The top-down raster I_S: 394 x 394 cells of 1 cm over x, y in [-1.97, 1.97]. It must hold the
  # robot's reachable zone, a disk around the base of radius
  #   reach + ω + Δω = (0.72 flange + 0.443 motor frame at its grasp) + 0.10 + 0.70 = 1.963 m
  # (`cellguard config` prints it; a grid that cannot hold it is refused). The table spans
  # x in [-1.1, 1.1]; the rest is the floor around it, where the operator stands.
  origin: [-1.97, -1.97]     # [m] (x, y) of the grid's min corner
  cell_size: 0.01            # [m]
  width: 394                 # [cells] along x
  height: 394                # [cells] along y
  table_height: 0.0          # [m] table surface z (the robot stands on the table)
  max_height: 2.0            # [m] above the table; points higher up are ignored

zones:
  mode: fixed                # fixed: anything in Z_d halts (speed_separation: docs/separation.md)
  robot_margin: 0.10         # [m] ω: robot zone Z_r around the robot body and its load
  # [m] Δω, sized from the `separation:` section below: ω + Δω = 0.80 m covers the required
  # S = 0.795 m (`cellguard config` prints every term). A smaller zone is refused.
  danger_margin: 0.70
  disk_segments: 32          # sides of the polygon drawn for each control-point disk
  change_threshold: 0.04     # [m] τ: a cell changed when |I_S − I| >= τ
  cluster_tolerance: 0.04    # [m] largest 3-D gap between neighbouring cells of one cluster
  # [cells] smaller change clusters are sensor noise. 12 cells (a disk of 39 mm) keep the
  # detection capability d = max(τ, min_change_width, that disk) at 40 mm, so C = 8 (d − 14 mm)
  # = 0.208 m; at 15 cells d would be 44 mm and ISO 13855 would ask C = 0.85 m.
  min_cluster_size: 12
  min_change_width: 0.03     # [m] a change must hold a square this wide (edge flicker is not)

# Virtual buttons projected on the table near the operator (paper, section 4.1). ENABLE must be
# held together with GO or CONFIRM; STOP acts alone and at once. A button must lie outside the
# danger zone of the poses the robot halts in, or pressing it halts the robot again: with
# ω + Δω = 0.80 m they sit on the operator's edge of the table, 1.4-1.7 m from the base.
buttons:
  - name: ENABLE
    kind: enable
    center: [-1.04, 1.28]    # [m]
    radius: 0.05             # [m]
    min_height: 0.01         # [m] a press is a hand between these heights above the table
    max_height: 0.20         # [m]
    debounce: 0.3            # [s] a press must be held this long
    min_coverage: 0.3        # share of the button's cells the hand must cover
    obstruction_time: 5.0    # [s] covered longer (a box left on it): obstructed, no command
  - name: GO
    kind: go
    center: [-0.86, 1.28]
  - name: CONFIRM
    kind: confirm
    center: [-0.68, 1.28]
  - name: STOP
    kind: stop
    center: [0.95, 0.62]

# Objects the robot handles: boxes held at a grasp pose relative to the tool centre point.
objects:
  - name: motor_frame
    size: [0.40, 0.30, 0.08]   # [m] box edges
    mass: 3.2                  # [kg]
    grasp:                     # T_tool_object: the frame hangs below the fingertips
      xyz: [0, 0, 0.04]
      rpy: [0, 0, 0]
  - name: rocker_shaft
    size: [0.56, 0.045, 0.045] # [m] a 4.3 kg steel shaft, held at its middle
    mass: 4.3
    grasp:
      xyz: [0, 0, 0.0]
      rpy: [0, 0, 0]

# The safety monitor (docs/monitor.md). Every key is optional; these are the defaults.
monitor:
  depth:
    # Time-of-flight pixels at a depth edge read between the two surfaces (flying pixels); one
    # lying this far from both the nearest and farthest depth within 2 px is dropped.
    mixed_pixel_gap: 0.02    # [m]; 0 keeps every pixel
  self_filter:
    # Points inside the robot body grown by base_padding + max_body_speed * max_joint_skew
    # (here 0.02 + 1.0 * 0.02 = 0.04 m) are the robot; the padding must not exceed robot_margin.
    base_padding: 0.02       # [m] depth noise and calibration error at the robot's surface
    max_body_speed: 1.0      # [m/s] fastest any robot point moves (the controller's safety limit)
  fail_safe:
    watchdog_periods: 2      # [frame periods] no frame for longer → HALT (2 / 30 Hz = 67 ms)
    frozen_frames: 3         # [frames] same content or timestamp repeated this often → HALT
    max_joint_skew: 0.02     # [s] joint reading this much older than the frame → HALT
    joint_period: 0.008      # [s] the controller's joint-state period (UR RTDE at 125 Hz)
    max_joint_gap: 3         # [periods] readings further apart are not interpolated: HALT
    invalid_share: 0.05      # share of Z_d cells without depth (not robot-hidden) that is "blind"
    invalid_frames: 3        # [frames] blind this many frames in a row → HALT
    camera_moved_share: 0.5  # share of the static scene changed at once: the camera moved
    camera_moved_frames: 3   # [frames] for this many frames in a row → FAULT (recalibrate)
  background:
    frames: 30               # [frames] of the empty cell, robot at rest, to learn I_S from
    min_valid_share: 0.5     # a cell seen in fewer of them is modelled as the table surface
  confirm:
    still_time: 2.0          # [s] a change must stay put this long before it may be confirmed
    still_tolerance: 0.02    # [m] height wobble that still counts as "put"
    release_settle: 1.0      # [s] a released object stays in Z_r so the model takes it
    max_object_height: 0.4   # [m] a still region reaching higher (an arm, a body) is never
                             # offered for CONFIRM

# What sizes the danger zone (docs/separation.md): S = K·T + C + S_s + v_r·T_r + Z with
# T = camera latency + frame period (1 / rate_hz) + processing + link latency + T_s.
# For this cell S = 1.6 × 0.294 + 0.208 + 0.06 + 0.25 × 0.144 + 0.02 = 0.795 m <= ω + Δω = 0.80 m.
# The figures below are REQUIREMENTS on the real cell, not measurements: the UR controller's
# safety configuration must enforce the tool speed, elbow speed and stopping limits stated here
# (UR's safety settings offer tool speed, elbow speed, stopping time and stopping distance
# limits; on the e-Series with a tolerance of 50 ms / 40 mm, included below), and a real camera
# with a measured latency replaces the assumed one. Without them the zone is too small.
separation:
  # [s] Kinect V2, exposure to arrival at the monitor. No measured figure is public (the
  # "20 ms minimum" is a vendor claim; users recall 50-100 ms): the conservative 0.1 s is used.
  camera_latency: 0.10
  processing: 0.003          # [s] the monitor's per-frame p99 budget (docs/benchmark.md)
  link_latency: 0.008        # [s] decision to controller: one RTDE cycle at 125 Hz
  # [s] stop command to standstill: the controller's stopping time limit (0.10 s) plus its
  # 50 ms tolerance. 0 would take UR's CB3 safeguard-stop figures (0.524 s), which need
  # Δω ≈ 1.3 m here.
  robot_stop_time: 0.15
  # [m] travel while stopping: the stopping distance limit (0.02 m) plus its 40 mm tolerance.
  robot_stop_distance: 0.06
  max_tool_speed: 0.25       # [m/s] tool AND elbow speed limit set in the safety configuration
  approach_speed: 1.6        # [m/s] lowest K; ISO 13855's rule picks 2.0 or 1.6 above it
  position_uncertainty: 0.02 # [m] calibration error of the zones (docs/calibration.md)
  # [m/s²] braking, for zones.mode speed_separation and the simulator. The simulated robot
  # stops in max(robot_stop_time, max_tool_speed / deceleration) = 0.25 s, longer than the
  # 0.15 s limit the zone is sized for: the closed-loop scenarios test the slower chain.
  deceleration: 1.0
