#!/usr/bin/env bash
# Installs every Debian 12 package the project builds, tests and runs with. Run as root (or via sudo).
set -euo pipefail
if [ "$(id -u)" -ne 0 ]; then
  exec sudo "$0" "$@"
fi
export DEBIAN_FRONTEND=noninteractive
apt-get update -q
apt-get install -y -q --no-install-recommends \
  build-essential cmake ninja-build pkg-config ccache python3 \
  libeigen3-dev libopencv-dev libgif-dev \
  libyaml-cpp-dev nlohmann-json3-dev libssl-dev \
  libgtest-dev libgmock-dev libbenchmark-dev \
  libompl-dev libboost-serialization-dev libboost-filesystem-dev libboost-system-dev \
  qt6-base-dev qt6-base-dev-tools qt6-svg-dev qt6-tools-dev qt6-tools-dev-tools qt6-l10n-tools \
  qt6-declarative-dev qt6-datavisualization-dev qt6-serialport-dev \
  qt6-translations-l10n \
  libqcustomplot-dev libqcustomplot2.1-qt6 libgl-dev \
  xvfb xauth libgl1-mesa-dri
# clang and its sanitizer / libFuzzer runtimes: scripts/fuzz.sh (CI), and LLVM's FuzzedDataProvider.h,
# which the ordinary suite's fuzz corpus replay (FuzzCorpus.*) compiles with gcc.
apt-get install -y -q --no-install-recommends clang libclang-rt-14-dev
# The Debian package and the desktop files (tests/app/packaging; scripts/render-icons.sh).
apt-get install -y -q --no-install-recommends \
  dpkg-dev lintian appstream desktop-file-utils shared-mime-info libglib2.0-bin librsvg2-bin

# node-mavlink, the independent MAVLink implementation of the link's interop tests, pinned by
# tests/interop/package-lock.json and installed into build/node (BULLDOZER_NODE_DIR of the tests).
command -v npm > /dev/null || apt-get install -y -q --no-install-recommends nodejs npm
REPO_DIR="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
NODE_DIR="${BULLDOZER_BUILD_DIR:-$REPO_DIR/build}/node"
mkdir -p "$NODE_DIR"
cp "$REPO_DIR/tests/interop/package.json" "$REPO_DIR/tests/interop/package-lock.json" "$NODE_DIR/"
npm ci --prefix "$NODE_DIR" --no-audit --no-fund
