#!/usr/bin/env bash
# Regenerates data/golden/default: the CPU reference's frames of every frame case of data/suites/default.json
# (docs/conformance.md, "Golden sets"). Run after an intended change of the reference's output, then review
# the images. Usage: data/golden/regenerate.sh PATH/TO/pvtc
set -eu
pvtc=$(realpath "${1:?usage: regenerate.sh PATH/TO/pvtc}")
here=$(cd "$(dirname "$0")" && pwd)
tmp=$(mktemp -d "$here/.default.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
PVTC_SUITE_DIR="$here/../suites" "$pvtc" golden generate --suite default -o "$tmp"
"$pvtc" golden check "$tmp"
rm -rf "$here/default"
chmod 755 "$tmp"
mv "$tmp" "$here/default"
trap - EXIT
