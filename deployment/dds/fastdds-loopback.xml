<?xml version="1.0" encoding="UTF-8" ?>
<!--
  The project's default Fast DDS participant profile: loopback only.
  UDPv4 whitelisted to 127.0.0.1, builtin transports (which include
  multicast discovery on every interface) off, discovery by unicast to
  initial peers on 127.0.0.1. The bus refuses to create a participant from a
  profile that leaves builtin transports on or a transport without a
  whitelist (see components/bus/fastdds). Deployment descriptors write their
  own copy of this file naming their own interfaces.
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>mvip_udp_confined</transport_id>
        <type>UDPv4</type>
        <interfaceWhiteList>
          <address>127.0.0.1</address>
        </interfaceWhiteList>
        <!-- initial peers without a port probe this many participant ids:
             room for every process of a single-host deployment -->
        <maxInitialPeersRange>32</maxInitialPeersRange>
      </transport_descriptor>
    </transport_descriptors>
    <participant profile_name="mvip_participant">
      <rtps>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports>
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
        <defaultUnicastLocatorList>
          <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
        </defaultUnicastLocatorList>
      </rtps>
    </participant>
  </profiles>
</dds>
