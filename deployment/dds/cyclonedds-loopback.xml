<?xml version="1.0" encoding="UTF-8" ?>
<!--
  The project's default Cyclone DDS configuration: loopback only, no
  multicast, discovery by unicast to 127.0.0.1. Cyclone uses multicast on
  every interface when CYCLONEDDS_URI is unset, so the bus always passes a
  configuration and refuses one that allows multicast or names no interface.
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
      <!-- every process of a single-host deployment, tools and tests included -->
      <MaxAutoParticipantIndex>32</MaxAutoParticipantIndex>
      <Peers>
        <Peer address="127.0.0.1" />
      </Peers>
    </Discovery>
    <Internal>
      <!-- lets Fast DDS notice departing Cyclone endpoints in ~0.3 s -->
      <GenerateKeyhash>true</GenerateKeyhash>
    </Internal>
  </Domain>
</CycloneDDS>
