# hrvo-agent: one robot's HRVO agent (services/agent); run one container per robot.
# Built by 'hrvo-container build' from a context it assembles out of a build tree: rootfs/ holds
# the binary and every shared library it links, at their Debian paths. No registry is used.
FROM localhost/hrvo-base:latest
COPY rootfs/ /
USER 7100:7100
WORKDIR /tmp
ENTRYPOINT ["/usr/local/bin/hrvo-agent"]
LABEL org.opencontainers.image.title="hrvo-agent" \
      org.opencontainers.image.source="deploy/container/agent.Containerfile"
