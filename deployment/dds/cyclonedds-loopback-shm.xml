<?xml version="1.0" encoding="UTF-8" ?>
<!--
  cyclonedds-loopback.xml plus shared memory through iceoryx: Cyclone
  delivers to a reader on the same host through iceoryx and keeps UDP on
  lo (no multicast, unicast discovery to 127.0.0.1) for discovery, for
  Fast DDS peers and for every topic iceoryx cannot carry. Cyclone 0.10
  uses iceoryx only for a fixed-size type with KEEP_LAST history, VOLATILE
  or TRANSIENT_LOCAL durability, automatic liveliness with an infinite
  lease and NO deadline: the 2 kHz loop topics carry a 2 ms deadline, so
  they stay on UDP (docs/performance.md). Needs the iceoryx RouDi daemon
  (`iox-roudi`, Debian package iceoryx) running on the host: the launcher
  starts and supervises it for a partition with `shared_memory: true`, and
  the bus refuses to start when it is not there instead of hanging in
  iceoryx's wait for it.
-->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain Id="any">
    <General>
      <Interfaces>
        <NetworkInterface name="lo" />
      </Interfaces>
      <AllowMulticast>false</AllowMulticast>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>32</MaxAutoParticipantIndex>
      <Peers>
        <Peer address="127.0.0.1" />
      </Peers>
    </Discovery>
    <Internal>
      <GenerateKeyhash>true</GenerateKeyhash>
    </Internal>
    <SharedMemory>
      <Enable>true</Enable>
      <LogLevel>warn</LogLevel>
    </SharedMemory>
  </Domain>
</CycloneDDS>
