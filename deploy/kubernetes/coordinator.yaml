# The coordinator: one pod of a StatefulSet, so that its DNS name is stable
# (crashsweep-coordinator-0.crashsweep-coordinator.crashsweep.svc.cluster.local) and its store
# keeps its volume across restarts; it resumes unfinished jobs from the store when it restarts.
# The pool secret is the Secret crashsweep-pool-secret (key pool.secret), created beforehand:
#   kubectl -n crashsweep create secret generic crashsweep-pool-secret \
#     --from-literal=pool.secret="$(openssl rand -hex 32)"
apiVersion: v1
kind: Service
metadata:
  name: crashsweep-coordinator
  namespace: crashsweep
  labels:
    app.kubernetes.io/name: crashsweep-coordinator
    app.kubernetes.io/part-of: crashsweep
spec:
  # headless: the DNS name of each pod, no virtual IP (DDS speaks to the pod itself)
  clusterIP: None
  # the name resolves before the pod is ready: workers that start first find it
  publishNotReadyAddresses: true
  selector:
    app.kubernetes.io/name: crashsweep-coordinator
  ports:
    # Cyclone DDS on domain 0: discovery and data, unicast (7400 + 10 + 2 i, 7400 + 11 + 2 i)
    - name: dds-discovery
      protocol: UDP
      port: 7410
    - name: dds-data
      protocol: UDP
      port: 7411
---
apiVersion: apps/v1
kind: StatefulSet
metadata:
  name: crashsweep-coordinator
  namespace: crashsweep
  labels:
    app.kubernetes.io/name: crashsweep-coordinator
    app.kubernetes.io/part-of: crashsweep
spec:
  serviceName: crashsweep-coordinator
  replicas: 1
  selector:
    matchLabels:
      app.kubernetes.io/name: crashsweep-coordinator
  template:
    metadata:
      labels:
        app.kubernetes.io/name: crashsweep-coordinator
        app.kubernetes.io/part-of: crashsweep
    spec:
      securityContext:
        runAsUser: 10001
        runAsGroup: 10001
        runAsNonRoot: true
        # the store's volume and the secret's files belong to the pod's group
        fsGroup: 10001
      terminationGracePeriodSeconds: 30
      containers:
        - name: coordinator
          image: crashsweep:0.1.0
          command:
            - crashsweep-coordinator
            - --store
            - /var/lib/crashsweep/crashsweep.db
            - --secret-file
            - /etc/crashsweep/secret/pool.secret
          env:
            - name: CYCLONEDDS_URI
              value: file:///etc/crashsweep/cyclonedds/unicast.xml
            - name: CRASHSWEEP_DOMAIN
              value: "0"
          resources:
            requests:
              cpu: 500m
              memory: 512Mi
            limits:
              memory: 2Gi
          securityContext:
            allowPrivilegeEscalation: false
            readOnlyRootFilesystem: true
            capabilities:
              drop: ["ALL"]
          volumeMounts:
            - name: store
              mountPath: /var/lib/crashsweep
            - name: cyclonedds
              mountPath: /etc/crashsweep/cyclonedds
              readOnly: true
            - name: secret
              mountPath: /etc/crashsweep/secret
              readOnly: true
      volumes:
        - name: cyclonedds
          configMap:
            name: crashsweep-cyclonedds
        - name: secret
          secret:
            secretName: crashsweep-pool-secret
            # its group (the pod's fsGroup) may read it, others not: what --secret-file takes
            defaultMode: 0440
  volumeClaimTemplates:
    - metadata:
        name: store
      spec:
        accessModes: ["ReadWriteOnce"]
        resources:
          requests:
            storage: 10Gi
