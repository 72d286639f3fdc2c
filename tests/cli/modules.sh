#!/usr/bin/env bash
# The large libraries live in modules (util/module.h, docs/architecture.md "Modules"): pvtc itself links
# none of them, and a command loads only the modules of the files it touches (the dynamic loader's own
# account, LD_DEBUG=files, says which objects it opened).
set -euo pipefail
source "$(dirname "$0")/lib.sh" "$@"
require_tools readelf
count_failures

needed=$(readelf -d "$pvtc" | grep NEEDED)
for lib in OpenImageIO openvdb gdcm netcdf hdf5 teem nifti glfw X11 embree epoxy EGL GLdispatch; do
  grep -qi "lib$lib" <<< "$needed" && fail "pvtc links lib$lib itself: $needed"
done

# opened COMMAND...: the shared objects the command opened at run time (dlopen), one basename a line.
opened() { LD_DEBUG=files "$@" 2>&1 > /dev/null | sed -n 's/.*file=\([^ ]*\) \[0\];  dynamically loaded by.*/\1/p' | xargs -r -n1 basename | sort -u; }

# The modules and their libraries (TBB opens its allocator and threading helpers by dlopen too: not these).
large='libpvtc_module_|libOpenImageIO|libopenvdb|libgdcm|libnetcdf|libhdf5|libteem|libnifti|libglfw|libembree|libepoxy|libEGL'

run 0 generate vortex --steps 1 --size 16x16x16 -o v.nrrd
loaded=$(opened "$pvtc" encode v.nrrd -o v.pvtc -f pvtc --quality fast)
grep -qx libpvtc_module_nrrd.so <<< "$loaded" || fail "encoding a NRRD file did not load the NRRD module: $loaded"
grep -vx 'libpvtc_module_nrrd.so\|libteem.*\|libnrrd.*' <<< "$loaded" | grep -qE "$large" &&
  fail "encoding a NRRD file loaded more than the NRRD module: $loaded"

loaded=$(opened "$pvtc" render v.pvtc --renderer reference --size 32x32 -o f.png)
grep -qE "$large" <<< "$loaded" && fail "a reference render of a container to PNG loaded: $loaded"
[[ -s f.png ]] || fail "no f.png"

# The OpenGL side is the gl module (cli/gl/module.h), with the GL libraries; the same frame as the reference's.
loaded=$(opened "$pvtc" render v.pvtc --renderer gl --size 32x32 -o g.png)
grep -qx libpvtc_module_gl.so <<< "$loaded" || fail "a GL render did not load the gl module: $loaded"
trace=$(LD_DEBUG=files "$pvtc" render v.pvtc --renderer gl --size 32x32 -o g.png 2>&1 >/dev/null)
grep -q 'file=libepoxy.so.0 .*needed by .*libpvtc_module_gl.so' <<< "$trace" || fail "libepoxy did not come with the gl module"
cmp -s f.png g.png || fail "the GL frame differs from the reference's"
# pvtc parses the GL commands' options itself (cli/gl_args.h): their help loads nothing, their run the module.
for cmd in play probe gpuinfo; do
  loaded=$(opened "$pvtc" $cmd --help)
  grep -qE "$large" <<< "$loaded" && fail "pvtc $cmd --help loaded: $loaded"
done
loaded=$(opened "$pvtc" gpuinfo)
grep -qx libpvtc_module_gl.so <<< "$loaded" || fail "pvtc gpuinfo did not load the gl module: $loaded"

# Another image format goes through the OpenImageIO module, and reads back as the PNG did.
loaded=$(opened "$pvtc" render v.pvtc --renderer reference --size 32x32 -o f.tif)
grep -qx libpvtc_module_image.so <<< "$loaded" || fail "writing TIFF did not load the image module: $loaded"
run 0 compare f.png f.tif
finish
