#!/usr/bin/env bash
# End-to-end test of `pvtc block` and `pvtc blockmap` (docs/block-debugger.md): the debugger's values agree
# with `pvtc decode`, the listed worst block is the worst, the exact inspect command works, bad input exits
# with the right status. Usage: block.sh PATH/TO/pvtc. Needs /usr/bin/python3.
set -u
source "$(dirname "$0")/lib.sh" "$@"
require_tools /usr/bin/python3
count_failures
py() { /usr/bin/python3 -c "$@"; }

# 21x18x7 (x, y padded), 5 steps (group 1 pads step 5)
run 0 generate vortex --size 21x18x7 --steps 5 -o v.nrrd
run 0 encode v.nrrd -f pvtc --quality fast --profile llvmpipe -o p.pvtc
run 0 encode v.nrrd -f epvtc --quality fast -o e.pvtc
run 0 encode v.nrrd -f raw -o r.pvtc
run 0 decode p.pvtc --profile llvmpipe -o p_dec.nrrd
run 0 decode e.pvtc -o e_dec.nrrd

# Reads voxel (x, y, z) of step t from a uint8 NRRD written by pvtc decode (raw or gzip encoding).
cat > nrrd.py <<'PY'
import gzip, sys
def load(path):
    data = open(path, 'rb').read()
    head, body = data.split(b'\n\n', 1)
    fields = dict(l.split(': ', 1) for l in head.decode().splitlines()[1:] if ': ' in l and not l.startswith('#'))
    sizes = [int(s) for s in fields['sizes'].split()]
    enc = fields.get('encoding', 'raw')
    if enc in ('gzip', 'gz'): body = gzip.decompress(body)
    assert enc in ('raw', 'gzip', 'gz'), enc
    return sizes, body
PY

for f in p e; do
  prof=$([[ $f == p ]] && echo llvmpipe || echo ideal)
  run 0 block $f.pvtc --group 1 --block 5,4,3 --original v.nrrd --json
  cp out.txt $f.json
  py "
import json, sys
sys.path.insert(0, '.')
from nrrd import load
d = json.load(open('$f.json'))
sizes, body = load('${f}_dec.nrrd')
X, Y, Z = sizes[:3]
assert d['profile'] == '$prof', d['profile']
assert sorted(d['palettes']) == sorted(['ideal', 'llvmpipe', 'nvidia', 'amd', 'intel'])
assert len(d['indices']) == 16 and len(d['steps']) == 3
assert [s['step'] for s in d['steps']] == [3, 4, 4], [s['step'] for s in d['steps']]
assert [s['padding'] for s in d['steps']] == [False, False, True]
assert ('ccc' in d) == ('$f' == 'e')
for s in d['steps']:
    for i in range(16):
        x, y = 20 + i % 4, 16 + i // 4
        if not d['inside'][i]:
            assert x >= X or y >= Y
            continue
        v = body[((s['step'] * Z + 3) * Y + y) * X + x]
        assert s['corrected'][i] == v, (s['step'], i, s['corrected'][i], v)
pal = d['palettes']['$prof']
for i in range(16):
    assert d['steps'][0]['decoded'][i] == pal[d['indices'][i]][0]
" || fail "$f: pvtc block disagrees with pvtc decode"
done
run 0 block p.pvtc --block 0,0,0
grep -q "palette" out.txt && grep -q "llvmpipe" out.txt || fail "text output lacks the palettes"
grep -q "decoding with this profile" out.txt || fail "text output does not mark the profile used"

# blockmap: the heat map has the volume's size, the first listed block is the worst by brute force,
# and the command it prints inspects a block with that error.
run 0 blockmap p.pvtc --original v.nrrd --step 1 -o map.png --json --profile llvmpipe
cp out.txt map.json
py "
import struct
b = open('map.png', 'rb').read()
assert b[:8] == b'\x89PNG\r\n\x1a\n'
w, h = struct.unpack('>II', b[16:24])
assert (w, h) == (21, 18), (w, h)
" || fail "blockmap image is not a 21x18 PNG"
run 0 decode r.pvtc -o orig.nrrd  # the 8-bit original exactly as the encoder saw it
py "
import json, sys
sys.path.insert(0, '.')
from nrrd import load
d = json.load(open('map.json'))
(X, Y, Z, T), dec = load('p_dec.nrrd')
_, org = load('orig.nrrd')
z = d['slice']
err = lambda x, y, k: abs(dec[((1 * Z + k) * Y + y) * X + x] - org[((1 * Z + k) * Y + y) * X + x])
worst = max(err(x, y, k) for k in range(Z) for y in range(Y) for x in range(X))
assert d['max_abs_error'] == worst, (d['max_abs_error'], worst)
assert max(err(x, y, z) for y in range(Y) for x in range(X)) == worst, 'not the worst slice'
w = d['worst'][0]
assert w['max_abs_error'] == worst
assert max(err(x, y, z) for y in range(4 * w['by'], min(Y, 4 * w['by'] + 4)) for x in range(4 * w['bx'], min(X, 4 * w['bx'] + 4))) == worst
" || fail "blockmap's worst block is not the worst"
cmd=$(py "import json; print(json.load(open('map.json'))['worst'][0]['command'])")
want=$(py "import json; print(json.load(open('map.json'))['worst'][0]['max_abs_error'])")
# shellcheck disable=SC2086
"${pvtc}" ${cmd#pvtc } --json >blk.json 2>err.txt || fail "the listed command failed: $cmd"
got=$(py "import json; print(json.load(open('blk.json'))['steps'][1]['max_abs_error'])")
[[ ${got%.0} == "${want%.0}" ]] || fail "the listed block has max error $got, the map says $want"

# bad input
run 64 block p.pvtc --block 6,0,0
run 64 block p.pvtc --block 0,0,7
run 64 block p.pvtc --group 2 --block 0,0,0
run 64 block p.pvtc --block 1,2
run 64 block p.pvtc --block 0,0,0 --profile nosuch
run 64 block r.pvtc --block 0,0,0
run 64 blockmap p.pvtc --original v.nrrd --step 5 -o m.png
printf 'not a container' > bad.pvtc
run 4 block bad.pvtc --block 0,0,0
[[ -e m.png ]] && fail "a failed blockmap left an image"

finish
echo "PASS"
