# The lab deployment in containers, for `podman kube play` (podman's own multi-container
# description; Debian 12's podman-compose 1.0.3 cannot run host-network services). One pod on
# the camera machine: localization and the bridge (it has the camera and the Bluetooth links)
# and one agent per robot. An agent may as well run on another machine of the lab network: play
# there a copy that keeps only its agent container.
#
#   export CONTAINERS_CONF=$PWD/deploy/container/containers.conf
#   export CONTAINERS_STORAGE_CONF=$PWD/deploy/container/storage.conf
#   deploy/container/hrvo-container build            # the images, on each machine
#   podman kube play deploy/container/lab.kube.yaml
#   podman kube down deploy/container/lab.kube.yaml
#
# Settings: the host's /etc/hrvo, read-only, as `cmake --install` lays it out (the systemd
# units read the same files: deploy/systemd/README.md); the DDS domain and profile are those of
# the YAML files' dds sections. Host network and host IPC: DDS discovery on the lab network as
# the systemd services do, and Fast DDS shared memory with every participant of this machine.
# The simulated lab runs with hrvo-lab instead (see README.md beside this file).
apiVersion: v1
kind: Pod
metadata:
  name: hrvo-lab
  labels:
    app: hrvo-lab
spec:
  hostNetwork: true
  hostIPC: true
  restartPolicy: OnFailure
  securityContext:
    supplementalGroups: [20, 44]   # dialout (rfcomm), video (camera)
  volumes:
    - name: settings
      hostPath: {path: /etc/hrvo, type: Directory}
    - name: camera
      hostPath: {path: /dev/video0, type: CharDevice}
    # One per robot link named in bridge.yaml (rfcomm bind N <address> 1 on the host).
    - name: rfcomm0
      hostPath: {path: /dev/rfcomm0, type: CharDevice}
    - name: rfcomm1
      hostPath: {path: /dev/rfcomm1, type: CharDevice}
  containers:
    - name: localization
      image: localhost/hrvo-localization:latest
      args: ["--config", "/etc/hrvo/localization/localization.yaml"]
      volumeMounts:
        - {name: settings, mountPath: /etc/hrvo, readOnly: true}
        - {name: camera, mountPath: /dev/video0}
    - name: bridge
      image: localhost/hrvo-bridge:latest
      args: ["--config", "/etc/hrvo/bridge/bridge.yaml"]
      volumeMounts:
        - {name: settings, mountPath: /etc/hrvo, readOnly: true}
        - {name: rfcomm0, mountPath: /dev/rfcomm0}
        - {name: rfcomm1, mountPath: /dev/rfcomm1}
    - name: agent-1
      image: localhost/hrvo-agent:latest
      args: ["--robot-id", "1", "--config", "/etc/hrvo/agent/agent.yaml"]
      volumeMounts:
        - {name: settings, mountPath: /etc/hrvo, readOnly: true}
    - name: agent-2
      image: localhost/hrvo-agent:latest
      args: ["--robot-id", "2", "--config", "/etc/hrvo/agent/agent.yaml"]
      volumeMounts:
        - {name: settings, mountPath: /etc/hrvo, readOnly: true}
