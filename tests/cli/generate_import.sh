#!/usr/bin/env bash
# End to end: pvtc generate (list, determinism, sizes, --float, --scale) and pvtc import (raw of several
# types and byte orders, NRRD, sequences), checking the NRRD headers and voxel bytes written, and the exit
# statuses of bad options (64) and bad or missing files (4).
set -euo pipefail
source "$(dirname "$0")/lib.sh" "$@"
has() {  # has FILE TEXT: the file's NRRD header holds TEXT
  head -c 2000 "$1" | grep -a -q -- "$2" || fail "$1 lacks '$2': $(head -c 600 "$1" | tr -d '\0')"
}
data_of() {  # data_of FILE BYTES: the last BYTES bytes (the voxels of an attached raw NRRD)
  tail -c "$2" "$1"
}

# --list: every data set with its defaults.
expect_status 0 "$pvtc" generate --list
for row in "vortex *128x128x128 *98" "jet *104x129x129 *150" "head *256x256x256 *1" "marschner-lobb *41x41x41 *1"; do
  grep -q "^$row " out.txt || fail "generate --list lacks '$row': $(cat out.txt)"
done

# Defaults of a small data set; the uint8 NRRD is 3D for one step.
expect_status 0 "$pvtc" generate marschner-lobb -o ml.nrrd
has ml.nrrd "^NRRD000"
has ml.nrrd "type: unsigned char"
has ml.nrrd "dimension: 3"
has ml.nrrd "sizes: 41 41 41"
has ml.nrrd "pvtc_range_min:="

# Determinism: same seed, same bytes; another seed, other bytes. Size and steps honoured.
small=(--size 16x12x8 --steps 5)
"$pvtc" generate vortex "${small[@]}" --seed 3 -o v3.nrrd > /dev/null
"$pvtc" generate vortex "${small[@]}" --seed 3 -o v3b.nrrd > /dev/null
"$pvtc" generate vortex "${small[@]}" --seed 4 -o v4.nrrd > /dev/null
cmp -s v3.nrrd v3b.nrrd || fail "the same seed gave different files"
cmp -s v3.nrrd v4.nrrd && fail "different seeds gave the same file"
has v3.nrrd "dimension: 4"
has v3.nrrd "sizes: 16 12 8 5"

# --float keeps float voxels; --scale resamples.
"$pvtc" generate jet "${small[@]}" --float -o jf.nrrd > /dev/null
has jf.nrrd "type: float"
has jf.nrrd "sizes: 16 12 8 5"
[[ $(stat -c %s jf.nrrd) -gt $((16 * 12 * 8 * 5 * 4)) ]] || fail "jf.nrrd is too small for its float voxels"
"$pvtc" generate head --size 8x8x8 --scale 2 -o h2.nrrd > /dev/null
has h2.nrrd "sizes: 16 16 16"

# Bad options are usage errors.
expect_status 64 "$pvtc" generate nonesuch -o x.nrrd
grep -q "unknown data set 'nonesuch'" err.txt || fail "unknown data set message: $(cat err.txt)"
expect_status 64 "$pvtc" generate vortex --size 12x0x4 -o x.nrrd
expect_status 64 "$pvtc" generate vortex --scale -1 -o x.nrrd
[[ -e x.nrrd ]] && fail "a failed generate left x.nrrd behind"

# Import of uint8 raw (two steps): 8-bit voxels are kept as they are.
voxels=$((4 * 3 * 2))
(set +o pipefail; yes 'pvtc import test 0123456789' | head -c $((voxels * 2)) > in.raw)
expect_status 0 "$pvtc" import in.raw --raw-size 4x3x2 --raw-steps 2 --spacing 1,1,2.5 -o a.nrrd
has a.nrrd "sizes: 4 3 2 2"
has a.nrrd "spacings: 1 1 2.5"
data_of a.nrrd $((voxels * 2)) | cmp -s - in.raw || fail "import changed 8-bit voxels"
# NRRD to NRRD keeps the voxels too (and the spacing).
expect_status 0 "$pvtc" import a.nrrd -o b.nrrd
has b.nrrd "spacings: 1 1 2.5"
data_of b.nrrd $((voxels * 2)) | cmp -s - in.raw || fail "NRRD import changed the voxels"
# A generated file imports to the same voxels.
expect_status 0 "$pvtc" import ml.nrrd -o ml2.nrrd
data_of ml2.nrrd $((41 * 41 * 41)) | cmp -s - <(data_of ml.nrrd $((41 * 41 * 41))) || fail "ml round trip"

# Big-endian int16 raw: 1..4 normalise to 0, 85, 170, 255 and the range is reported.
printf '\x00\x01\x00\x02\x00\x03\x00\x04' > be.raw
expect_status 0 "$pvtc" import be.raw --raw-size 2x2x1 --raw-type int16 --raw-endian big -o be.nrrd
grep -q "range 1 .. 4" out.txt || fail "be.raw range: $(cat out.txt)"
[[ $(data_of be.nrrd 4 | od -An -tu1 | tr -s ' ') == " 0 85 170 255" ]] || fail "be.raw codes: $(data_of be.nrrd 4 | od -An -tu1)"
has be.nrrd "pvtc_source_type:=int16"
# ... and float32 with --float keeps the values.
printf '\x00\x00\x80\x3f\x00\x00\x00\xc0' > f.raw   # 1.0, -2.0 little-endian
expect_status 0 "$pvtc" import f.raw --raw-size 2x1x1 --raw-type float32 --float -o f.nrrd
data_of f.nrrd 8 | cmp -s - f.raw || fail "float import changed the values"

# A directory of one-step files, natural order, is a sequence; one odd-sized file names itself.
mkdir seq
for i in 1 2 10; do "$pvtc" generate head --size 8x8x8 --seed $i -o seq/s$i.nrrd > /dev/null; done
expect_status 0 "$pvtc" import seq -o seq.nrrd
has seq.nrrd "sizes: 8 8 8 3"
"$pvtc" import 'seq/s%d.nrrd' -o pattern.nrrd > /dev/null
cmp -s seq.nrrd pattern.nrrd && fail "a pattern from 1 should stop at the gap after s2 (2 steps, not 3)"
has pattern.nrrd "sizes: 8 8 8 2"
"$pvtc" generate head --size 8x9x8 -o seq/s3.nrrd > /dev/null
expect_status 4 "$pvtc" import seq -o bad.nrrd
grep -q "s3.nrrd" err.txt || fail "the odd file is not named: $(cat err.txt)"

# File errors exit 4 and name the file; usage errors exit 64.
expect_status 4 "$pvtc" import missing.nrrd -o x.nrrd
grep -q "missing.nrrd" err.txt || fail "missing file message: $(cat err.txt)"
head -c 20 in.raw > short.raw
expect_status 4 "$pvtc" import short.raw --raw-size 4x3x2 -o x.nrrd
grep -q "short.raw.*needs 24 bytes, the file holds 20" err.txt || fail "short raw message: $(cat err.txt)"
expect_status 64 "$pvtc" import in.raw -o x.nrrd   # a .raw file needs its layout
grep -q "raw-size" err.txt || fail "raw without a layout: $(cat err.txt)"
expect_status 64 "$pvtc" import in.raw --raw-type int16 -o x.nrrd
printf 'NRRD0004\ntype: uchar\ndimension: 3\nsizes: 4 4 4\nencoding: raw\n\n0123' > lies.nrrd
expect_status 4 "$pvtc" import lies.nrrd -o x.nrrd
grep -q "lies.nrrd.*64 bytes of data, the file holds 4" err.txt || fail "lying header message: $(cat err.txt)"
[[ ! -e x.nrrd ]] || fail "failed imports left x.nrrd behind"
echo "generate_import: all checks passed"
