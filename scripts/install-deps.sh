#!/usr/bin/env bash
# Installs every Debian 12 package guidescout needs. Idempotent: when all are
# present it only checks (dpkg -s) and returns in well under a second.
set -euo pipefail

packages=(
  build-essential cmake ninja-build ccache pkg-config git
  libfastrtps-dev fastddsgen fastdds-tools
  cyclonedds-dev cyclonedds-tools
  libtorch-dev libopenblas0-serial
  libeigen3-dev libyaml-cpp-dev libfec-dev nlohmann-json3-dev libcivetweb-dev
  libgtest-dev libgmock-dev
  clang libclang-rt-14-dev
  iproute2 openssl slurm-wlm munge
  python3 python3-dev pybind11-dev python3-yaml python3-torch python3-numpy
  chromium fonts-dejavu-core
)

# The web tests' npm clients (tests/web: @mcap/core, @foxglove/ws-protocol, ws, puppeteer-core), exactly as package-lock.json pins
# them, whenever the lock is newer than what is installed. Without node or npm (or the
# registry) those tests skip and say why; nothing else needs them.
web_clients() {
  local web
  web="$(cd "$(dirname "$0")/.." && pwd)/tests/web"
  if ! command -v npm >/dev/null 2>&1; then
    echo "install-deps: npm not found: the MCAP and live view tests will skip (apt-get install nodejs npm)"
  elif [ ! -f "$web/node_modules/.package-lock.json" ] || [ "$web/package-lock.json" -nt "$web/node_modules/.package-lock.json" ]; then
    (cd "$web" && npm ci --no-audit --no-fund --loglevel=error) || echo "install-deps: npm ci failed in tests/web: the MCAP and live view tests will skip"
  fi
}
web_clients

missing=()
for p in "${packages[@]}"; do
  dpkg -s "$p" >/dev/null 2>&1 || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -q
$SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
