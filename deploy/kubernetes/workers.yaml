# The workers: a Deployment of as many pods as wanted (kubectl -n crashsweep scale deployment
# crashsweep-worker --replicas=N). Each worker takes its CPU limit as its slots (it reads its
# cgroup's quota) and finds the coordinator through the ConfigMap's unicast peer. A pod that goes
# away hands its cases back to the pool with its liveliness.
apiVersion: apps/v1
kind: Deployment
metadata:
  name: crashsweep-worker
  namespace: crashsweep
  labels:
    app.kubernetes.io/name: crashsweep-worker
    app.kubernetes.io/part-of: crashsweep
spec:
  replicas: 4
  selector:
    matchLabels:
      app.kubernetes.io/name: crashsweep-worker
  template:
    metadata:
      labels:
        app.kubernetes.io/name: crashsweep-worker
        app.kubernetes.io/part-of: crashsweep
    spec:
      securityContext:
        runAsUser: 10001
        runAsGroup: 10001
        runAsNonRoot: true
        fsGroup: 10001
      # a case under way is finished, or handed back, within this
      terminationGracePeriodSeconds: 60
      containers:
        - name: worker
          image: crashsweep:0.1.0
          command:
            - crashsweep-worker
            - --secret-file
            - /etc/crashsweep/secret/pool.secret
          env:
            - name: CYCLONEDDS_URI
              value: file:///etc/crashsweep/cyclonedds/unicast.xml
            - name: CRASHSWEEP_DOMAIN
              value: "0"
          resources:
            requests:
              cpu: "2"
              memory: 1Gi
            limits:
              cpu: "2"
              memory: 2Gi
          securityContext:
            allowPrivilegeEscalation: false
            readOnlyRootFilesystem: true
            capabilities:
              drop: ["ALL"]
          volumeMounts:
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
            defaultMode: 0440
