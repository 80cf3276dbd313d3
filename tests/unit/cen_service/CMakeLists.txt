# Tests of mato-cen's pieces in one process, over real DDS (loopback, its own domain id).
mato_add_test(test_cen_remote_wholebody LABEL planning SOURCES test_remote_wholebody.cpp DEPS mato_cen_service
  ENV CYCLONEDDS_URI=file://${MATO_DEPLOY_DIR}/dds/loopback.xml MATO_DOMAIN_ID=35 TIMEOUT 120)
# The planner fleet's claim rule (pure logic).
mato_add_test(test_cen_claim_ledger LABEL planning SOURCES test_claim_ledger.cpp DEPS mato_cen_service)
# Motions by name: a named request's iterations and whole-body limits, bad limits refused.
mato_add_test(test_cen_motion_catalog LABEL planning SOURCES test_motion_catalog.cpp DEPS mato_cen_service)
# The configuration file and its checks.
mato_add_test(test_cen_config LABEL planning SOURCES test_cen_config.cpp DEPS mato_cen_service)
# Quotas: request limits, a client's share of the queue, the config's ranges (pure logic).
mato_add_test(test_cen_quotas LABEL planning SOURCES test_quotas.cpp DEPS mato_cen_service)
# Who may speak for a planner or a worker: names bound to their heartbeat's participant,
# claims of planners not heard yet parked (pure logic).
mato_add_test(test_cen_fleet_senders LABEL planning SOURCES test_fleet_senders.cpp DEPS mato_cen_service)
# The planning services' rule binding a name to the participant that heartbeats it (pure logic).
mato_add_test(test_planning_name_binding LABEL planning SOURCES test_name_binding.cpp DEPS mato_planning_service)
# A plan's iterations through PlanStatus and back (services/common/plan_iterations.hpp; pure logic).
mato_add_test(test_cen_plan_iterations LABEL planning SOURCES test_plan_iterations.cpp DEPS mato_plan_iterations)
