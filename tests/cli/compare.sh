#!/usr/bin/env bash
# End-to-end test of `pvtc compare` (docs/compare.md): exit statuses, the report, JSON, the output images,
# and agreement with OpenImageIO's idiff on the same pairs. Usage: compare.sh PATH/TO/pvtc
# Needs oiiotool and idiff (openimageio-tools) and /usr/bin/python3 (JSON parsing).
set -u
pvtc=$(realpath "${1:?usage: compare.sh PATH/TO/pvtc}")
[[ -x $pvtc ]] || { echo "FAIL: $pvtc is not an executable"; exit 1; }
for tool in oiiotool idiff /usr/bin/python3; do
  command -v "$tool" >/dev/null || { echo "FAIL: $tool is missing (install openimageio-tools / python3)"; exit 1; }
done
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
cd "$dir"
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

# expect STATUS ARGS...: runs pvtc compare ARGS, output in out.txt, and checks the exit status.
expect() {
  local want=$1; shift
  "$pvtc" compare "$@" >out.txt 2>err.txt
  local got=$?
  [[ $got == "$want" ]] || { fail "pvtc compare $* exited $got, expected $want"; cat out.txt err.txt; }
}
has() { grep -qF -- "$1" "${2:-out.txt}" || { fail "output lacks '$1'"; cat "${2:-out.txt}"; }; }
json() { /usr/bin/python3 -c "import json,sys; d=json.load(open('out.txt')); print($1)"; }

# --- images: RGB, so idiff (which premultiplies PNG alpha on read) sees the same values -------------------
oiiotool --pattern noise:type=uniform:min=0:max=1:seed=1 64x48 3 -d uint8 -o noise.png
oiiotool noise.png --pattern noise:type=gaussian:mean=0:stddev=0.02:seed=2 64x48 3 --add -d uint8 -o noisier.png
oiiotool --pattern fill:left=0,0.2,0.9:right=1,0.7,0.1 72x48 3 --cut 64x48+0+0 -d uint8 -o grad.png
oiiotool --pattern fill:left=0,0.2,0.9:right=1,0.7,0.1 72x48 3 --cut 64x48+3+0 -d uint8 -o grad_shift.png
oiiotool --pattern constant:color=0.2,0.4,0.6 40x30 3 -d uint8 -o flat.png
oiiotool flat.png --fill:color=0.2,0.4,0.6392156862745098 1x1+7+9 -d uint8 -o flat_dot.png  # B 153 -> 163
oiiotool --pattern constant:color=0.2,0.4,0.6 41x30 3 -d uint8 -o wider.png
echo "not an image" > junk.png

# --- identical images ------------------------------------------------------------------------------------
expect 0 noise.png noise.png
has "Peak SNR = inf dB"
has "SSIM = 1"
has "Max error  = 0"
[[ $(tail -n 1 out.txt) == PASS ]] || fail "identical: last line is not PASS"

# --- a single pixel 10 LSB off: failure by default, warning or pass with thresholds ------------------------
expect 2 flat.png flat_dot.png
has "Max error  = 10 @ (7, 9, B)  values are 153 vs 163"
has "1 pixels (0.0833%) over 0 (fail)"
[[ $(tail -n 1 out.txt) == FAILURE ]] || fail "single pixel: last line is not FAILURE"
expect 1 flat.png flat_dot.png --fail 10 --warn 9.5
[[ $(tail -n 1 out.txt) == WARNING ]] || fail "warn-only: last line is not WARNING"
expect 0 flat.png flat_dot.png --fail 10 --warn 10
expect 2 flat.png flat_dot.png --fail 9.99
expect 0 flat.png flat_dot.png --fail 5 --failpercent 0.0834 --warn 10
expect 2 flat.png flat_dot.png --fail 5 --failpercent 0.0833 --warn 10
expect 2 flat.png flat_dot.png --fail 20 --warn 20 --hardfail 9
expect 1 flat.png flat_dot.png --fail 20 --warn 20 --hardwarn 9
expect 0 flat.png flat_dot.png --fail 20 --warn 20 --hardfail 10 --hardwarn 10

# --- size mismatch, file errors, usage errors ----------------------------------------------------------------
expect 3 flat.png wider.png
has "Images differ in size"
expect 4 flat.png missing.png
has "missing.png: no such file" err.txt
expect 4 junk.png flat.png
has "junk.png" err.txt
expect 64 flat.png
expect 64 flat.png flat.png --fail -1
expect 64 flat.png flat.png --warn nan
expect 64 flat.png flat.png --failpercent 101
expect 64 flat.png flat.png --block 0
expect 64 flat.png flat.png --bogus
expect 64 flat.png flat.png --block-metric mean

# --- help shows the defaults the code uses -----------------------------------------------------------------
"$pvtc" compare --help >out.txt 2>&1 || fail "--help exited non-zero"
for s in "--fail FLOAT:LSB=0" "--failpercent FLOAT:FLOAT in [0 - 100]=0" "--hardfail FLOAT:LSB=inf" "--warn FLOAT:LSB=0" "--warnpercent" "--hardwarn FLOAT:LSB=inf" "--block INT:INT in [1 - 65536]=4" "=max"; do
  has "$s"
done

# --- output images: heat map, mask, block map; a failed write leaves nothing --------------------------------
expect 2 flat.png flat_dot.png --diff heat.png --mask mask.png --blockmap blocks.png --block 8
for f in heat.png mask.png blocks.png; do
  [[ -f $f ]] || fail "$f was not written"
done
# Heat map: 10 LSB is the orange band (8, 16]; mask: red there, green elsewhere; block map: the whole 8x8 block.
oiiotool heat.png --cut 1x1+7+9 -o heat_dot.png
oiiotool --pattern constant:color=1,0.5019607843137255,0 1x1 3 -d uint8 -o orange.png
"$pvtc" compare heat_dot.png orange.png >/dev/null || fail "heat map pixel (7,9) is not orange"
oiiotool mask.png --cut 1x1+0+0 -o mask_ok.png && oiiotool --pattern constant:color=0,1,0 1x1 3 -d uint8 -o green.png
"$pvtc" compare mask_ok.png green.png >/dev/null || fail "mask pixel (0,0) is not green"
oiiotool blocks.png --cut 1x1+0+15 -o block_px.png
"$pvtc" compare block_px.png orange.png >/dev/null || fail "block map pixel (0,15), in the 8x8 block at (0,8) with (7,9), is not orange"
oiiotool mask.png --cut 1x1+7+9 -o mask_bad.png && oiiotool --pattern constant:color=1,0,0 1x1 3 -d uint8 -o red.png
"$pvtc" compare mask_bad.png red.png >/dev/null || fail "mask pixel (7,9) is not red"
expect 4 flat.png flat_dot.png --diff no_such_dir/heat.png
[[ ! -e no_such_dir ]] || fail "a failed write left something behind"
ls -a | grep -q '\.tmp-' && fail "a temporary file was left behind"

# --- JSON: the same fields -------------------------------------------------------------------------------
expect 2 flat.png flat_dot.png --json
[[ $(json 'd["verdict"]') == FAILURE ]] || fail "json verdict"
[[ $(json 'd["max_error"]["value"], d["max_error"]["x"], d["max_error"]["y"], d["max_error"]["channel"], d["max_error"]["a"], d["max_error"]["b"]') == "10.0 7 9 B 153.0 163.0" ]] \
  || fail "json max_error: $(json 'd["max_error"]')"
[[ $(json 'd["fail"]["pixels"], d["warn"]["pixels"], d["a"]["width"], d["b"]["type"]') == "1 1 40 uint8" ]] || fail "json counts"
expect 0 noise.png noise.png --json
[[ $(json 'd["psnr"], d["ssim"], d["thresholds"]["hardfail"]') == "None 1.0 None" ]] || fail "json identical: psnr/ssim"
expect 3 flat.png wider.png --json
[[ $(json 'd["size_mismatch"]') == True ]] || fail "json size mismatch"

# --- agreement with idiff: PSNR, max error, pixels over thresholds, verdict ----------------------------------
# idiff works on [0,1]: its thresholds are ours / 255, its max error ours / 255, its PSNR ours.
agree() {  # agree A B WARN FAIL (in LSB; non-integer, so no error sits on a threshold)
  local a=$1 b=$2 warn=$3 failt=$4
  local iw if_ ; iw=$(/usr/bin/python3 -c "print($warn/255)"); if_=$(/usr/bin/python3 -c "print($failt/255)")
  idiff -v -warn "$iw" -fail "$if_" "$a" "$b" >idiff.txt 2>&1
  local irc=$?
  "$pvtc" compare --json --warn "$warn" --fail "$failt" "$a" "$b" >out.txt 2>err.txt
  local prc=$?
  /usr/bin/python3 - "$a $b" <<'EOF' || failures=$((failures + 1))
import json, re, sys
d = json.load(open("out.txt"))
t = open("idiff.txt").read()
psnr = float(re.search(r"Peak SNR = (\S+)", t).group(1))
maxe = float(re.search(r"Max error  = (\S+)", t).group(1))
counts = [int(n) for n in re.findall(r"\n\s*(\d+) pixels \(", t)]
ours_psnr = d["psnr"] if d["psnr"] is not None else float("inf")
ok = (abs(ours_psnr - psnr) <= 1e-3 * max(1, abs(psnr)) and abs(d["max_error"]["value"] - maxe * 255) <= 1e-3
      and counts == [d["warn"]["pixels"], d["fail"]["pixels"]])
print(f"{sys.argv[1]}: PSNR {ours_psnr:.6g} vs idiff {psnr:.6g}, max {d['max_error']['value']:.6g} vs "
      f"{maxe * 255:.6g}, over warn/fail {d['warn']['pixels']}/{d['fail']['pixels']} vs idiff {counts}")
if not ok:
    print("FAIL: pvtc compare and idiff disagree\n" + t)
sys.exit(0 if ok else 1)
EOF
  [[ $irc == "$prc" ]] || fail "$a $b: idiff exited $irc, pvtc compare $prc"
}
agree noise.png noisier.png 2.5 6.5
agree grad.png grad_shift.png 3.5 10.5
agree flat.png flat_dot.png 0.5 4.5

if ((failures)); then
  echo "$failures failure(s)"
  exit 1
fi
echo "compare.sh: all passed"
