#!/usr/bin/env bash
# Installs the missing Debian packages (scripts/packages.txt), configures and builds into build/.
# Idempotent: with everything installed and nothing changed it only re-runs the (ccache-backed) build.
# Environment: PVTC_BUILD_DIR (default build), PVTC_BUILD_TYPE (default RelWithDebInfo), PVTC_JOBS.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${PVTC_BUILD_DIR:-$root/build}

missing=()
while read -r pkg; do
  [[ -z $pkg || $pkg == \#* ]] && continue
  dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed" || missing+=("$pkg")
done <"$root/scripts/packages.txt"
if ((${#missing[@]})); then
  echo "setup: installing ${#missing[@]} Debian packages: ${missing[*]}" >&2
  sudo_cmd=()
  [[ $(id -u) -ne 0 ]] && sudo_cmd=(sudo)
  "${sudo_cmd[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >&2
fi

# ccache: hash paths relative to the checkout and ignore the working directory, so a fresh clone elsewhere
# (CI, a second checkout) reuses the cache instead of rebuilding from nothing.
export CCACHE_BASEDIR="$root" CCACHE_NOHASHDIR=true
if [[ ! -f $build/CMakeCache.txt ]]; then
  cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE="${PVTC_BUILD_TYPE:-RelWithDebInfo}" >&2
fi
cmake --build "$build" -j "${PVTC_JOBS:-$(nproc)}" >&2
