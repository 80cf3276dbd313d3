# mato-sim configuration (docs/sim.md). Every entry is optional; shown are the defaults.
# Gravity and the contact friction default to the motion's own (its `gravity` and
# `options.friction`); set them here to override. So do the step and its rates: 1 ms, 2 steps
# per command, RobotState every step; for a motion without gravity 0.25 ms, 8 and 4 (the same
# 2 ms command period and 1 kHz state), because ODE's first-order step drifts a free-floating
# robot's angular momentum in proportion to the step.
sim:
  # time_step: 0.001          # s, one dWorldStep (default: from the motion's gravity)
  # gravity: [0, 0, -9.81]    # m/s^2 (default: the motion's)
  fixed_base: false           # weld the trunk to the world
  joint_friction: true        # URDF <dynamics damping friction>
  armature: true              # YAML armature as implicit joint inertia
  joint_cfm: 1.0e-10          # ODE's CFM on rigid joint rows, (m/s)/N
  contact:
    # friction: 0.6           # Coulomb coefficient (default: the motion's options.friction)
    stiffness: 50000.0        # N/m per contact point
    damping: 300.0            # N s/m per contact point
    max_points: 4             # contact points per touching pair
  joint_stops:                # hard stops at the URDF limits
    stiffness: 100.0          # N m/rad
    damping: 0.4              # N m s/rad
  motors:
    low_torque_limit: 6.0     # N m, legs in LEG_LOW_TORQUE
    damping_kd: [1.0, 1.0, 1.0]       # N m s/rad (abad, hip, knee), e-stop and timeout
    max_kp: [500.0, 500.0, 500.0]     # commands above are rejected
    max_kd: [10.0, 10.0, 10.0]
    # Mini Cheetah DC-motor line (robots.md: 24 V, KT 0.05, R 0.173, gear 6 / 6 / 9.33):
    # stall = gear KT V / R, no-load = V / (KT gear). Off unless given.
    # torque_speed: {stall_torque: [41.6, 41.6, 64.7], no_load_velocity: [80.0, 80.0, 51.4]}
  terrain:
    depth: 1.0                # m below each surface
    extent: 1000.0            # m, half-size of a ground with gaps
service:
  clock: realtime             # realtime | lockstep
  # steps_per_command: 2      # lock-step: physics steps per JointCommand (500 Hz controller)
  # publish_every: 1          # real time: RobotState every N steps
  command_timeout: 0.1        # s (sim time) without a valid command -> damping
  spawn: standing             # standing | air
  drop_height: 0.3            # m, spawn: air
  hold_until_first_command: true  # hold the spawn pose with the YAML gains until commands come
  # log: /var/log/mato/sim.csv    # full-rate CSV (default: none)
  # estop_file: mato-sim.estop    # persisted e-stop latch (default: $STATE_DIRECTORY/mato-sim.estop,
  #                               # else /var/lib/mato/mato-sim.estop; --estop-file overrides)
  status_period: 1.0          # s (wall) between status lines
  lockstep_resend: 0.1        # s (wall) without a command before the state is re-sent
  duration: 0.0               # s (sim time) to run, 0 = until stopped
# Model error for Monte Carlo flights (docs/sim.md "Perturbed flights"); default: none.
# Paths relative to this file; --perturbation, --seed, --perturbation-record override.
# perturbation: {ranges: ../../deploy/perturbations/nominal.yaml, seed: 0, record: perturbation.json}
# dds: {domain_id: 0, profile: ../../deploy/dds/loopback.xml}   # MATO_DOMAIN_ID / CYCLONEDDS_URI override
