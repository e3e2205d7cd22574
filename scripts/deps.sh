#!/usr/bin/env bash
# Installs the Debian 12 packages the project builds and tests with.
# Idempotent: does nothing when everything is already installed.
set -euo pipefail
pkgs=(cmake ninja-build g++ pkg-config
      libxml2-dev nlohmann-json3-dev libcli11-dev libeigen3-dev liblbfgspp-dev
      libgtest-dev libgmock-dev
      libimgui-dev libglfw3-dev libgl-dev libegl-dev libgl1-mesa-dri libegl-mesa0 libosmesa6-dev libstb-dev
      fonts-dejavu-core
      xvfb xauth xdotool imagemagick
      graphviz libstemmer-dev wordnet-base wordnet-dev
      clang-14 libclang-rt-14-dev)
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0
echo "installing: ${missing[*]}"
SUDO=""
[ "$(id -u)" -ne 0 ] && SUDO="sudo"
$SUDO apt-get -o DPkg::Lock::Timeout=600 update -qq
DEBIAN_FRONTEND=noninteractive $SUDO apt-get -o DPkg::Lock::Timeout=600 install -y -qq "${missing[@]}"
