<?xml version="1.0" encoding="UTF-8"?>
<!-- crewsim network profile "discovery_server_host" for Fast DDS 2.9: the Discovery
     Server itself (run `crewsim-dds-tools discovery-server --listen HOST:PORT`).
     Well-known prefix of server 0 (44.53.00.5f...), TCPv4 listener on HOST:PORT set by the
     backend from ParticipantConfig::discovery_server. -->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>crewsim_tcp_server</transport_id>
        <type>TCPv4</type>
        <interfaceWhiteList>
          <address>127.0.0.1</address>
        </interfaceWhiteList>
      </transport_descriptor>
    </transport_descriptors>
    <participant profile_name="crewsim_discovery_server_host">
      <rtps>
        <userTransports>
          <transport_id>crewsim_tcp_server</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
        <builtin>
          <discovery_config>
            <discoveryProtocol>SERVER</discoveryProtocol>
            <leaseDuration><sec>20</sec></leaseDuration>
            <leaseAnnouncement><sec>2</sec></leaseAnnouncement>
          </discovery_config>
        </builtin>
      </rtps>
    </participant>
  </profiles>
</dds>
