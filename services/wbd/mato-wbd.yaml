# mato-wbd configuration (docs/planning.md). Every entry is optional; shown are the defaults.
# Relative paths are relative to this file.
robots: ../../deploy/robots   # <robot>.yaml (+ the URDF it names) for each robot it solves for
worker: ""                    # its name in WorkerStatus ("": <host>/<pid>, unique per process)
heartbeat_period: 0.5         # s between WorkerStatus samples (mato-cen's worker_timeout is longer)
threads: 1                    # threads for the per-knot derivatives (1: the solving thread only)
warm_start_plans: 4           # plans whose last solution is kept to start their next iteration from
# dds: {domain_id: 0, profile: ../../deploy/dds/loopback.xml}
