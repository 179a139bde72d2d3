# hrvo-ctl: the operator's tool of the lab deployment (installed as /etc/hrvo/ctl/ctl.yaml).
# Secured by default: the `operator` identity of the lab's security directory may write Goal and
# EmergencyStop and read every topic (deploy/security/hrvo-security add-operator DIR). The
# HRVO_DDS_* variables of /etc/hrvo/hrvo.env override this, as for every service.
dds:
  profiles_file: ../dds/hrvo_qos.xml   # relative to this file
  profile: hrvo_default
  domain_id: 0
  security:
    enabled: true
    dir: ../security                   # /etc/hrvo/security
    identity: operator
