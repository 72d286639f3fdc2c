#!/usr/bin/env bash
# The thesis's player tests (SPEC §10) on this machine, written as a Markdown table into docs/bench-player.md:
#   1. fps and the per-stage breakdown of raw, PVTC and E-PVTC, each with and without LZO, on vortex 128³ and
#      jet 104×129×129, serial vs threaded pipeline, cold cache, 256×256, slices = the volume's diagonal;
#   2. the data path alone (pvtc play --no-render: load + upload of every step), cold cache;
#   3. the peak RSS of playing T and 4T steps (/usr/bin/time -v).
# Usage: bench/play.sh PVTC_BINARY [STEPS] [OUT.md]   (STEPS default 12: the thesis plays 98 and 150)
set -euo pipefail
pvtc=$(realpath "$1")
steps=${2:-12}
out=${3:-$(dirname "$0")/../docs/bench-player.md}
out=$(realpath -m "$out")
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
cd "$dir"

declare -A size=([vortex]=128x128x128 [jet]=104x129x129)
for d in vortex jet; do
  "$pvtc" generate $d --size ${size[$d]} --steps "$steps" -o $d.nrrd > /dev/null
  for f in raw pvtc epvtc; do
    for l in none fast; do
      "$pvtc" encode $d.nrrd -f $f --quality fast --lzo $l -o $d-$f-$l.pvtc > /dev/null
    done
  done
done
"$pvtc" generate vortex --steps $((4 * steps)) -o v4.nrrd > /dev/null
for f in raw pvtc; do "$pvtc" encode v4.nrrd -f $f --quality fast --lzo fast -o v4-$f.pvtc > /dev/null; done

field() {  # field JSON EXPR: a value of the statistics, formatted
  python3 -c "import json,sys; s=json.load(open(sys.argv[1])); print($2)" "$1"
}

{
  echo "# Player benchmark (bench/play.sh)"
  echo
  echo "Machine: $(nproc)-core x86-64 VM, $("$pvtc" gpuinfo 2>/dev/null | sed -n 's/^renderer: *//p'), loaded by other"
  echo "builds while measured (load average $(cut -d' ' -f1-3 /proc/loadavg)): timings are noisy, compare medians and ratios."
  echo "Data: synthetic analogues, $steps steps each (the thesis: vortex 98, jet 150), encoded with"
  echo "\`pvtc encode -f FORMAT --quality fast --lzo none|fast\`. Run: \`bench/play.sh build/cli/pvtc $steps\`, $(date -u +%F)."
  echo
  echo "## Frames (cold cache, 256×256, slices = diagonal)"
  echo
  echo "\`pvtc play FILE --cache cold --pipeline serial|threaded --json s.json\`; per frame means in ms; load = (read +"
  echo "decompress) per frame spread over the 2 loader threads (threaded) or done in line (serial)."
  echo
  echo "| data | format | LZO | file MiB | pipeline | fps mean | fps median | fps worst | load | wait | upload | render | frame | efficiency |"
  echo "|---|---|---|---:|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|"
  for d in vortex jet; do
    for f in raw pvtc epvtc; do
      for l in none fast; do
        for p in serial threaded; do
          "$pvtc" play $d-$f-$l.pvtc --cache cold --pipeline $p --json s.json > /dev/null
          echo "| $d | $f | $l | $(field s.json "'%.2f' % (s['stored_bytes'] and __import__('os').path.getsize('$d-$f-$l.pvtc')/2**20)") | $p | $(field s.json "'%.2f | %.2f | %.2f | %.2f | %.2f | %.2f | %.1f | %.1f | %.2f' % (s['fps']['mean'], s['fps']['median'], s['fps']['worst'], s['per_frame_ms']['load'], s['per_frame_ms']['wait'], s['per_frame_ms']['upload'], s['per_frame_ms']['render'], s['per_frame_ms']['frame'], s['pipeline_efficiency'])") |"
        done
      done
    done
  done
  echo
  echo "## The data path alone (cold cache): load + upload per step"
  echo
  echo "\`pvtc play FILE --no-render --cache cold --pipeline serial|threaded --json s.json\`, run 3 times, the median of"
  echo "the total time over T; speed-up = raw's time per step ÷ this one's (same data set, same pipeline)."
  echo
  echo "| data | format | LZO | pipeline | read ms/group | decompress ms/group | upload ms/group | ms per step | speed-up vs raw (same LZO) | vs raw without LZO |"
  echo "|---|---|---|---|---:|---:|---:|---:|---:|---:|"
  declare -A per_step
  for d in vortex jet; do
    for p in serial threaded; do
      for f in raw pvtc epvtc; do
        for l in none fast; do
          times=()
          for r in 1 2 3; do
            "$pvtc" play $d-$f-$l.pvtc --no-render --cache cold --pipeline $p --json s$r.json > /dev/null
            times+=("$(field s$r.json "s['total_ms'] / s['steps']")")
          done
          med=$(printf '%s\n' "${times[@]}" | sort -g | sed -n 2p)
          per_step[$d-$f-$l-$p]=$med
          raw_same=${per_step[$d-raw-$l-$p]}
          raw_none=${per_step[$d-raw-none-$p]}
          echo "| $d | $f | $l | $p | $(field s2.json "'%.2f | %.2f | %.2f' % (s['per_upload_ms']['read'], s['per_upload_ms']['decompress'], s['per_frame_ms']['upload'] * s['frames'] / s['uploads'])") | $(printf '%.2f' "$med") | $(python3 -c "print('%.2f×' % ($raw_same / $med))") | $(python3 -c "print('%.2f×' % ($raw_none / $med))") |"
        done
      done
    done
  done
  echo
  echo "## Peak RSS, T = $steps vs 4T = $((4 * steps)) steps (vortex 128³, LZO fast)"
  echo
  echo "\`/usr/bin/time -v pvtc play FILE --size 64x64 --slices 32\` (threaded, 2 loaders, ring of 4), maximum resident set size."
  echo
  echo "| format | RSS T (MiB) | RSS 4T (MiB) | 4T ÷ T | peak staging T / 4T (MiB) |"
  echo "|---|---:|---:|---:|---:|"
  for f in raw pvtc; do
    /usr/bin/time -v "$pvtc" play vortex-$f-fast.pvtc --size 64x64 --slices 32 --json t1.json > /dev/null 2> t1.txt
    /usr/bin/time -v "$pvtc" play v4-$f.pvtc --size 64x64 --slices 32 --json t4.json > /dev/null 2> t4.txt
    r1=$(sed -n 's/.*Maximum resident set size (kbytes): //p' t1.txt)
    r4=$(sed -n 's/.*Maximum resident set size (kbytes): //p' t4.txt)
    echo "| $f | $(python3 -c "print('%.1f | %.1f | %.3f' % ($r1/1024, $r4/1024, $r4/$r1))") | $(field t1.json "'%.1f' % (s['peak_staging_bytes']/2**20)") / $(field t4.json "'%.1f' % (s['peak_staging_bytes']/2**20)") |"
  done
} > table.md
mv table.md "$out.tmp" && mv "$out.tmp" "$out"
echo "wrote $out"
