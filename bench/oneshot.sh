#!/usr/bin/env bash
# One-shot commands as a user runs them (issue 15), each a whole process, wall clock, the median of RUNS runs
# taken interleaved (A B A B ...) so that both sides see the same machine, and the median of the rounds' own
# ratios; results for docs/bench-oneshot.md.
#
#   1. `pvtc render --renderer reference` against `--renderer gl` (llvmpipe) on the same file and view, for
#      each data set of DATASETS: 256³ raw, PVTC and E-PVTC at 512×512 with 443 slices, 128³ at 256×256
#      (default slices, 222); the two PNG files must be identical in every run (cmp), else the script stops.
#      `pvtc --version` is timed in the same rounds: the process start-up (dynamic linking) that every
#      command pays before main(); so is `--pixel-loop scalar`, the reference's scalar loop (the model its
#      default packet loop is held to), whose image must be the same. The default, "vortex head", puts a sparse data set (the vortex: most of
#      the volume transparent, skipped) beside a dense one (the CT-like head: little to skip).
#   2. With BASE_PVTC=/path/to/earlier/pvtc: that build's `pvtc render --renderer reference`, `pvtc decode`
#      and `pvtc quality` interleaved with this build's (the outputs compared with cmp), on the vortex.
#
# Usage: [BASE_PVTC=...] [TIMER=spawn|shell] bench/oneshot.sh BUILD_DIR [OUT_DIR] [RUNS] [DATASETS]
# Data: pvtc generate DATASET (3 steps at 256³ and 128³; 30 steps of the vortex at 128³ for decode and
# quality), encoded with pvtc encode -f raw|pvtc|epvtc --quality fast --profile llvmpipe, written once into
# OUT_DIR (the vortex's files are v256-*, v128-*; another data set's are named after it, e.g. head256-*).
set -euo pipefail
BUILD=${1:?usage: bench/oneshot.sh BUILD_DIR [OUT_DIR] [RUNS] [DATASETS]}
OUT=${2:-/tmp/pvtc-oneshot}
RUNS=${3:-5}
DATASETS=${4:-vortex head}
PVTC=$(realpath "$BUILD/cli/pvtc")
PROCESS_TIME=$(realpath "$BUILD/bench/process_time")
mkdir -p "$OUT"
cd "$OUT"

# The files' prefix of data set $1.
prefix() { [ "$1" = vortex ] && echo v || echo "$1"; }

make_data() {
  local d p
  for d in $DATASETS; do
    p=$(prefix "$d")
    [ -f "${p}256.nrrd" ] || "$PVTC" generate "$d" --steps 3 --size 256x256x256 -o "${p}256.nrrd" >/dev/null
    [ -f "${p}128.nrrd" ] || "$PVTC" generate "$d" --steps 3 --size 128x128x128 -o "${p}128.nrrd" >/dev/null
  done
  [ -f v128x30.nrrd ] || "$PVTC" generate vortex --steps 30 -o v128x30.nrrd >/dev/null
  for n in $(for d in $DATASETS; do p=$(prefix "$d"); echo "${p}256 ${p}128"; done) v128x30; do
    for f in raw pvtc epvtc; do
      [ "$n" = v128x30 ] && [ "$f" = raw ] && continue
      [ -f "$n-$f.pvtc" ] || "$PVTC" encode "$n.nrrd" -o "$n-$f.pvtc" -f "$f" --quality fast --profile llvmpipe >/dev/null
    done
  done
}

# "WALL CPU" seconds of one command: wall clock, and user + system CPU time of the process and its threads,
# which the other processes of a shared machine disturb far less. stdout to ${LOG:-last.log}. The process is
# started and timed by bench/process_time (posix_spawn, wait4): a shell's fork and GNU time's own process add
# about 4 ms a run on the project's VM (bench/process_time.cpp). TIMER=shell times it the earlier way, bash's
# $EPOCHREALTIME around /usr/bin/time, for comparison.
TIMER=${TIMER:-spawn}
wall() {
  if [ "$TIMER" = shell ]; then
    local t0=$EPOCHREALTIME
    /usr/bin/time -f "%U %S" -o cpu.t "$@" >"${LOG:-last.log}" 2>last.err ||
      { cat last.err >&2; echo "failed: $*" >&2; exit 1; }
    local t1=$EPOCHREALTIME
    awk -v a="$t0" -v b="$t1" '{ printf "%.3f %.2f\n", b - a, $1 + $2 }' cpu.t
  else
    "$PROCESS_TIME" cpu.t "$@" >"${LOG:-last.log}" 2>last.err ||
      { cat last.err >&2; echo "failed: $*" >&2; exit 1; }
    awk '{ printf "%.4f %.3f\n", $1, $2 }' cpu.t
  fi
}
# The median of column $1 (1: wall, 2: CPU).
median() { awk -v k="$1" '{ print $k }' | sort -g | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }

make_data
echo "# bench/oneshot.sh $BUILD $OUT $RUNS  ($(date -u '+%Y-%m-%d %H:%M UTC'); $(nproc) cores; load: $(cut -d' ' -f1-3 /proc/loadavg))"
echo "# pvtc: $PVTC${BASE_PVTC:+; BASE_PVTC: $BASE_PVTC}; timer: $TIMER"

echo
echo "| case | reference s | gl s | gl / reference | median of round ratios | pvtc --version s | reference CPU s | gl CPU s | scalar loop s | scalar / reference | images |"
echo "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|"
cases=()
for d in $DATASETS; do
  p=$(prefix "$d")
  cases+=("${p}256-raw 512x512 443" "${p}256-pvtc 512x512 443" "${p}256-epvtc 512x512 443"
          "${p}128-raw 256x256 0" "${p}128-pvtc 256x256 0" "${p}128-epvtc 256x256 0")
done
for c in "${cases[@]}"; do
  set -- $c
  file=$1.pvtc size=$2 slices=$3
  view=(--step 0 --rotate 30 20 0 --size "$size")
  [ "$slices" != 0 ] && view+=(--slices "$slices")
  : >ref.t; : >gl.t; : >ver.t; : >scalar.t
  for ((i = 0; i < RUNS; ++i)); do
    wall "$PVTC" render "$file" --renderer reference "${view[@]}" -o ref.png >>ref.t
    wall "$PVTC" render "$file" --renderer gl "${view[@]}" -o gl.png >>gl.t
    wall "$PVTC" --version >>ver.t
    # The reference's scalar pixel loop (the model the packet loop is held to), as the peer of the default.
    wall "$PVTC" render "$file" --renderer reference --pixel-loop scalar "${view[@]}" -o scalar.png >>scalar.t
    cmp -s ref.png gl.png || { echo "$file: the reference and GL images differ" >&2; exit 1; }
    cmp -s scalar.png gl.png || { echo "$file: the scalar loop's and GL images differ" >&2; exit 1; }
  done
  r=$(median 1 <ref.t) g=$(median 1 <gl.t) v=$(median 1 <ver.t) rc=$(median 2 <ref.t) gc=$(median 2 <gl.t)
  sc=$(median 1 <scalar.t) spr=$(paste scalar.t ref.t | awk '{ printf "%.3f\n", $1 / $3 }' | median 1)
  # Each round's gl / reference, then their median: a pair ran seconds apart, so the machine's drift over the
  # whole run (other tenants, clock) cancels in it, which the ratio of the two medians does not promise.
  pr=$(paste ref.t gl.t | awk '{ printf "%.3f\n", $3 / $1 }' | median 1)
  echo "| $1 ${size} $( [ "$slices" = 0 ] && echo "222" || echo "$slices") slices | $r | $g | $(awk -v g="$g" -v r="$r" 'BEGIN { printf "%.1f×", g / r }') | $(printf "%.1f×" "$pr") | $v | $rc | $gc | $sc | $(printf "%.2f×" "$spr") | identical ($RUNS of $RUNS) |"
done
echo "# load after the render cases: $(cut -d' ' -f1-3 /proc/loadavg)"

if [ -n "${BASE_PVTC:-}" ]; then
  echo
  echo "| command | before s | after s | before / after | before CPU s | after CPU s | outputs |"
  echo "|---|---:|---:|---:|---:|---:|---|"
  cmds=("render v256-epvtc.pvtc --renderer reference --step 0 --rotate 30 20 0 --slices 443 --size 512x512 -o OUT.png"
        "render v256-pvtc.pvtc --renderer reference --step 0 --rotate 30 20 0 --slices 443 --size 512x512 -o OUT.png"
        "render v256-raw.pvtc --renderer reference --step 0 --rotate 30 20 0 --slices 443 --size 512x512 -o OUT.png"
        "render v128-epvtc.pvtc --renderer reference --step 0 --rotate 30 20 0 --size 256x256 -o OUT.png"
        "decode v128x30-epvtc.pvtc -o OUT.nrrd"
        "decode v128x30-pvtc.pvtc -o OUT.nrrd"
        "quality v128x30-epvtc.pvtc --original v128x30.nrrd --json"
        "quality v128x30-pvtc.pvtc --original v128x30.nrrd --json")
  for cmd in "${cmds[@]}"; do
    ext=log
    [[ $cmd == *OUT.* ]] && ext=${cmd##*OUT.}
    : >before.t; : >after.t
    for ((i = 0; i < RUNS; ++i)); do
      LOG=before.log wall "$BASE_PVTC" ${cmd//OUT/before} >>before.t
      LOG=after.log wall "$PVTC" ${cmd//OUT/after} >>after.t
    done
    same=identical
    # Images: the same pixels pass even where the PNG encoder changed (the bytes then differ).
    if ! cmp -s "before.$ext" "after.$ext"; then
      same=DIFFER
      [ "$ext" = png ] && "$PVTC" compare "before.$ext" "after.$ext" --fail 0 >/dev/null 2>&1 && same="same pixels"
    fi
    b=$(median 1 <before.t) a=$(median 1 <after.t) bc=$(median 2 <before.t) ac=$(median 2 <after.t)
    echo "| \`pvtc ${cmd//OUT/out}\` | $b | $a | $(awk -v b="$b" -v a="$a" 'BEGIN { printf "%.2f", b / a }') | $bc | $ac | $same |"
  done
  echo "# load at the end: $(cut -d' ' -f1-3 /proc/loadavg)"
fi
