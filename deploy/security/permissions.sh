#!/usr/bin/env bash
# Prints the DDS Security permissions document of one mato identity (signed by init.sh):
#   permissions.sh NAME NOT_BEFORE NOT_AFTER
# NAME is a service (mato-cen, mato-wbd, mato-mpc, mato-sim, mato-gateway) or else an operator.
# Each grant allows exactly the topics that identity's process creates (Cyclone refuses to
# create a topic, reader or writer outside them) and denies everything else:
#   only mato-mpc writes JointCommand; only mato-cen writes Trajectory, CentroidalReference and
#   PlanStatus; only mato-wbd writes WorkerStatus and WholeBodyReference; only operators write
#   PlanRequest, PlanCancel, ExecutionRequest, EStop, ArmRequest and SimControl; only the robot (sim or
#   gateway) writes RobotState.
set -euo pipefail
set -f  # "*" is a topic pattern here, not a file glob
name=$1 not_before=$2 not_after=$3

case "$name" in
  mato-cen)
    publish="plan_status trajectory centroidal_reference planner_status plan_claim"
    subscribe="plan_request plan_cancel wholebody_reference worker_status planner_status plan_claim" ;;
  mato-wbd)
    publish="wholebody_reference worker_status"
    subscribe="centroidal_reference plan_cancel planner_status" ;;  # planner_status: whose work it takes
  mato-mpc)
    publish="joint_command controller_status"
    subscribe="robot_state trajectory estop execution_request gateway_status sim_status" ;;
  mato-sim)
    publish="robot_state sim_status"
    subscribe="joint_command estop arm sim_control" ;;
  mato-gateway)
    publish="robot_state gateway_status"
    subscribe="joint_command estop arm" ;;
  *)  # an operator: the mato CLI, `mato-sim control`, tests acting as one
    publish="plan_request plan_cancel execution_request estop arm sim_control"
    subscribe="*" ;;
esac

topics() {  # topic names, or "*" for all
  local t
  for t in $1; do
    if [ "$t" = "*" ]; then echo "            <topic>*</topic>"; else echo "            <topic>mato/$t</topic>"; fi
  done
}

cat <<EOT
<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_permissions.xsd">
  <permissions>
    <grant name="$name">
      <subject_name>CN=$name,O=mato</subject_name>
      <validity>
        <not_before>$not_before</not_before>
        <not_after>$not_after</not_after>
      </validity>
      <allow_rule>
        <domains>
          <id_range><min>0</min><max>230</max></id_range>
        </domains>
        <publish>
          <topics>
$(topics "$publish")
          </topics>
        </publish>
        <subscribe>
          <topics>
$(topics "$subscribe")
          </topics>
        </subscribe>
      </allow_rule>
      <default>DENY</default>
    </grant>
  </permissions>
</dds>
EOT
