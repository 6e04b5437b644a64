<?xml version="1.0" encoding="UTF-8"?>
<!-- crewsim network profile "loopback" for Fast DDS 2.9 (the default; every test and the
     local session). UDPv4 on 127.0.0.1 only, no SHM, unicast discovery to the initial
     peer 127.0.0.1 (participant ids 0..49 of the domain: ports 7404 + 104 d + 2 i; 50 participants per
     host and domain, as the Cyclone profile). Not the standard 7410 + 250 d + 2 i: that puts
     domains from 102 up among Linux's ephemeral ports (32768-60999), where a socket the kernel
     hands out (Cyclone's transmit socket is one) hears another domain's discovery; with a
     gain of 104 every domain 0..232 stays below 32768 (deploy/network/cyclonedds/loopback.xml
     has the same mapping).
     The backend also empties the multicast locator lists (XML cannot say "empty").
     Interoperates with deploy/network/cyclonedds/loopback.xml (docs/transport.md, "Network profiles"). -->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>crewsim_udp_loopback</transport_id>
        <type>UDPv4</type>
        <interfaceWhiteList>
          <address>127.0.0.1</address>
        </interfaceWhiteList>
        <maxInitialPeersRange>50</maxInitialPeersRange>
        <sendBufferSize>4194304</sendBufferSize>
        <receiveBufferSize>4194304</receiveBufferSize>
      </transport_descriptor>
    </transport_descriptors>
    <participant profile_name="crewsim_loopback">
      <rtps>
        <userTransports>
          <transport_id>crewsim_udp_loopback</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
        <port>
          <portBase>7400</portBase>
          <domainIDGain>104</domainIDGain>
          <participantIDGain>2</participantIDGain>
          <offsetd0>0</offsetd0>
          <offsetd1>4</offsetd1>
          <offsetd2>1</offsetd2>
          <offsetd3>5</offsetd3>
        </port>
        <builtin>
          <discovery_config>
            <discoveryProtocol>SIMPLE</discoveryProtocol>
            <leaseDuration><sec>10</sec></leaseDuration>
            <!-- Short period: Cyclone learns a running Fast participant only from its
                 periodic SPDP in unicast mode (docs/transport.md: the start-order race). -->
            <leaseAnnouncement><sec>0</sec><nanosec>500000000</nanosec></leaseAnnouncement>
            <initialAnnouncements>
              <count>10</count>
              <period><sec>0</sec><nanosec>100000000</nanosec></period>
            </initialAnnouncements>
          </discovery_config>
          <initialPeersList>
            <locator>
              <udpv4><address>127.0.0.1</address></udpv4>
            </locator>
          </initialPeersList>
        </builtin>
      </rtps>
    </participant>
  </profiles>
</dds>
