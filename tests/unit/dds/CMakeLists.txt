# tests of mato::dds. Each binary that talks DDS has its own domain id (docs/dds.md), so
# `ctest -j` never mixes their traffic; all use the loopback profile.
set(MATO_DDS_LOOPBACK "CYCLONEDDS_URI=file://${MATO_DEPLOY_DIR}/dds/loopback.xml")

mato_add_test(test_dds_pubsub LABEL dds SOURCES test_pubsub.cpp DEPS mato::dds
  ENV ${MATO_DDS_LOOPBACK} MATO_DOMAIN_ID=11 TIMEOUT 120)
mato_add_test(test_dds_qos LABEL dds SOURCES test_qos.cpp DEPS mato::dds
  ENV ${MATO_DDS_LOOPBACK} MATO_DOMAIN_ID=12 TIMEOUT 120)
mato_add_test(test_dds_waitset LABEL dds SOURCES test_waitset.cpp DEPS mato::dds
  ENV ${MATO_DDS_LOOPBACK} MATO_DOMAIN_ID=13 TIMEOUT 120)
mato_add_test(test_dds_validate LABEL dds SOURCES test_validate.cpp DEPS mato::dds
  ENV ${MATO_DDS_LOOPBACK} MATO_DOMAIN_ID=14 TIMEOUT 120)
# Uses domains 15 and 16 with explicit profiles.
mato_add_test(test_dds_domain LABEL dds SOURCES test_domain.cpp DEPS mato::dds
  ENV ${MATO_DDS_LOOPBACK} TIMEOUT 120)
mato_add_test(test_dds_convert LABEL dds SOURCES test_convert.cpp DEPS mato::dds TIMEOUT 120)
mato_add_test(test_dds_convert_consensus LABEL dds SOURCES test_convert_consensus.cpp DEPS mato::dds_consensus
  TIMEOUT 120)
# DDS Security: files from deploy/security/init.sh, Cyclone's real plugins (domain 17).
mato_add_test(test_dds_security LABEL dds SOURCES test_security.cpp DEPS mato::dds
  ENV ${MATO_DDS_LOOPBACK} MATO_DOMAIN_ID=17 TIMEOUT 120)
# The writer's participant of a sample, and unregistered instances against late joiners.
mato_add_test(test_dds_origin LABEL dds SOURCES test_origin.cpp DEPS mato::dds
  ENV ${MATO_DDS_LOOPBACK} MATO_DOMAIN_ID=18 TIMEOUT 120)
# Status topics validated on arrival: a bad status never displaces a good one (domain 140).
mato_add_test(test_dds_status_arrival LABEL dds SOURCES test_status_arrival.cpp DEPS mato::dds
  ENV ${MATO_DDS_LOOPBACK} MATO_DOMAIN_ID=140 TIMEOUT 120)
