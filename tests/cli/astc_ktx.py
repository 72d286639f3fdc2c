"""Helpers of tests/cli/astc.sh, apart from pvtc's code: a KTX 1 reader written from the KTX 1.1 specification,
the layers of a 2D array cut into one-layer files for `astcenc -dl` (which reads only a file's first layer),
and the comparison of astcenc's texels with `pvtc decode`'s NRRD.

  astc_ktx.py header FILE                 prints the header fields as key=value lines
  astc_ktx.py split FILE PREFIX           writes PREFIX<z>.ktx, one per array layer (2D arrays only)
  astc_ktx.py compare NRRD FIRST N KTX... checks that channel c of the RGBA8 KTX files (astcenc's output,
                                          in z order) equals step FIRST + c of the NRRD, for c < N
"""
import struct
import sys

IDENTIFIER = bytes([0xAB, 0x4B, 0x54, 0x58, 0x20, 0x31, 0x31, 0xBB, 0x0D, 0x0A, 0x1A, 0x0A])
FIELDS = ["endianness", "glType", "glTypeSize", "glFormat", "glInternalFormat", "glBaseInternalFormat",
          "pixelWidth", "pixelHeight", "pixelDepth", "numberOfArrayElements", "numberOfFaces",
          "numberOfMipmapLevels", "bytesOfKeyValueData"]


def read_ktx(path):
    data = open(path, "rb").read()
    assert data[:12] == IDENTIFIER, f"{path}: no KTX 1 identifier"
    h = dict(zip(FIELDS, struct.unpack_from("<13I", data, 12)))
    assert h["endianness"] == 0x04030201, f"{path}: not little-endian"
    at = 64 + h["bytesOfKeyValueData"]
    (size,) = struct.unpack_from("<I", data, at)
    level = data[at + 4:at + 4 + size]
    assert len(level) == size, f"{path}: level 0 truncated"
    return h, level


def write_ktx(path, h, level):
    fields = [h[f] for f in FIELDS[:-1]] + [0]
    open(path, "wb").write(IDENTIFIER + struct.pack("<13I", *fields) + struct.pack("<I", len(level)) + level)


def read_nrrd(path):
    data = open(path, "rb").read()
    head, _, body = data.partition(b"\n\n")
    fields = dict(line.split(": ", 1) for line in head.decode().splitlines()[1:] if ": " in line)
    assert fields.get("encoding", "raw") == "raw" and fields["type"] in ("uchar", "unsigned char"), fields
    sizes = [int(s) for s in fields["sizes"].split()]
    while len(sizes) < 4:
        sizes.append(1)
    return sizes, body


def main():
    cmd = sys.argv[1]
    if cmd == "header":
        h, level = read_ktx(sys.argv[2])
        for k, v in h.items():
            print(f"{k}={v}")
        print(f"imageSize={len(level)}")
    elif cmd == "split":
        h, level = read_ktx(sys.argv[2])
        layers = h["numberOfArrayElements"]
        assert layers > 0 and h["pixelDepth"] == 0 and len(level) % layers == 0, h
        step = len(level) // layers
        for z in range(layers):
            write_ktx(f"{sys.argv[3]}{z}.ktx", dict(h, numberOfArrayElements=0), level[z * step:(z + 1) * step])
    elif cmd == "compare":
        (x, y, z, t), voxels = read_nrrd(sys.argv[2])
        first, n = int(sys.argv[3]), int(sys.argv[4])
        texels = b""
        for path in sys.argv[5:]:
            h, level = read_ktx(path)
            assert (h["pixelWidth"], h["pixelHeight"], h["glType"]) == (x, y, 0x1401), h  # GL_UNSIGNED_BYTE
            texels += level
        assert len(texels) == x * y * z * 4, (len(texels), x, y, z)
        bad = 0
        for c in range(n):
            step = voxels[(first + c) * x * y * z:(first + c + 1) * x * y * z]
            bad += sum(1 for i in range(x * y * z) if texels[4 * i + c] != step[i])
        if bad:
            sys.exit(f"{bad} texels differ between astcenc's decode and pvtc decode")
        print(f"{n} steps x {x * y * z} voxels equal")
    else:
        sys.exit(__doc__)


if __name__ == "__main__":
    main()
