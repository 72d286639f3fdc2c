#!/usr/bin/env bash
# A damaged file on which a format library stops (GDCM aborts on a DICOM slice cut inside its meta
# header): pvtc encode, import and import --list exit 4 naming the library, its signal and what it said,
# write nothing, and leave no temporary; the rest of the series' case is the same error on every path.
# The parse runs in a child process (io/isolated_read.h); tests/mutation/ runs thousands of such files.
set -euo pipefail
source "$(dirname "$0")/lib.sh" "$@"
samples=$(dirname "$pvtc")/../io/pvtc_io_samples
[[ -x $samples ]] || fail "$samples is missing (built with the io/ folder)"
"$samples" . > /dev/null || fail "pvtc_io_samples failed"
has() { grep -q -- "$2" "$1" || fail "$1 lacks '$2': $(cat "$1")"; }

run 0 encode heart -f pvtc --quality fast -o before.pvtc
cp before.pvtc out.pvtc
truncate -s 160 heart/im0.dcm  # inside the file meta information: GDCM asserts is.good()
export TMPDIR=$PWD/tmp
mkdir tmp
for input in heart heart/im0.dcm; do
  run 4 encode "$input" -f pvtc --quality fast -o out.pvtc
  has err.txt "the DICOM library (GDCM) stopped on this file: SIGABRT"
  has err.txt "Assertion"
  cmp -s before.pvtc out.pvtc || fail "a refused encode changed the earlier out.pvtc"
  run 4 import "$input" -o x.nrrd
  has err.txt "stopped on this file: SIGABRT"
  [[ ! -e x.nrrd ]] || fail "a refused import wrote x.nrrd"
  run 4 import --list "$input"
  has err.txt "stopped on this file: SIGABRT"
done
[[ -z $(ls -A tmp) ]] || fail "left behind in TMPDIR: $(ls -A tmp)"
[[ -z $(ls -A | grep -v -E '^(before.pvtc|out.pvtc|out.txt|err.txt|tmp|heart|smoke|fields.h5|ocean.nc|ocean4.nc|frames.dcm)$') ]] ||
  fail "left behind: $(ls -A)"
# --library-memory: a limit too small for the library's own start names the limit.
run 64 encode frames.dcm --library-memory 0 -o y.pvtc
has err.txt "library-memory"
echo "hostile_input: ok"
