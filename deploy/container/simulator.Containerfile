# hrvo-simulator: the test harness's world: simulated robots behind pseudo-terminals and the simulated camera (services/simulator).
# Built by 'hrvo-container build' from a context it assembles out of a build tree: rootfs/ holds
# the binary and every shared library it links, at their Debian paths. No registry is used.
FROM localhost/hrvo-base:latest
COPY rootfs/ /
USER 7100:7100
WORKDIR /tmp
ENTRYPOINT ["/usr/local/bin/hrvo-simulator"]
LABEL org.opencontainers.image.title="hrvo-simulator" \
      org.opencontainers.image.source="deploy/container/simulator.Containerfile"
