# A dispersion study (campaign C8) as a Kubernetes Indexed Job: pod K of N runs shard K/N
# (the completion index) into a shared volume; a second Job merges the shards once the first
# has completed (docs/dispersion.md).
#
#   kubectl apply -f examples/deploy/kubernetes/dispersion-job.yaml
#   kubectl wait --for=condition=complete job/rollout-dispersion --timeout=24h
#   kubectl create job rollout-dispersion-merge --from=cronjob/rollout-dispersion-merge
#
# The image must contain the `rollout` binary (e.g. built with
# `cargo install --path crates/rollout-cli`); the volume claim must be ReadWriteMany. A pod that
# is evicted and restarted reruns its shard into the same folder and resumes from its
# checkpoints (backoffLimitPerIndex retries only the failed index).
apiVersion: v1
kind: ConfigMap
metadata:
  name: rollout-dispersion
data:
  SHARDS: "64"
  # Empty: the embedded default study; otherwise a spec path on the volume.
  SPEC: ""
---
apiVersion: batch/v1
kind: Job
metadata:
  name: rollout-dispersion
spec:
  completionMode: Indexed
  completions: 64        # = SHARDS
  parallelism: 64
  backoffLimitPerIndex: 3
  template:
    spec:
      restartPolicy: Never
      containers:
        - name: shard
          image: rollout:latest
          envFrom:
            - configMapRef:
                name: rollout-dispersion
          command: ["/bin/sh", "-c"]
          args:
            - >-
              K=${JOB_COMPLETION_INDEX};
              exec rollout campaign dispersion ${SPEC:+--spec "$SPEC"}
              --shard "$K/$SHARDS" --threads 1 --out "/study/shard-$K"
          resources:
            requests: { cpu: "1", memory: "256Mi" }
            limits: { cpu: "1", memory: "512Mi" }
          volumeMounts:
            - { name: study, mountPath: /study }
      volumes:
        - name: study
          persistentVolumeClaim:
            claimName: rollout-dispersion-study
---
# The merge, kept as a suspended CronJob template so it can be started by hand (or by a
# workflow engine) after the Indexed Job completes.
apiVersion: batch/v1
kind: CronJob
metadata:
  name: rollout-dispersion-merge
spec:
  schedule: "0 0 31 2 *"   # never on its own
  suspend: true
  jobTemplate:
    spec:
      backoffLimit: 1
      template:
        spec:
          restartPolicy: Never
          containers:
            - name: merge
              image: rollout:latest
              envFrom:
                - configMapRef:
                    name: rollout-dispersion
              command: ["/bin/sh", "-c"]
              args:
                - >-
                  dirs=""; K=0;
                  while [ "$K" -lt "$SHARDS" ]; do dirs="$dirs /study/shard-$K"; K=$((K+1)); done;
                  exec rollout campaign merge $dirs --out /study/merged
              volumeMounts:
                - { name: study, mountPath: /study }
          volumes:
            - name: study
              persistentVolumeClaim:
                claimName: rollout-dispersion-study
