#!/usr/bin/env bash
# End-to-end test of the ASTC formats (issue 26) through the tool: encode -f astc with footprints and step
# counts, info, verify, decode, quality, formats, the KTX export read back by ARM's astcenc tool (an
# independent decoder), and the bad-input messages. Usage: astc.sh PATH/TO/pvtc
# Needs /usr/bin/python3 (JSON, the KTX and NRRD readers of astc_ktx.py) and astcenc (Debian's, 4.2).
set -u
here=$(cd "$(dirname "$0")" && pwd)  # before lib.sh moves to its scratch directory
source "$here/lib.sh" "$@"
require_tools /usr/bin/python3 astcenc
count_failures
ktx() { /usr/bin/python3 "$here/astc_ktx.py" "$@"; }
json() { /usr/bin/python3 -c "import json,sys; d=json.load(open('$1')); print($2)"; }
version() { /usr/bin/python3 -c "import struct; print(struct.unpack_from('<H', open('$1','rb').read(), 4)[0])"; }

# 7 steps of 21x18x7: no footprint divides x or y, 7 steps leave a padded last group of 3 and of 4 steps
run 0 generate vortex --size 21x18x7 --steps 7 -o v.nrrd
run 0 encode v.nrrd -f astc -o a.pvtc
grep -q "astc-5x5-rgba" out.txt || fail "the default astc encoding is not 5x5 with 4 steps: $(cat out.txt)"
run 0 encode v.nrrd -f astc --footprint 4x4 --group-steps 3 --quality fast -o b.pvtc
run 0 encode v.nrrd -f astc --footprint 4x4x4 --group-steps 4 --lzo fast -o c.pvtc
run 0 encode v.nrrd -f pvtc -o p.pvtc
[[ $(version a.pvtc) == 2 && $(version c.pvtc) == 2 ]] || fail "an astc container is not version 2"
[[ $(version p.pvtc) == 1 ]] || fail "a PVTC container is not version 1"

# info: the footprint and steps from the container
run 0 info a.pvtc
grep -q "^blocks      ASTC 5x5, 4 steps per group (in R, G, B, A)" out.txt || fail "info: $(head -4 out.txt)"
grep -q "steps       7 in 2 groups" out.txt || fail "info: 7 steps of 4 are not 2 groups"
run 0 info p.pvtc
grep -q "^blocks" out.txt && fail "info of a PVTC file gained a blocks line"
run 0 info c.pvtc --json
[[ $(json out.txt "d['astc']['footprint'], d['astc']['steps_per_group'], d['format']") == "4x4x4 4 astc-4x4x4-rgba" ]] || fail "info --json: $(json out.txt "d.get('astc')")"
# 4x4x4 blocks of 21x18x7: 6*5*2 blocks of 16 bytes per group
[[ $(json out.txt "d['groups'][0]['decoded_bytes']") == 960 ]] || fail "4x4x4 group size $(json out.txt "d['groups'][0]['decoded_bytes']")"

for f in a b c; do
  run 0 verify $f.pvtc
done

# quality: every real step, a channel summary per packing, sane PSNR, flicker
run 0 quality a.pvtc --original v.nrrd --json
cp out.txt qa.json
[[ $(json qa.json "len(d['steps'])") == 7 ]] || fail "quality reports $(json qa.json "len(d['steps'])") steps, not 7"
[[ $(json qa.json "sorted(d['channels'])") == "['A', 'B', 'G', 'R']" ]] || fail "4-step channels: $(json qa.json "sorted(d['channels'])")"
[[ $(json qa.json "[s['channel'] for s in d['steps']]") == "['R', 'G', 'B', 'A', 'R', 'G', 'B']" ]] || fail "step channels"
[[ $(json qa.json "d['overall']['psnr'] > 30") == True ]] || fail "astc 5x5 PSNR $(json qa.json "d['overall']['psnr']")"
[[ $(json qa.json "'psnr_jitter_db' in d['flicker']") == True ]] || fail "no flicker figure"
run 0 quality b.pvtc --original v.nrrd --json
cp out.txt qb.json
[[ $(json qb.json "sorted(d['channels'])") == "['B', 'G', 'R']" ]] || fail "3-step channels: $(json qb.json "sorted(d['channels'])")"
# 4x4 with 3 steps spends 2.67 bits per voxel per step, 5x5 with 4 1.28: the first must be better
[[ $(json qb.json "d['overall']['psnr'] > $(json qa.json "d['overall']['psnr']")") == True ]] || fail "4x4/3 is not above 5x5/4"
run 0 quality c.pvtc --original v.nrrd
grep -q "steps in A" out.txt || fail "the text report lacks the A channel: $(cat out.txt)"

# decode: the steps quality compared, under the ideal profile
run 0 decode a.pvtc --profile ideal -o da.nrrd
run 0 encode da.nrrd -f raw -o da.pvtc
run 0 quality da.pvtc --original v.nrrd --json
[[ $(json out.txt "d['overall']['rmse']") == $(json qa.json "d['overall']['rmse']") ]] || fail "decode and quality disagree"

# export: KTX 1, a 2D array of Z layers for 5x5 (group 1: steps 4, 5, 6 and the padding step 6 again)
run 0 export a.pvtc --group 1 -o g1.ktx
ktx header g1.ktx > h.txt || fail "g1.ktx is no KTX file"
for want in glInternalFormat=37810 glBaseInternalFormat=6408 pixelWidth=21 pixelHeight=18 pixelDepth=0 \
            numberOfArrayElements=7 numberOfMipmapLevels=1 imageSize=2240; do
  grep -qx "$want" h.txt || fail "g1.ktx: no $want in $(tr '\n' ' ' < h.txt)"
done
# astcenc reads only a KTX file's first layer: each layer is given to it as a file of its own
ktx split g1.ktx layer || fail "cannot split g1.ktx"
layers=()
for z in 0 1 2 3 4 5 6; do
  astcenc -dl layer$z.ktx out$z.ktx > astcenc.txt 2>&1 || fail "astcenc cannot decode layer $z: $(cat astcenc.txt)"
  layers+=(out$z.ktx)
done
ktx compare da.nrrd 4 3 "${layers[@]}" || fail "astcenc's decode of the KTX export differs from pvtc decode"
# and the file as it is: astcenc decodes its first layer, z = 0, the same texels
astcenc -dl g1.ktx whole.ktx > astcenc.txt 2>&1 || fail "astcenc cannot read g1.ktx: $(cat astcenc.txt)"
cmp -s whole.ktx out0.ktx || fail "astcenc's decode of g1.ktx is not that of its layer 0"
# a 3D footprint: a 3D texture astcenc reads whole
run 0 decode c.pvtc --profile ideal -o dc.nrrd
run 0 export c.pvtc --group 0 -o c0.ktx
ktx header c0.ktx > h.txt
grep -qx "glInternalFormat=37827" h.txt && grep -qx pixelDepth=7 h.txt && grep -qx numberOfArrayElements=0 h.txt ||
  fail "c0.ktx: $(tr '\n' ' ' < h.txt)"
astcenc -dl c0.ktx c0-out.ktx > astcenc.txt 2>&1 || fail "astcenc cannot decode c0.ktx: $(cat astcenc.txt)"
ktx compare dc.nrrd 0 4 c0-out.ktx || fail "astcenc's decode of the 3D KTX export differs from pvtc decode"
run 64 export a.pvtc --dx10 -o g.dds
grep -q "exported as KTX" err.txt || fail "export --dx10 of astc: $(cat err.txt)"

# formats: the family and its footprints
run 0 formats
grep -q "^  astc   ASTC -f astc" out.txt || fail "formats lacks the astc family"
grep -Eq "^    5x5 +2D  3 steps: astc-5x5-rgb +1.71 bits/voxel/step  4 steps: astc-5x5-rgba +1.28" out.txt ||
  fail "formats: $(grep 5x5 out.txt)"
grep -Eq "^    6x6x6 +3D" out.txt || fail "formats lacks the 3D footprints"

# bad input: the valid values listed, exit 64, no file
run 64 encode v.nrrd -f astc --footprint 7x7 -o bad.pvtc
grep -q "footprint must be an ASTC footprint, 4x4, 5x4, .* or 6x6x6, not '7x7'" err.txt || fail "bad footprint: $(cat err.txt)"
run 64 encode v.nrrd -f astc --group-steps 5 -o bad.pvtc
grep -q "group-steps must be 3 (steps in R, G, B) or 4 (R, G, B, A) for astc, not 5" err.txt ||
  fail "bad step count: $(cat err.txt)"
run 64 encode v.nrrd -f pvtc --footprint 4x4 -o bad.pvtc
grep -q "apply to -f astc only" err.txt || fail "--footprint with pvtc: $(cat err.txt)"
[[ -e bad.pvtc ]] && fail "a refused encode left a file"
finish
