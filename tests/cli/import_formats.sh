#!/usr/bin/env bash
# End to end on files written by the format libraries themselves (io/pvtc_io_samples: libnetcdf, libhdf5,
# OpenVDB, GDCM): pvtc import --list, import with the fill policy's report and errors, and pvtc encode of each
# format straight to PVTC and E-PVTC, each rendered (CPU reference, tiny image).
set -euo pipefail
source "$(dirname "$0")/lib.sh" "$@"
samples=$(dirname "$pvtc")/../io/pvtc_io_samples
[[ -x $samples ]] || fail "$samples is missing (built with the io/ folder)"
"$samples" . || fail "pvtc_io_samples failed"
has() { grep -q -- "$2" "$1" || fail "$1 lacks '$2': $(cat "$1")"; }

# --list: what each file holds, without reading it.
run 0 import --list ocean.nc
has out.txt "NetCDF-3"
has out.txt "temp(time=3\*, z=3, y=5, x=7) float32  (a volume)  fill values"
has out.txt "time(time=3\*) float64  (coordinate)"
run 0 import --list fields.h5
has out.txt "/fields/density(dim0=3, dim1=5, dim2=4, dim3=6) float32  (a volume)"
run 0 import --list smoke/smoke_1.vdb
has out.txt "density  float"
has out.txt "vel  vec3s"
run 0 import --list heart
has out.txt "DICOM series of 12 files"
has out.txt "6x5 x 1 frame(s), temporal position 3, position (0, 0, 7.5)"

# The land column (x = y = 0, 9 voxels over 3 steps) is the file's _FillValue: left out of the range
# (1 .. 115, not -999 .. 115) and set to the minimum by default; --fill error refuses it (status 4).
run 0 import ocean.nc -o o.nrrd
has out.txt "range 1 .. 115"
has out.txt "9 fill voxels (0 NaN/Inf, 9 file fill values) set to min (1)"
run 4 import ocean.nc --fill error -o x.nrrd
has err.txt "ocean.nc: holds 0 NaN or infinite value(s) and 9 of its own fill values"
[[ ! -e x.nrrd ]] || fail "a refused import left x.nrrd"
run 0 import ocean.nc --fill 50 --float -o f.nrrd
has out.txt "set to 50 (50)"
run 64 import ocean.nc --fill mean -o x.nrrd
has err.txt "--fill 'mean'"
# --range file: ocean.nc states no range of its own (a usage error, nothing written).
run 64 encode ocean.nc --range file -f raw -o x.pvtc
has err.txt "ocean.nc: states no range of its own"
[[ ! -e x.pvtc ]] || fail "a refused encode left x.pvtc"
# HDF5: one NaN; a dataset path; a wrong path lists the volumes.
run 0 import fields.h5 --var /fields/density -o h.nrrd
has out.txt "1 fill voxels (1 NaN/Inf, 0 file fill values)"
run 64 import fields.h5 --var /nonesuch -o x.nrrd
has err.txt "/fields/density("
# OpenVDB: a missing grid lists the grids; a vector grid wants --component.
run 64 import smoke --grid nonesuch -o x.nrrd
has err.txt "density (float), vel (vec3s)"
run 64 import smoke --grid vel -o x.nrrd
has err.txt "--component"
run 0 import smoke --grid vel --component 0 -o vel.nrrd
has out.txt "5x2x2 x 3 steps"

# Each format straight to PVTC and E-PVTC, then rendered.
encode_and_render() {  # NAME INPUT [OPTIONS...]
  local name=$1 input=$2; shift 2
  local f
  for f in pvtc epvtc; do
    run 0 encode "$input" "$@" -f "$f" --quality fast -o "$name-$f.pvtc"
    run 0 render "$name-$f.pvtc" --renderer reference --size 16x16 --step 2 -o "$name-$f.png"
    [[ -s $name-$f.png ]] || fail "no image for $name-$f"
  done
}
encode_and_render netcdf3 ocean.nc
encode_and_render netcdf4 ocean4.nc --var temp
encode_and_render hdf5 fields.h5
encode_and_render vdb smoke
encode_and_render dicom heart
encode_and_render dicom-frames frames.dcm --frames-per-step 2
run 0 info dicom-pvtc.pvtc
has out.txt "extent      6x5x4, spacing 0.7 x 0.8 x 2.5"
run 0 info vdb-pvtc.pvtc
has out.txt "extent      5x2x2, spacing 0.5 x 0.5 x 0.5"
has out.txt "steps       3"
echo "list, fill report and errors, encode to PVTC/E-PVTC and render: NetCDF-3, netCDF-4, HDF5, OpenVDB, DICOM"
