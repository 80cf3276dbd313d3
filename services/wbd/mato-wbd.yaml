# mato-wbd configuration (docs/planning.md). Every entry is optional; shown are the defaults.
# Relative paths are relative to this file.
robots: ../../deploy/robots   # <robot>.yaml (+ the URDF it names) for each robot it solves for
worker: ""                    # its name in WorkerStatus ("": <host>/<pid>, unique per process)
heartbeat_period: 0.5         # s between WorkerStatus samples (mato-cen's worker_timeout is longer)
threads: 1                    # threads for the per-knot derivatives (1: the solving thread only)
warm_start_plans: 4           # plans whose last solution is kept to start their next iteration from
solver:                       # the WBD half of the consensus options (mato plan --local runs the same)
  fddp_iterations: 400        # FDDP iterations of a solve, all augmented-Lagrangian outer iterations together
  intermediate_fddp_iterations: 100  # budget of a solve a later iteration continues from (0: the full one);
                              # one that ends there with gaps left goes on to the full budget
  warm_start: true            # start a plan's next solve from its previous solution (else the Ceres fit)
# dds: {domain_id: 0, profile: ../../deploy/dds/loopback.xml}
