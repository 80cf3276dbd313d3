<?xml version="1.0" encoding="UTF-8"?>
<!--
  Cyclone DDS profile for tests and the demo: every process on this machine, nothing leaves it.
  Use: CYCLONEDDS_URI=file://<repo>/deploy/dds/loopback.xml

  Why it looks like this (docs/dds.md):
  - lo has no MULTICAST flag, so discovery is unicast: every participant sends its
    announcements to the well-known ports of 127.0.0.1 (Peers).
  - Unicast discovery needs fixed ports, so each participant takes a participant index
    (ports base + 10 + 250 * domain + 2 * index, base 7400). Cyclone's default allows indices 0..9, i.e. ten
    processes per domain; MaxAutoParticipantIndex 31 allows 32 (the 16-process test and the
    demo fit with room to spare). Announcements then go to all 32 ports, which costs little
    on loopback.
  - MATO_DDS_PORT_BASE (default 7400, Cyclone's) moves every port: two test suites on one
    machine (two build trees) run side by side with bases 64 apart (docs/dds.md).
  - Trajectories and consensus references are up to about 0.7 MB; loopback takes 64 kB
    datagrams, so large messages go in few fragments, and a larger socket buffer keeps a
    burst of them from being dropped.
-->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain Id="any">
    <General>
      <Interfaces>
        <NetworkInterface name="lo" multicast="false"/>
      </Interfaces>
      <AllowMulticast>false</AllowMulticast>
      <MaxMessageSize>65500B</MaxMessageSize>
    </General>
    <Discovery>
      <Ports>
        <Base>${MATO_DDS_PORT_BASE:-7400}</Base>
      </Ports>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>31</MaxAutoParticipantIndex>
      <Peers>
        <Peer Address="127.0.0.1"/>
      </Peers>
    </Discovery>
    <Internal>
      <SocketReceiveBufferSize max="4MiB"/>
    </Internal>
    <Tracing>
      <Verbosity>warning</Verbosity>
      <OutputFile>stderr</OutputFile>
    </Tracing>
  </Domain>
</CycloneDDS>
