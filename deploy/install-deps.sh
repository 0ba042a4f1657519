#!/usr/bin/env bash
# Installs every Debian package that crashsweep's build, tests and services need.
# Safe to run twice: apt-get skips what is already installed. Run as root (or with sudo).
set -euo pipefail

packages=(
  build-essential cmake pkg-config ninja-build
  # physics, transport, numerics
  libode-dev
  cyclonedds-dev cyclonedds-tools
  libsundials-dev
  libeigen3-dev
  # designs of experiments: Sobol sequences (boost::random::sobol), normal quantiles (boost::math)
  libboost-dev
  # command line, configuration, output
  libcli11-dev libtomlplusplus-dev nlohmann-json3-dev libspdlog-dev libfmt-dev
  # store
  libsqlite3-dev sqlite3
  # the pool secret: HMAC-SHA256 of every sample (libcrypto)
  libssl-dev
  # tests and benchmarks
  libgtest-dev libgmock-dev libbenchmark-dev
  # the JUnit reports validated against their schema (xmllint)
  libxml2-utils
  # crashsweep report: three.js for its 3-D replay (built into the program), and the browser
  # that tests the pages (headless Chromium driven through chromedriver)
  libjs-three chromium chromium-driver
  # the package test (cpack's .deb, its units verified) and the multihost test (network
  # namespaces, a bridge, ping between them)
  dpkg-dev systemd iproute2 iputils-ping
  # the Slurm batch script's test: a single-node Slurm of the test's own
  slurm-wlm
  # style checks; a compiler cache for repeated builds; clang with libFuzzer for the fuzz targets
  clang-format clang-tidy ccache clang
  # scripts (run-clang-tidy, the thesis comparison; the deployment check reads YAML)
  python3 python3-yaml
)

sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then
  sudo_cmd=(sudo)
fi

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ "${#missing[@]}" -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages already installed" >&2
  exit 0
fi

echo "install-deps: installing ${missing[*]}" >&2
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -q
"${sudo_cmd[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
