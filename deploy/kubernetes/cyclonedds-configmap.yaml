# Cyclone DDS for the pool: deploy/cyclonedds/unicast.xml with the one peer written in, the
# coordinator's stable per-pod DNS name (StatefulSet pod 0 under its headless Service). A name of
# the headless Service itself would resolve to one pod only, and Cyclone resolves a peer once, at
# start, taking the first address (deploy/cyclonedds/unicast.xml says so).
apiVersion: v1
kind: ConfigMap
metadata:
  name: crashsweep-cyclonedds
  namespace: crashsweep
  labels:
    app.kubernetes.io/part-of: crashsweep
data:
  unicast.xml: |
    <?xml version="1.0" encoding="UTF-8"?>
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
            <Peer address="crashsweep-coordinator-0.crashsweep-coordinator.crashsweep.svc.cluster.local"/>
          </Peers>
        </Discovery>
      </Domain>
    </CycloneDDS>
