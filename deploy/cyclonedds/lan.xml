<?xml version="1.0" encoding="UTF-8"?>
<!-- Cyclone DDS for a pool across machines on one LAN: the coordinator, the workers and the cli
     find each other by multicast discovery on the interface Cyclone picks (the first up,
     multicast-capable one; name it with NetworkInterface name="eth0" if there are several).
     On a network without multicast (many clouds, Kubernetes), use unicast.xml beside this file
     instead: unicast discovery to the coordinator's host. Room for many participants per
     machine. Select it with
       export CYCLONEDDS_URI=file:///path/to/crashsweep/deploy/cyclonedds/lan.xml
     on every machine, and give every process of one pool the same CRASHSWEEP_DOMAIN. -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain Id="any">
    <General>
      <Interfaces>
        <NetworkInterface autodetermine="true"/>
      </Interfaces>
      <AllowMulticast>spdp</AllowMulticast>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>120</MaxAutoParticipantIndex>
    </Discovery>
  </Domain>
</CycloneDDS>
