#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Makes sure the Debian 12 packages crawlsim builds with are installed. As root it installs the
# missing ones with apt-get; otherwise it prints the exact apt line and exits 1.
set -euo pipefail
packages=(cmake make g++ libcgal-dev libgmp-dev libmpfr-dev libeigen3-dev libboost-program-options-dev
          nlohmann-json3-dev liburdfdom-dev libcmark-gfm-dev libcmark-gfm-extensions-dev catch2 parallel libxml2-utils clang-14 libclang-rt-14-dev procps pkg-config)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0
if [ "$(id -u)" -ne 0 ]; then
  echo "crawlsim needs these Debian packages: ${missing[*]}" >&2
  echo "install them with:  sudo apt-get update && sudo apt-get install -y ${missing[*]}" >&2
  exit 1
fi
echo "installing ${missing[*]} ..." >&2
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq "${missing[@]}" >/dev/null
