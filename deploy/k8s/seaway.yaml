# Seaway on Kubernetes: three replicas, each with its own persistent volume (its SQLite file and
# influence tables), a headless Service giving them stable names (seaway-0.seaway, ...), and
# nginx in front routing on the "seaway-route" metadata (deploy/nginx/seaway.conf, baked into the
# proxy image). Readiness and liveness use the gRPC health service (Kubernetes >= 1.24
# gRPC probes; the health service needs no token).
# Images: deploy/Dockerfile as seaway:latest, deploy/nginx/Dockerfile as seaway-proxy:latest.
#   kubectl create secret generic seaway-token --from-file=token=./token
#   kubectl apply -f deploy/k8s/seaway.yaml
apiVersion: v1
kind: Service
metadata:
  name: seaway
  labels: {app: seaway}
spec:
  clusterIP: None          # headless: one DNS name per replica
  selector: {app: seaway}
  ports:
    - {name: grpc, port: 50051, targetPort: grpc}
    - {name: metrics, port: 9464, targetPort: metrics}
---
apiVersion: apps/v1
kind: StatefulSet
metadata:
  name: seaway
spec:
  serviceName: seaway
  replicas: 3
  podManagementPolicy: Parallel
  selector:
    matchLabels: {app: seaway}
  template:
    metadata:
      labels: {app: seaway}
      annotations:
        prometheus.io/scrape: "true"
        prometheus.io/port: "9464"
    spec:
      securityContext:
        runAsNonRoot: true
        runAsUser: 10001
        fsGroup: 10001
      terminationGracePeriodSeconds: 20
      containers:
        - name: seaway-server
          image: seaway:latest
          # (the image's entry point adds --data-dir /var/lib/seaway --metrics-listen 0.0.0.0:9464)
          args: [--listen, "0.0.0.0:50051", --token-file, /etc/seaway/token, --workers, "2",
                 --queue, "16", --table-memory-gib, "12"]
          ports:
            - {name: grpc, containerPort: 50051}
            - {name: metrics, containerPort: 9464}
          readinessProbe:
            grpc: {port: 50051}
            periodSeconds: 5
          livenessProbe:
            grpc: {port: 50051}
            initialDelaySeconds: 10
            periodSeconds: 20
            failureThreshold: 3
          resources:
            requests: {cpu: "2", memory: 4Gi}
            limits: {memory: 16Gi}
          volumeMounts:
            - {name: data, mountPath: /var/lib/seaway}
            - {name: token, mountPath: /etc/seaway, readOnly: true}
          securityContext:
            allowPrivilegeEscalation: false
            readOnlyRootFilesystem: true
      volumes:
        - name: token
          secret: {secretName: seaway-token}
  volumeClaimTemplates:
    - metadata:
        name: data
      spec:
        accessModes: [ReadWriteOnce]
        resources:
          requests: {storage: 50Gi}
---
apiVersion: apps/v1
kind: Deployment
metadata:
  name: seaway-proxy
spec:
  replicas: 1
  selector:
    matchLabels: {app: seaway-proxy}
  template:
    metadata:
      labels: {app: seaway-proxy}
    spec:
      containers:
        - name: nginx
          image: seaway-proxy:latest   # deploy/nginx/Dockerfile (Debian's nginx + seaway.conf)
          ports:
            - {name: grpc, containerPort: 50051}
          readinessProbe:
            tcpSocket: {port: 50051}
            periodSeconds: 5
---
apiVersion: v1
kind: Service
metadata:
  name: seaway-proxy
spec:
  selector: {app: seaway-proxy}
  ports:
    - {name: grpc, port: 50051, targetPort: grpc}
