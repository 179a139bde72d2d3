# SPDX-License-Identifier: Apache-2.0
# Lab deployment (README.md): the systemd units, the environment files, the shipped configs and
# scenarios, and the security tool.
#   units   -> <prefix>/${HRVO_INSTALL_SYSTEMD_UNITDIR} (/usr/local/lib/systemd/system is on
#              systemd's search path), component hrvo_systemd
#   hrvo-security -> <prefix>/bin, component hrvo_security
#   configs -> /etc/hrvo for the prefixes /usr/local and /usr, else <prefix>/etc/hrvo (staging),
#              component hrvo_config; an existing file is kept (it holds this lab's edits) and
#              the shipped one is written beside it as <name>.dist (install_configs.cmake).
#              Installed executables look for them there (hrvo::sys::installedConfigDir, the
#              same rule): hrvo-lab reads lab/lab.yaml, which names the templates, QoS profiles
#              and scenarios beside it.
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

# "source|destination relative to the config dir[|text|replacement]", the layout of config/ kept
# so that every YAML's dds.profiles_file (../dds/hrvo_qos.xml) and the lab files' templates
# still resolve.
set(_hrvo_configs
  "${CMAKE_CURRENT_SOURCE_DIR}/hrvo.env|hrvo.env"
  "${CMAKE_CURRENT_SOURCE_DIR}/discovery-server.env|discovery-server.env"
  "${PROJECT_SOURCE_DIR}/config/dds/hrvo_qos.xml|dds/hrvo_qos.xml"
  "${PROJECT_SOURCE_DIR}/config/localization/four_corners.yaml|localization/localization.yaml"
  "${PROJECT_SOURCE_DIR}/config/bridge/bridge.yaml|bridge/bridge.yaml"
  "${PROJECT_SOURCE_DIR}/config/agent/agent.yaml|agent/agent.yaml"
  "${PROJECT_SOURCE_DIR}/config/ctl/ctl.yaml|ctl/ctl.yaml"
  # The simulated lab (hrvo-lab): its lab files, the templates they name and the scenarios. The
  # security tool is the installed one, not the source tree's.
  "${PROJECT_SOURCE_DIR}/config/lab/lab.yaml|lab/lab.yaml|tool: ../../deploy/security/hrvo-security|tool: <bindir>/hrvo-security"
  "${PROJECT_SOURCE_DIR}/config/lab/lab_hd.yaml|lab/lab_hd.yaml"
  "${PROJECT_SOURCE_DIR}/config/simulator/four_corners.yaml|simulator/four_corners.yaml"
  "${PROJECT_SOURCE_DIR}/config/simulator/lab_hd.yaml|simulator/lab_hd.yaml"
  "${PROJECT_SOURCE_DIR}/config/localization/four_corners.yaml|localization/four_corners.yaml")
file(GLOB _hrvo_scenarios CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/config/scenarios/*.yaml)
foreach(_scenario IN LISTS _hrvo_scenarios)
  get_filename_component(_name ${_scenario} NAME)
  list(APPEND _hrvo_configs "${_scenario}|scenarios/${_name}")
endforeach()
install(CODE "set(HRVO_CONFIGS \"${_hrvo_configs}\")
set(HRVO_INSTALL_BINDIR \"${CMAKE_INSTALL_BINDIR}\")
include(\"${CMAKE_CURRENT_SOURCE_DIR}/install_configs.cmake\")"
  COMPONENT hrvo_config)

install(PROGRAMS ${PROJECT_SOURCE_DIR}/deploy/security/hrvo-security
        DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT hrvo_security)
