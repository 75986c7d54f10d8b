#!/usr/bin/env bash
# Installs the Debian packages Causeway builds with, when any is missing.
# Runs as root (CI, fresh machines) or through sudo.
set -euo pipefail
packages=(cmake ninja-build g++ libeigen3-dev libsundials-dev libsuitesparse-dev libyaml-cpp-dev
          googletest libgtest-dev libcli11-dev libfmt-dev ngspice python3)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then exit 0; fi
echo "setup: installing ${missing[*]}"
sudo_cmd=()
[ "$(id -u)" -ne 0 ] && sudo_cmd=(sudo)
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
