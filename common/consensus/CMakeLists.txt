# mato::consensus - the alternating CEN-WBD scheme of the paper (Sec. III-C, Fig. 3) and the
# SRBM+IK baseline, as pure computation (docs/consensus.md).
mato_add_library(consensus
  SOURCES
    src/options.cpp
    src/exchange.cpp
    src/cen_step.cpp
    src/wbd_step.cpp
    src/residuals.cpp
    src/srbm_ik.cpp
    src/plan_result.cpp
    src/alternation.cpp
    src/wbd_only.cpp
    src/plan.cpp
  DEPS mato::core mato::model mato::motion mato::centroidal mato::wholebody)
