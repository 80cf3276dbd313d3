# mato-gateway configuration (docs/gateway.md). Every entry is optional; the values here are the
# built-in defaults, so `mato-gateway --config gateway.yaml` behaves as `mato-gateway`.
robot: ../../deploy/robots/mini_cheetah.yaml   # relative to this file
period: 0.002          # s, 500 Hz like the robot's own controllers
status_rate: 10        # GatewayStatus per second, plus one on every mode change
realtime:
  lock_memory: true    # mlockall; refused without CAP_IPC_LOCK / a large RLIMIT_MEMLOCK (logged)
  fifo_priority: 80    # SCHED_FIFO; refused without CAP_SYS_NICE / rtprio (logged), 0 for none
  cpu: -1              # pin the loop to a CPU; -1 leaves it free
spine:
  devices: [/dev/spidev2.0, /dev/spidev2.1]   # board 0 (FR, FL), board 1 (HR, HL)
  speed_hz: 6000000
  max_missed_replies: 5  # exchanges in a row without a good reply before the joints count as lost
imu:
  enabled: true
  port: /dev/ttyUSB0     # chosen for a bench USB adapter; set the robot's UART here
  configure: true        # send the VN-100 setup below at start
  initial_baud: 115200   # the VN-100 factory rate
  baud: 921600
  async_port: 1
  rate_divisor: 2        # 800 / 2 = 400 Hz
  base_from_sensor: [[1, 0, 0], [0, -1, 0], [0, 0, -1]]  # sensor x forward, y right, z down
  stale_after: 0.05      # s without a packet before the orientation counts as lost
safety:
  command_timeout: 0.02
  damping_kd: [1.0, 1.0, 1.0]
  max_kp: [200, 200, 200]
  max_kd: [8, 8, 8]
  limit_policy: clamp    # or reject
  soft_start: 1.0
  orientation: {enabled: true, max_roll: 0.5, max_pitch: 0.5}  # off or wider for flips
  require_orientation: true
estimator:
  zero_initial_yaw: true
  gravity: [0, 0, -9.81]
  contact: {force_on: 12.0, force_off: 5.0}
  filter:
    acceleration_noise: 0.5
    position_noise: 0.002
    stance_foot_noise: 0.002
    swing_foot_noise: 2.0
    kinematic_position_noise: 0.005
    kinematic_velocity_noise: 0.05
    foot_height_noise: 0.005
    use_foot_height: true   # off on uneven terrain
    ground_height: 0.0
    rolling_feet: false     # feet as spheres rolling on the ground instead of points standing
    slip_gate: 3.0          # sigma; a standing foot further from the prediction is weighed down (0: off)
emulator:
  spawn_height: 0.0      # m above the standing height (--spine emulated)
# The e-stop latch, persisted so that a restarted gateway comes up still stopped (docs/gateway.md).
# estop_file: /var/lib/mato/mato-gateway.estop   # default: $STATE_DIRECTORY/mato-gateway.estop,
#                                                # else /var/lib/mato/; --estop-file overrides
# dds: {domain_id: 0, profile: ../../deploy/dds/loopback.xml}   # MATO_DOMAIN_ID / CYCLONEDDS_URI override
