#!/usr/bin/env bash
# Zarr input (docs/importers.md, "Zarr"): a store python3-zarr writes (a group, as xarray writes it) is
# encoded through NCZarr with the NetCDF options, and its decoded voxels equal the array normalised as
# SPEC §1 says, written out here: over the whole animation's valid values, (v - lo) * 255 / (hi - lo)
# rounded to nearest (half to even), the fill voxels (the store's fill_value, NaN) becoming what --fill
# says. A compressed store, which this netCDF-C would misread, is refused naming the array. Needs
# /usr/bin/python3 with python3-zarr and numpy.
set -euo pipefail
source "$(dirname "$0")/lib.sh" "$@"
require_tools /usr/bin/python3
count_failures
py() { /usr/bin/python3 -c "$@"; }

# Two 4D arrays, 5 steps of 6 x 7 x 9 (z, y, x), chunks that do not divide the shape:
#   dens: int16 with fill_value -999 (some voxels hold it), dimensions (step, depth, lat, lon);
#   temp: float64 with NaN as fill_value, NaNs in it, dimensions (time, z, y, x).
py "
import numpy as np, zarr
g = zarr.open_group('s.zarr', mode='w')
rng = np.random.default_rng(7)
dens = rng.integers(-300, 2000, size=(5, 6, 7, 9)).astype('<i2')
dens[1, 2, 3, 4] = dens[4, 5, 6, 8] = dens[0, 0, 0, 0] = -999
a = g.create_dataset('dens', shape=dens.shape, chunks=(2, 4, 5, 4), dtype='<i2', fill_value=-999, compressor=None)
a[:] = dens
a.attrs['_ARRAY_DIMENSIONS'] = ['step', 'depth', 'lat', 'lon']
temp = np.sin(np.arange(5 * 6 * 7 * 9).reshape(5, 6, 7, 9) * 0.37) * 40.5 + 3.25
temp[2, 1, 1, 1] = temp[3, 0, 6, 2] = np.nan
b = g.create_dataset('temp', shape=temp.shape, chunks=(1, 6, 7, 9), dtype='<f8', fill_value=float('nan'),
                     compressor=None)
b[:] = temp
b.attrs['_ARRAY_DIMENSIONS'] = ['time', 'z', 'y', 'x']
np.save('dens.npy', dens); np.save('temp.npy', temp)
"

# The store's decoded voxels against the normalisation written out: check VAR FILL_CODE.
check() {
  py "
import numpy as np, sys
# pvtc works in float32 (the values read, their range): the normalisation is of the float32 values.
a = np.load('$1.npy').astype(np.float32).astype(np.float64)
fill = np.isnan(a) | (a == -999)
lo, hi = a[~fill].min(), a[~fill].max()
want = np.clip(np.rint((a - lo) * 255.0 / (hi - lo)), 0, 255)
want[fill] = $2
raw = open('$1.nrrd', 'rb').read()
head, data = raw.split(b'\n\n', 1)
assert b'encoding: raw' in head, head
got = np.frombuffer(data, np.uint8).reshape(a.shape).astype(np.float64)
bad = np.count_nonzero(got != want)
if bad: sys.exit('$1: %d of %d voxels differ (range %g..%g)' % (bad, a.size, lo, hi))
"
}

cp -r s.zarr packed.zarr  # with a compressed array beside, for the refusal below
py "
import numpy as np, zarr
g = zarr.open_group('packed.zarr', mode='a')
c = g.create_dataset('packed', shape=(2, 3, 3, 3), dtype='<f4', compressor=zarr.Blosc())
c[:] = 1
c.attrs['_ARRAY_DIMENSIONS'] = ['time', 'z', 'y', 'x']
"

run 0 import --list s.zarr
grep -q "Zarr arrays" out.txt || fail "--list heading: $(cat out.txt)"
grep -q "dens(step=5, depth=6, lat=7, lon=9) int16" out.txt || fail "--list dens: $(cat out.txt)"
grep -q "temp(time=5, z=6, y=7, x=9) float64" out.txt || fail "--list temp: $(cat out.txt)"

# int16 with its fill value: --time-dim names the time dimension, the fill voxels become the minimum (code 0).
run 0 encode s.zarr --var dens --time-dim step -f raw -o dens.pvtc
run 0 decode dens.pvtc -o dens.nrrd
check dens 0 || fail "dens decoded"
# The same with --dims, and through pvtc import: the same voxels.
run 0 import s.zarr --var dens --dims step,depth,lat,lon -o dens_import.nrrd
run 0 encode dens_import.nrrd -f raw -o dens2.pvtc
run 0 decode dens2.pvtc -o dens.nrrd
check dens 0 || fail "dens imported"

# float64 with NaN fill: --fill max makes them code 255; PVTC encodes it too.
run 0 encode s.zarr --var temp --fill max -f raw -o temp.pvtc
run 0 decode temp.pvtc -o temp.nrrd
check temp 255 || fail "temp decoded"
run 0 encode s.zarr --var temp -f pvtc -o temp_bc1.pvtc
run 0 info temp_bc1.pvtc
grep -q "5 in 2 groups" out.txt || fail "pvtc info: $(cat out.txt)"

# A compressed array is refused, naming it and why, with no output.
run 4 encode packed.zarr --var packed -o packed.pvtc
grep -q "Zarr array 'packed' is compressed (blosc)" err.txt || fail "compressed store: $(cat err.txt)"
[[ ! -e packed.pvtc ]] || fail "a refused store left packed.pvtc"
# A big-endian dtype (NCZarr does not swap it) and a bare array (no group) are refused too; damaged metadata
# is a file error naming the .zarray.
py "
import zarr
g = zarr.open_group('be.zarr', mode='w')
g.create_dataset('v', shape=(2, 3, 3, 3), dtype='>i2', compressor=None)[:] = 1
zarr.open('bare.zarr', mode='w', shape=(2, 3, 3, 3), dtype='<f4', compressor=None)[:] = 1
"
run 4 encode be.zarr -o be.pvtc
grep -q "Zarr array 'v' has dtype >i2" err.txt || fail "big-endian store: $(cat err.txt)"
run 4 encode bare.zarr -o bare.pvtc
grep -q "a bare Zarr array" err.txt || fail "bare array: $(cat err.txt)"
echo '{"zarr_format": "two"}' > be.zarr/v/.zarray
run 4 encode be.zarr -o be.pvtc
grep -q "be.zarr/v/.zarray: not a Zarr array's metadata" err.txt || fail "damaged .zarray: $(cat err.txt)"
finish
