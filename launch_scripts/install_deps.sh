#!/usr/bin/env bash
# Installs every Debian 12 package that rigorpush's build, tests and tools
# need, skipping what is already present. Safe to run again.
set -euo pipefail

packages=(
  build-essential cmake
  libfastrtps-dev libfastcdr-dev fastddsgen fastdds-tools
  libbox2d-dev libompl-dev libboost-filesystem-dev libboost-system-dev
  libeigen3-dev libgtest-dev libbenchmark-dev
  libyaml-cpp-dev libcli11-dev nlohmann-json3-dev libspdlog-dev
  python3 procps tshark iproute2 openssl gdb
  zlib1g-dev libzstd-dev libwebsocketpp-dev libasio-dev chromium
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install_deps: all ${#packages[@]} packages present"
  exit 0
fi

sudo=""
if [ "$(id -u)" -ne 0 ]; then
  sudo="sudo"
fi
echo "install_deps: installing ${missing[*]}"
$sudo apt-get update
$sudo env DEBIAN_FRONTEND=noninteractive apt-get install -y "${missing[@]}"
