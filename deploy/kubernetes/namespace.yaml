# crashsweep's pool in a namespace of its own (the coordinator's DNS name below names it)
apiVersion: v1
kind: Namespace
metadata:
  name: crashsweep
