<?xml version="1.0" encoding="UTF-8"?>
<!-- Cyclone DDS for a pool across hosts without multicast (clouds, Kubernetes, containers, the
     multihost test's network namespaces): discovery by unicast to one peer, the coordinator's
     host, named in $CRASHSWEEP_PEER on every process of the pool:
       export CYCLONEDDS_URI=file:///usr/share/crashsweep/cyclonedds/unicast.xml
       export CRASHSWEEP_PEER=192.0.2.10       # the coordinator's host (on it too)
     A worker that discovers the coordinator is added by the coordinator in turn (a participant
     answers the discovery of one it did not know), so workers list only the coordinator and
     nothing lists the workers. The cli, on any host of the pool, lists the coordinator too.
     Limits, as Cyclone 0.10 has them:
     - a hostname in CRASHSWEEP_PEER is resolved once, when the process starts, and only its first
       address is used: a coordinator that moves to another address is not followed (restart the
       workers), and a name that resolves to several hosts (a Kubernetes headless Service) reaches
       one of them only. Name the coordinator's own stable name (its StatefulSet pod's).
     - with a peer listed, Cyclone does not add localhost by itself; the coordinator's host
       reaches itself through its own address.
     - ParticipantIndex auto with MaxAutoParticipantIndex 30: at most 31 crashsweep processes per
       host (each port 7400 + 250 * domain + 10 + 2 * index is probed on the peer).
     - the interface is the first one up that is not loopback; on a host with several, name it:
       <NetworkInterface name="eth1"/>. -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain Id="any">
    <General>
      <Interfaces>
        <NetworkInterface autodetermine="true"/>
      </Interfaces>
      <AllowMulticast>false</AllowMulticast>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>30</MaxAutoParticipantIndex>
      <Peers>
        <Peer address="${CRASHSWEEP_PEER}"/>
      </Peers>
    </Discovery>
  </Domain>
</CycloneDDS>
