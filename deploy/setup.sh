#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Installs every Debian 12 package the project needs to build, test and run. Idempotent; run as root
# (or it re-runs itself through sudo).
set -euo pipefail

packages=(
  # Toolchain
  build-essential cmake ninja-build pkg-config git
  # Static analysis in CI (.ci/clang_tidy.sh): clang-tidy and its run-clang-tidy
  clang-tidy
  # Core libraries
  libeigen3-dev libyaml-cpp-dev
  # Command lines and JSON (hrvo-ctl)
  libcli11-dev nlohmann-json3-dev
  # Logging (hrvo::log): spdlog 1.10 on the external fmt
  libspdlog-dev libfmt-dev
  # Tests and benchmarks
  libgtest-dev libgmock-dev googletest libbenchmark-dev
  # Fuzzing (tests/fuzz/run_fuzzers.sh): clang and its libFuzzer runtime
  clang libclang-rt-14-dev
  # DDS: Fast DDS 2.9, its code generator and tools (fastdds CLI, fast-discovery-server)
  libfastrtps-dev libfastcdr-dev fastddsgen fastdds-tools
  # Interoperability tests (tests/integration/interop): Cyclone DDS 0.10 and its idlc
  cyclonedds-dev cyclonedds-tools
  # Vision: camera frames, rendering, AprilTag detection
  libopencv-dev libapriltag-dev
  # Serial links, lab deployment and its tests
  iproute2 procps systemd openssl
  # The containerized lab (deploy/container): rootful podman with runc; catatonit for the pod
  # that holds a lab's network
  podman runc catatonit
)

if [ "$(id -u)" -ne 0 ]; then
  exec sudo --preserve-env=DEBIAN_FRONTEND "$0" "$@"
fi

export DEBIAN_FRONTEND=noninteractive
missing=()
for package in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q 'install ok installed' || missing+=("$package")
done
if [ "${#missing[@]}" -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages already installed"
  exit 0
fi
echo "setup: installing ${missing[*]}"
apt-get update
apt-get install -y --no-install-recommends "${missing[@]}"
echo "setup: done"
