#!/usr/bin/env bash
# Installs every Debian package the project uses and builds it into build/.
# Idempotent: a second run only rebuilds what changed.
#   scripts/setup.sh            release build (build/bin/herbert)
#   HERBERT_WERROR=ON scripts/setup.sh   warnings as errors (the test build)
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$here"

mapfile -t packages < <(grep -v '^\s*#' scripts/packages.txt | grep -v '^\s*$')
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  sudo_cmd=()
  [ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
  echo "setup: installing ${missing[*]}"
  "${sudo_cmd[@]}" apt-get update
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y --no-install-recommends "${missing[@]}"
fi

cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DHERBERT_WERROR="${HERBERT_WERROR:-OFF}" >/dev/null
cmake --build build -j "$(nproc)"
