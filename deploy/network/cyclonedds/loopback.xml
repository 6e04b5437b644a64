<?xml version="1.0" encoding="UTF-8"?>
<!-- crewsim network profile "loopback" for Cyclone DDS 0.10 (the default; every test and
     the local session): 127.0.0.1 only, no multicast, unicast SPDP to the participant
     indices 0..49 on 127.0.0.1
     (50 participants per host and domain: three 8+ crews with their services fit). Interoperates with deploy/network/fastdds/loopback.xml
     (docs/transport.md, "Network profiles").
     Ports: 7400 + 104 d + {4, 5} + 2 i, not the standard 7400 + 250 d + {10, 11} + 2 i, so
     that every domain 0..232 stays below Linux's ephemeral ports (32768-60999): with the
     standard mapping, domains from 102 up lie among them, and a socket the kernel hands out
     there (Cyclone's own transmit socket is one) hears another domain's discovery. -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain Id="any">
    <General>
      <Interfaces>
        <NetworkInterface address="127.0.0.1"/>
      </Interfaces>
      <AllowMulticast>false</AllowMulticast>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>49</MaxAutoParticipantIndex>
      <Peers>
        <Peer address="127.0.0.1"/>
      </Peers>
      <SPDPInterval>0.5s</SPDPInterval>
      <Ports>
        <Base>7400</Base>
        <DomainGain>104</DomainGain>
        <ParticipantGain>2</ParticipantGain>
        <MulticastMetaOffset>0</MulticastMetaOffset>
        <MulticastDataOffset>1</MulticastDataOffset>
        <UnicastMetaOffset>4</UnicastMetaOffset>
        <UnicastDataOffset>5</UnicastDataOffset>
      </Ports>
    </Discovery>
  </Domain>
</CycloneDDS>
