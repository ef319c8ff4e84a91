<?xml version="1.0" encoding="UTF-8" ?>
<!--
  Fast DDS on one host with the shared-memory transport (SHM) next to the
  confined UDP of fastdds-loopback.xml. Fast DDS sends to a participant on
  the same host through SHM and to everything else (every Cyclone DDS
  participant: Cyclone ignores Fast's SHM locators) through UDP on
  127.0.0.1. Discovery stays on UDP 127.0.0.1. No default unicast locator
  list: each transport announces its own (SHM, and UDP on the whitelisted
  127.0.0.1 only). The bus refuses a profile without a whitelisted UDPv4
  transport (components/bus/fastdds/fast_confinement.cpp).
  Selected with MVIP_FASTDDS_PROFILE, or by `shared_memory: true` on a
  Fast DDS partition of a deployment descriptor (docs/deployment.md).
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>mvip_shm</transport_id>
        <type>SHM</type>
      </transport_descriptor>
      <transport_descriptor>
        <transport_id>mvip_udp_confined</transport_id>
        <type>UDPv4</type>
        <interfaceWhiteList>
          <address>127.0.0.1</address>
        </interfaceWhiteList>
        <maxInitialPeersRange>32</maxInitialPeersRange>
      </transport_descriptor>
    </transport_descriptors>
    <participant profile_name="mvip_participant">
      <rtps>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports>
          <transport_id>mvip_shm</transport_id>
          <transport_id>mvip_udp_confined</transport_id>
        </userTransports>
        <builtin>
          <metatrafficUnicastLocatorList>
            <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
          </metatrafficUnicastLocatorList>
          <initialPeersList>
            <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
          </initialPeersList>
        </builtin>
      </rtps>
    </participant>
  </profiles>
</dds>
