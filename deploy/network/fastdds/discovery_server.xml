<?xml version="1.0" encoding="UTF-8"?>
<!-- crewsim network profile "discovery_server" for Fast DDS 2.9: multi-site races.
     Every process is a CLIENT of one Discovery Server (profile discovery_server_host)
     over TCPv4; no multicast is needed, so it crosses routers and the Internet.
     The backend sets from ParticipantConfig: the server address (discovery_server,
     "host:port", default 127.0.0.1:11811), the bind address (tcp_address) and a free
     listening port of this client. For a site behind NAT, add <wan_addr> with the public
     address to the transport and forward the listening port (docs/transport.md). -->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>crewsim_tcp_client</transport_id>
        <type>TCPv4</type>
        <interfaceWhiteList>
          <address>127.0.0.1</address>
        </interfaceWhiteList>
      </transport_descriptor>
    </transport_descriptors>
    <participant profile_name="crewsim_discovery_server">
      <rtps>
        <userTransports>
          <transport_id>crewsim_tcp_client</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
        <builtin>
          <discovery_config>
            <discoveryProtocol>CLIENT</discoveryProtocol>
            <leaseDuration><sec>20</sec></leaseDuration>
            <leaseAnnouncement><sec>2</sec></leaseAnnouncement>
          </discovery_config>
        </builtin>
      </rtps>
    </participant>
  </profiles>
</dds>
