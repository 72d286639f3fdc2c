#!/usr/bin/env bash
# Installs the built tree into a temporary prefix and builds a consumer with find_package(pvtc).
set -euo pipefail
build=$1 src=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cmake --install "$build" --prefix "$tmp/prefix" >/dev/null
cmake -S "$src" -B "$tmp/consumer" -G Ninja -DCMAKE_PREFIX_PATH="$tmp/prefix" >/dev/null
cmake --build "$tmp/consumer" >/dev/null
out=$("$tmp/consumer/consumer")
[[ $out == 16 ]] || { echo "consumer printed '$out', expected 16 (E-PVTC block bytes)"; exit 1; }
# The installed pvtc uses the installed modules (util/module.h), not the build tree's.
"$tmp/prefix/bin/pvtc" formats > "$tmp/formats.txt"
grep -q "^ *$tmp/prefix/lib/pvtc/libpvtc_module_nrrd.so$" "$tmp/formats.txt" ||
  { cat "$tmp/formats.txt"; echo "the installed pvtc did not load its own NRRD module"; exit 1; }
echo "installed package found and linked; the installed pvtc loads the installed modules"
