# A Kinect (640x480, fx = fy = 525) looking obliquely down at a table, as in the mOSD tabletop
# clouds (../shared/data/mosd_tabletop/test*.pcd) and, with cx/cy overridden, PCL's grabber
# sequence (../shared/data/pcl_grabber_sequence/tiff/*_depth.tiff; see docs/processing.md).
#
# Frames: the robot base frame has z up along the table normal and its origin on the table top.
# The camera pose below was fitted to the table points (labels 1-9) of mosd test0.pcd: the table
# plane in the camera frame is n = (-0.0485, -0.7259, -0.6860), d = 0.5868 m, so the camera is
# 0.587 m above the table; robot x is the viewing direction projected onto the table, and the
# centre of the viewed table lands at (1.6, 0.0). The UR5 stands at the origin, out of view:
# the camera sees the table for x in [1.29, 2.2] m, y in [-0.59, 0.40] m, and the robot at rest
# (upright, about 0.2 m around its base) keeps its sized zones (ω + Δω = 0.84 m, below) within
# about 1.05 m of its base, out of view.
name: tabletop_kinect

robot:
  model: ur5
  base_radius: 0
  upper_arm_radius: 0
  forearm_radius: 0
  wrist_radius: 0
  gripper_length: 0.16       # [m]
  gripper_radius: 0.055      # [m]
  tool:
    xyz: [0, 0, 0.15]        # [m]
    rpy: [0, 0, 0]           # [rad]
  max_joint_speed: 0         # [rad/s] 0 uses the model's limit
  # [m] safety planes keep the tool flange within 0.5 m of the base axis (the robot works
  # beside the viewed table, not over it); sizes the reachable zone the grid must hold.
  max_reach: 0.5

cameras:
  - name: kinect
    intrinsics:
      width: 640             # [px]
      height: 480            # [px]
      fx: 525.0              # [px]
      fy: 525.0              # [px]
      cx: 319.5              # [px] mOSD; the grabber sequence has 320 (override with --set)
      cy: 239.5              # [px] mOSD; the grabber sequence has 240
      distortion: [0.0, 0.0, 0.0, 0.0, 0.0]
    pose:                    # T_robot_camera, fitted to mosd test0.pcd's table plane
      xyz: [1.066061, -0.0160774, 0.586774]   # [m]
      rpy: [-2.32793, 0.0485603, -1.61664]    # [rad]
    min_range: 0.4           # [m]
    max_range: 4.5           # [m]
    rate_hz: 30              # [Hz] frames of a folder without frames.csv are 1 / rate_hz apart

workspace:
  # 401 x 312 cells of 1 cm over x in [-1.56, 2.45], y in [-1.56, 1.56]: the viewed table and
  # the robot's reachable zone, a disk of reach + ω + Δω = (0.5 + 0.215 gripper) + 0.84 = 1.555 m
  # around the base that the grid must hold (the part out of view is modelled as table).
  origin: [-1.56, -1.56]     # [m]
  cell_size: 0.01            # [m]
  width: 401                 # [cells]
  height: 312                # [cells]
  table_height: 0.0          # [m]
  max_height: 1.0            # [m]

zones:
  mode: fixed
  robot_margin: 0.10         # [m] ω
  danger_margin: 0.74        # [m] Δω: ω + Δω = 0.84 m >= S = 0.832 m (separation below)
  disk_segments: 32
  change_threshold: 0.04     # [m] τ
  cluster_tolerance: 0.04    # [m]
  min_cluster_size: 12       # [cells] keeps d = 40 mm, C = 0.208 m (docs/separation.md)

buttons: []

objects: []

monitor:
  fail_safe:
    # A folder of a few unrelated views (mosd) changes much of the scene at once; FAULT would
    # end the run, so only a whole-scene change counts as a moved camera here.
    camera_moved_share: 1.0
  background:
    frames: 1                # [frames] the first cloud of the folder is the background
    min_valid_share: 0.5

# What sizes the danger zone (docs/separation.md). Requirements on a real robot beside this
# table, not measurements: its controller must enforce the tool/elbow speed and stopping limits.
separation:
  # [s] Kinect (first generation): no measured exposure-to-host latency is public; a vendor
  # comparison claims 102 ms. Rounded up to a conservative 0.12 s.
  camera_latency: 0.12
  processing: 0.003          # [s] the monitor's per-frame p99 budget
  link_latency: 0.008        # [s] one RTDE cycle at 125 Hz
  robot_stop_time: 0.15      # [s] stopping time limit 0.10 s + 50 ms tolerance
  robot_stop_distance: 0.06  # [m] stopping distance limit 0.02 m + 40 mm tolerance
  max_tool_speed: 0.25       # [m/s] tool and elbow speed limit of the safety configuration
  approach_speed: 1.6        # [m/s]
  position_uncertainty: 0.02 # [m]
