#!/usr/bin/env bash
# Installs the Debian 12 packages the project builds and tests with; does nothing when all are present.
set -euo pipefail

packages=(
  build-essential cmake pkg-config git
  libeigen3-dev libceres-dev libsundials-dev libgtest-dev libbenchmark-dev
  nlohmann-json3-dev libmatio-dev libcli11-dev libfast-float-dev libyaml-cpp-dev libboost-dev
  libplplot-dev plplot-driver-cairo libfftw3-dev
  chromium time python3 bc
  clang-14 libclang-rt-14-dev clang-format-14 clang-tidy-14
  librosbag-storage-dev libsensor-msgs-dev pluginlib-dev librcpputils-dev libsqlite3-dev libzstd-dev liblz4-dev
  zlib1g-dev libdeflate-dev libbz2-dev zstd python3-rosbag python3-sensor-msgs python3-yaml
  pybind11-dev python3-dev python3-numpy python3-pytest python3-dask python3-distributed
)
# The MCAP test fixtures are written with npm's @mcap/core: Debian's nodejs and npm only where no node/npm is on
# the machine (an image's own Node.js, e.g. NodeSource's, conflicts with Debian's npm package).
if ! command -v npm >/dev/null 2>&1; then
  packages+=(nodejs npm)
fi

missing=()
for package in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$package")
  fi
done

if ((${#missing[@]} > 0)); then
  echo "setup: installing ${missing[*]}" >&2
  if [[ $(id -u) -ne 0 ]]; then
    echo "setup: these packages are missing and installing them needs root: ${missing[*]}" >&2
    exit 1
  fi
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi
