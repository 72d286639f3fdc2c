#!/usr/bin/env bash
# The thesis's player tests (SPEC §10) on this machine. Runs `pvtc play` over a matrix and keeps every run's
# JSON statistics in RESULTS; bench/play_report.py turns them into docs/bench-player.md and a plot of the
# per-stage breakdown (docs/bench-player.png).
#   frames:    raw, PVTC, E-PVTC, each with and without LZO (fast), on vortex 128³ and jet 104×129×129 at
#              256×256 and on the vortex 256³ upscale at 512×512; serial and threaded; cold cache;
#              slices = the volume's diagonal; FRAME_STEPS steps (llvmpipe renders slowly).
#   data path: `pvtc play --no-render` (load + upload of every step), cold cache, PATH_RUNS runs each, over
#              the thesis's step counts (vortex 98, jet 150; 256³: PATH_STEPS_256), with cached reads after
#              posix_fadvise(DONTNEED) and with direct reads (O_DIRECT).
#   memory:    peak RSS of playing T and 4T steps (/usr/bin/time -v).
# Usage: bench/play.sh PVTC_BINARY [RESULTS_DIR]
#   env: FRAME_STEPS (default 12), FRAME_STEPS_256 (6), PATH_STEPS_VORTEX (98), PATH_STEPS_JET (150),
#        PATH_STEPS_256 (30), PATH_RUNS (5), PATH_IO (default "cached direct"), DATASETS (default "vortex jet
#        vortex256"), PARTS (default "frames path"; the memory runs go with "path" on vortex)
# then:  /usr/bin/python3 bench/play_report.py RESULTS_DIR docs/bench-player.md docs/bench-player.png
set -euo pipefail
pvtc=$(realpath "$1")
results=$(realpath -m "${2:-bench-play-results}")
frame_steps=${FRAME_STEPS:-12}
frame_steps_256=${FRAME_STEPS_256:-6}
datasets=${DATASETS:-vortex jet vortex256}
parts=${PARTS:-frames path}
path_io=${PATH_IO:-cached direct}
path_runs=${PATH_RUNS:-5}
mkdir -p "$results"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"

declare -A gen=([vortex]="vortex --size 128x128x128" [jet]="jet --size 104x129x129"
                [vortex256]="vortex --size 256x256x256")
declare -A view=([vortex]=256x256 [jet]=256x256 [vortex256]=512x512)
declare -A path_steps=([vortex]=${PATH_STEPS_VORTEX:-98} [jet]=${PATH_STEPS_JET:-150}
                       [vortex256]=${PATH_STEPS_256:-30})
declare -A frames_steps=([vortex]=$frame_steps [jet]=$frame_steps [vortex256]=$frame_steps_256)

encode_all() {  # encode_all NAME STEPS: NAME-STEPS-FORMAT-LZO.pvtc for every format and LZO mode
  "$pvtc" generate ${gen[$1]} --steps "$2" -o "$1-$2.nrrd" > /dev/null
  for f in raw pvtc epvtc; do
    for l in none fast; do "$pvtc" encode "$1-$2.nrrd" -f $f --quality fast --lzo $l -o "$1-$2-$f-$l.pvtc" > /dev/null; done
  done
  rm -f "$1-$2.nrrd"
}

{
  echo "date=$(date -u +%FT%TZ)"
  echo "cpus=$(nproc)"
  echo "cpu=$(sed -n 's/^model name\s*: //p' /proc/cpuinfo | head -1)"
  echo "renderer=$("$pvtc" gpuinfo 2>/dev/null | sed -n 's/^renderer: *//p')"
  echo "command=bench/play.sh $1 ${2:-} (FRAME_STEPS=$frame_steps FRAME_STEPS_256=$frame_steps_256 PATH_RUNS=$path_runs PATH_IO='$path_io' DATASETS='$datasets' PARTS='$parts')"
} > "$results/machine.txt"

for d in $datasets; do
  # Frames: the whole (short) animation once per run.
  n=${frames_steps[$d]}
  [[ " $parts " == *" frames "* ]] || n=0
  ((n == 0)) || encode_all "$d" "$n"
  ((n == 0)) || for f in raw pvtc epvtc; do
    for l in none fast; do
      for p in serial threaded; do
        echo "frames $d $f $l $p (load $(cut -d' ' -f1 /proc/loadavg))" >&2
        "$pvtc" play "$d-$n-$f-$l.pvtc" --window off --size "${view[$d]}" --cache cold --pipeline $p \
          --json "$results/frames-$d-$f-$l-$p.json" > /dev/null
      done
    done
  done
  rm -f "$d-$n-"*.pvtc
  [[ " $parts " == *" path "* ]] || continue
  # Data path over the thesis's step counts.
  n=${path_steps[$d]}
  encode_all "$d" "$n"
  # The runs of one (pipeline, io) interleave the formats, so that a slow minute of the VM's disk
  # hits every format alike instead of one.
  for p in serial threaded; do
    for io in $path_io; do
      for r in $(seq "$path_runs"); do
        for f in raw pvtc epvtc; do
          for l in none fast; do
            "$pvtc" play "$d-$n-$f-$l.pvtc" --no-render --cache cold --io $io --pipeline $p \
              --json "$results/path-$d-$f-$l-$p-$io-$r.json" > /dev/null
          done
        done
      done
      echo "path $d $p $io done (load $(cut -d' ' -f1 /proc/loadavg))" >&2
    done
  done
  if [ "$d" = vortex ]; then
    # Memory: T steps against 4T steps of the same size.
    "$pvtc" generate ${gen[$d]} --steps $((4 * n)) -o v4.nrrd > /dev/null
    for f in raw pvtc; do
      "$pvtc" encode v4.nrrd -f $f --quality fast --lzo fast -o v4-$f.pvtc > /dev/null
      /usr/bin/time -v "$pvtc" play "$d-$n-$f-fast.pvtc" --window off --size 64x64 --slices 32 \
        --json "$results/rss-$f-T.json" > /dev/null 2> "$results/rss-$f-T.time"
      /usr/bin/time -v "$pvtc" play v4-$f.pvtc --window off --size 64x64 --slices 32 \
        --json "$results/rss-$f-4T.json" > /dev/null 2> "$results/rss-$f-4T.time"
    done
    rm -f v4.nrrd v4-*.pvtc
  fi
  rm -f "$d-$n-"*.pvtc
done
echo "load_after=$(cut -d' ' -f1-3 /proc/loadavg)" >> "$results/machine.txt"
echo "results in $results" >&2
