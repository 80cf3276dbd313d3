# mato-mpc configuration for the robot (docs/control.md). Every entry is optional except `robot`
# (or --robot); shown are the defaults, except auto_start (false here: the robot never starts a
# plan on its own). Relative paths are relative to this file. The sim role uses mato-mpc-sim.yaml.
robot: ../../deploy/robots/mini_cheetah.yaml
loop:
  rate_hz: 500            # JointCommand rate (the Mini Cheetah's loop)
  clock: realtime         # realtime | lockstep (one tick per RobotState, with mato-sim --clock lockstep)
  fifo_priority: 80       # SCHED_FIFO where permitted (0: none); refusals are logged
  cpu: -1                 # pin the loop to a CPU (-1: free)
  lock_memory: true       # mlockall
status_rate_hz: 5         # ControllerStatus
# gravity: [0, 0, 0]      # overrides the model's (zero-gravity reorientation)
contact_sensing: none     # touchdown flags besides knee impacts: none | ground_truth (RobotState.foot_contact,
                          # the sim has it) | estimated (from the joint torques; contact_estimator below)
contact_estimator: {force_on: 12.0, force_off: 5.0}   # N, world-vertical foot force (estimated only)
base_state: ground_truth  # base pose and twist: ground_truth (RobotState's) | estimated (the state
                          # estimator on RobotState's joints and IMU: docs/control.md)
# estimator: {zero_initial_yaw: true}   # estimation::EstimatorConfig (base_state: estimated only)
# Safe starts (docs/control.md): what must be healthy before a plan starts. gateway: the latest
# GatewayStatus fresh, armed, running, without e-stop / orientation / joint-state / IMU /
# timeout faults; sim: mato-sim's SimStatus (the sim role); none: tests that play the robot.
start_checks: {health: gateway, status_timeout: 0.5}   # s; 3 s by default with health: sim
# executed_plans_file: /var/lib/mato/mato-mpc.executed  # default: $STATE_DIRECTORY/mato-mpc.executed
# Every RobotState outside these is rejected before the controller (docs/safety.md); defaults:
# state_bounds: {joint_position_margin: 0.5, joint_velocity_factor: 3.0, max_base_speed: 20.0,
#                max_base_rate: 100.0, max_base_distance: 10000.0}   # rad, x limit, m/s, rad/s, m
# Processes that may write mato/estop (an e-stop bridge, a dashboard); any other is named in
# ControllerStatus.intruder (docs/safety.md, "Strangers on the domain").
estop_writers: [mato]
# dds: {domain_id: 0, profile: ../../deploy/dds/loopback.xml}
control:
  controller: centroidal_mpc   # centroidal_mpc | convex_mpc | joint_pd
  centroidal_mpc:
    horizon: 5                 # steps: 50 ms as in the paper
    time_step: 0.01            # s per step
    solve_period: 0.01         # s: 100 Hz as in the paper (>= the control period)
    weights:
      linear_momentum: [10, 10, 10]
      angular_momentum: [100, 100, 100]
      position: [20000, 20000, 20000]
      orientation: [2000, 2000, 2000]
      joint_position: [400, 400, 400]   # abad, hip, knee
      joint_velocity: [2, 2, 2]
      force: 1.0e-3                     # on f - f_plan
      joint_acceleration: 1.0e-5        # on a - a_plan
    friction: 0.6
    normal_force: [0, 150]     # N per foot
    max_joint_acceleration: 500
    joint_targets: plan        # plan | prediction: what the joint PD tracks (docs/control.md)
    stance_gains: {kp: [20, 20, 20], kd: [1, 1, 1]}
    swing_gains: {kp: [80, 80, 80], kd: [2, 2, 2]}   # default: the robot YAML's pd_gains
  convex_mpc:                  # the original (Di Carlo et al. 2018), robots.md
    horizon: 10
    time_step: 0.026
    solve_period: 0.026
    mass: 9.0
    inertia: [0.07, 0.26, 0.242]
    weights: [0.25, 0.25, 10, 2, 2, 50, 0, 0, 0.3, 0.2, 0.2, 0.1]   # rpy, p, omega, v
    alpha: 4.0e-5
    friction: 0.4
    max_normal_force: 120
    swing: {kp: [500, 500, 500], kd: [10, 10, 10]}   # Cartesian, N/m, N s/m
    joint_gains: {kp: [0, 0, 0], kd: [0.5, 0.5, 0.5]}
  joint_pd:
    gains: {kp: [80, 80, 80], kd: [2, 2, 2]}   # default: the robot YAML's pd_gains
    feedforward: false         # add the plan's torques
  touchdown:
    enabled: true
    knee_velocity_jump: 3.0    # rad/s within the window
    window: 0.006              # s
    blanking: 0.05             # s after liftoff
    use_contact_sensing: true  # (only with contact_sensing above)
  supervisor:
    state_timeout: 0.02        # s without a RobotState: fault
    hold_time: 0.05            # s the last safe command is repeated, then damping
    ramp_time: 1.5             # s to a stand pose
    settle_time: 0.5           # s at a plan's first pose before it starts
    auto_start: false          # the robot: start on mato/execution_request (or SIGUSR1) only; default true
    start_max_tilt: 0.35       # rad between the base's up axis and the world's: upright to start
    start_max_distance: 0.15   # m from the plan's first base position
    hold_after_end: 0.0        # s the plan's last knot is held (at rest) before the stand on the controller
    damping_kd: 1.0
    stand_gains: {kp: [80, 80, 80], kd: [2, 2, 2]}   # default: the robot YAML's pd_gains
