<?xml version="1.0" encoding="UTF-8"?>
<!--
  Cyclone DDS profile for the robot (docs/deploy.md). Used by the mato-robot.target
  services through CYCLONEDDS_URI in /etc/mato/mato.env, which also sets:
    MATO_DDS_INTERFACE  the network interface that reaches the workstation (e.g. eth0, enp3s0, wlan0)
    MATO_DDS_PEER       the workstation's address on it
  Cyclone expands ${...} from the environment when it reads this file.

  Why it looks like this:
  - Discovery is unicast to the peer (and to 127.0.0.1, for the other mato processes on this host): Wi-Fi and many
    switches drop or rate-limit multicast, and a robot on a bench network should not announce
    itself to every host on it. Data to several readers on the other host goes as unicast too.
  - One interface only: the robot's processes must not talk over a second network by accident.
  - Participant indices let unicast discovery find every process on the peer: up to 16
    processes per host per domain.
  - Messages stay within one Ethernet MTU's worth of fragments (Cyclone's default sizes), so a
    lost frame costs one fragment, not a 64 kB datagram; trajectories (up to ~0.7 MB) are sent
    once, reliably, and a large receive buffer absorbs the burst.
-->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain Id="any">
    <General>
      <Interfaces>
        <NetworkInterface name="${MATO_DDS_INTERFACE}" multicast="false"/>
      </Interfaces>
      <AllowMulticast>false</AllowMulticast>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>15</MaxAutoParticipantIndex>
      <Peers>
        <Peer Address="${MATO_DDS_PEER}"/>
        <Peer Address="127.0.0.1"/>  <!-- this host's other mato processes -->
      </Peers>
    </Discovery>
    <Internal>
      <SocketReceiveBufferSize min="1MiB" max="8MiB"/>
    </Internal>
    <Tracing>
      <Verbosity>warning</Verbosity>
      <OutputFile>stderr</OutputFile>
    </Tracing>
  </Domain>
</CycloneDDS>
