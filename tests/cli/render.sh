#!/usr/bin/env bash
# ctest-labels: gl
# End to end: `pvtc render` through OpenGL and through the CPU reference, with each of its pixel loops,
# writes the same PNG on llvmpipe;
# `--texture vtc` on a driver without GL_NV_texture_compression_vtc fails with status 5 naming the extension
# and leaves no output; vtc with the reference or with a raw file is a usage error (64); an output whose
# directory does not exist fails (4) before rendering.
# Usage: render.sh PATH/TO/pvtc
set -euo pipefail
source "$(dirname "$0")/lib.sh" "$@"
"$pvtc" generate vortex --size 21x18x11 --steps 3 -o v.nrrd >/dev/null
"$pvtc" encode v.nrrd -f epvtc --quality fast -o e.pvtc >/dev/null
"$pvtc" encode v.nrrd -f raw -o r.pvtc >/dev/null
view=(--step 2 --rotate 10 -20 5 --size 40x36)
expect_status 0 "$pvtc" render e.pvtc "${view[@]}" -o gl.png
expect_status 0 "$pvtc" render e.pvtc --renderer reference "${view[@]}" -o ref.png
cmp -s gl.png ref.png || fail "gl and reference PNGs differ"
# Every pixel loop the CPU runs draws the same image (the scalar loop is the model); an unknown one is a usage
# error, one the CPU lacks is refused (exit 5) and leaves no file.
for loop in scalar sse2 avx2; do
  rm -f loop.png
  st=0
  "$pvtc" render e.pvtc --renderer reference --pixel-loop $loop "${view[@]}" -o loop.png 2>err.txt || st=$?
  if [ $st = 5 ]; then
    grep -q "pixel loop does not run on this CPU" err.txt || fail "--pixel-loop $loop refusal: $(cat err.txt)"
    [ ! -e loop.png ] || fail "a refused --pixel-loop $loop left loop.png"
  else
    [ $st = 0 ] || fail "--pixel-loop $loop: exit $st: $(cat err.txt)"
    cmp -s gl.png loop.png || fail "--pixel-loop $loop differs from gl"
  fi
done
expect_status 64 "$pvtc" render e.pvtc --renderer reference --pixel-loop avx512 -o x.png
"$pvtc" gpuinfo > gpuinfo.txt  # a file, not a pipe: grep -q leaving early could end pvtc with SIGPIPE
if grep -q 'GL_NV_texture_compression_vtc *no' gpuinfo.txt; then
  expect_status 5 "$pvtc" render e.pvtc --texture vtc "${view[@]}" -o vtc.png
  grep -q "GL_NV_texture_compression_vtc" err.txt || fail "vtc refusal does not name the extension: $(cat err.txt)"
  [ ! -e vtc.png ] || fail "a refused render left vtc.png"
else
  expect_status 0 "$pvtc" render e.pvtc --texture vtc "${view[@]}" -o vtc.png
fi
# An output that cannot be written is refused before the render, naming the file.
expect_status 4 "$pvtc" render e.pvtc --renderer reference -o no/such/dir/x.png
grep -q "no/such/dir/x.png: cannot be written: no/such/dir is not a directory" err.txt ||
  fail "an unwritable output is not named: $(cat err.txt)"
expect_status 64 "$pvtc" render e.pvtc --texture vtc --renderer reference -o x.png
expect_status 64 "$pvtc" render r.pvtc --texture vtc -o x.png
echo "gl == reference with every pixel loop; --texture vtc refused or rendered as the driver allows; usage errors 64"
