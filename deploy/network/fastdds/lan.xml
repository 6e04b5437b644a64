<?xml version="1.0" encoding="UTF-8"?>
<!-- crewsim network profile "lan" for Fast DDS 2.9: one club, rigs on one LAN segment.
     UDPv4 on every interface with standard multicast SPDP (239.255.0.1:7400 + 250 d),
     no SHM. Restrict to one NIC with an interfaceWhiteList address if the hosts have
     several. Interoperates with deploy/network/cyclonedds/lan.xml. -->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>crewsim_udp_lan</transport_id>
        <type>UDPv4</type>
      </transport_descriptor>
    </transport_descriptors>
    <participant profile_name="crewsim_lan">
      <rtps>
        <userTransports>
          <transport_id>crewsim_udp_lan</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
        <builtin>
          <discovery_config>
            <discoveryProtocol>SIMPLE</discoveryProtocol>
            <leaseDuration><sec>10</sec></leaseDuration>
            <leaseAnnouncement><sec>1</sec></leaseAnnouncement>
            <initialAnnouncements>
              <count>10</count>
              <period><sec>0</sec><nanosec>100000000</nanosec></period>
            </initialAnnouncements>
          </discovery_config>
        </builtin>
      </rtps>
    </participant>
  </profiles>
</dds>
