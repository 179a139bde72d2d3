# SPDX-License-Identifier: Apache-2.0
# Lab deployment (README.md): the systemd units, the environment files and the shipped configs.
#   units   -> <prefix>/${HRVO_INSTALL_SYSTEMD_UNITDIR} (/usr/local/lib/systemd/system is on
#              systemd's search path), component hrvo_systemd
#   configs -> /etc/hrvo for the prefixes /usr/local and /usr, else <prefix>/etc/hrvo (staging),
#              component hrvo_config; an existing file is kept (it holds this lab's edits) and
#              the shipped one is written beside it as <name>.dist (install_configs.cmake).
# The units name /usr/local/bin/hrvo-* and /etc/hrvo/...: install with the default prefix.
set(HRVO_INSTALL_SYSTEMD_UNITDIR "lib/systemd/system" CACHE STRING
    "Where the systemd units are installed, relative to the install prefix")

install(FILES
  hrvo-lab.target
  hrvo-localization.service
  hrvo-bridge.service
  hrvo-agent@.service
  hrvo-discovery-server.service
  DESTINATION ${HRVO_INSTALL_SYSTEMD_UNITDIR}
  COMPONENT hrvo_systemd)

# "source|destination relative to the config dir", the layout of config/ kept so that every
# YAML's dds.profiles_file (../dds/hrvo_qos.xml) still resolves.
set(_hrvo_configs
  "${CMAKE_CURRENT_SOURCE_DIR}/hrvo.env|hrvo.env"
  "${CMAKE_CURRENT_SOURCE_DIR}/discovery-server.env|discovery-server.env"
  "${PROJECT_SOURCE_DIR}/config/dds/hrvo_qos.xml|dds/hrvo_qos.xml"
  "${PROJECT_SOURCE_DIR}/config/localization/four_corners.yaml|localization/localization.yaml"
  "${PROJECT_SOURCE_DIR}/config/bridge/bridge.yaml|bridge/bridge.yaml"
  "${PROJECT_SOURCE_DIR}/config/agent/agent.yaml|agent/agent.yaml"
  "${PROJECT_SOURCE_DIR}/config/ctl/ctl.yaml|ctl/ctl.yaml")
install(CODE "set(HRVO_CONFIGS \"${_hrvo_configs}\")
include(\"${CMAKE_CURRENT_SOURCE_DIR}/install_configs.cmake\")"
  COMPONENT hrvo_config)
