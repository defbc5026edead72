#!/usr/bin/env python3
"""Write the small bad (and a few good) volumes that the render command's exit tests read (RenderCommand.cmake).

    write-bad-volumes.py OUTDIR

Each file is a well-formed volume but for one field (NIfTI-1 or MetaImage), so that a reader
that does not check that field crashes, allocates what the header claims, or renders nothing.
"""
import gzip
import os
import struct
import sys

NIFTI1_HEADER_SIZE = 348
NIFTI1_VOX_OFFSET = 352  # the header and the 4-byte extension flag (NIfTI-1 standard)


NIFTI2_HEADER_SIZE = 540
NIFTI2_VOX_OFFSET = 544


def zeros(dims, bitpix):
    """The zeros the dimensions ask for (none when they ask for more than 1 MiB)."""
    voxels = 1
    for n in dims:
        voxels *= n
    return bytes(voxels * bitpix // 8) if voxels * bitpix // 8 <= (1 << 20) else b""


def nifti1(dims, datatype, bitpix, vox_offset=NIFTI1_VOX_OFFSET, data=None, order="<"):
    """A single-file NIfTI-1 image ('n+1') with these header fields, in byte order @p order;
    unless given, the data is zeros()."""
    header = bytearray(NIFTI1_HEADER_SIZE)
    struct.pack_into(order + "i", header, 0, NIFTI1_HEADER_SIZE)  # sizeof_hdr
    dim = [len(dims)] + list(dims) + [1] * (7 - len(dims))
    struct.pack_into(order + "8h", header, 40, *dim)  # dim[8]
    struct.pack_into(order + "hh", header, 70, datatype, bitpix)  # datatype, bitpix
    struct.pack_into(order + "8f", header, 76, 1, 1, 1, 1, 1, 1, 1, 1)  # pixdim[8]
    struct.pack_into(order + "f", header, 108, vox_offset)  # vox_offset
    struct.pack_into(order + "f", header, 112, 1.0)  # scl_slope
    header[344:348] = b"n+1\0"  # magic
    return bytes(header) + b"\0\0\0\0" + (zeros(dims, bitpix) if data is None else data)


def nifti2(dims, datatype, bitpix, data):
    """A little-endian single-file NIfTI-2 image ('n+2')."""
    header = bytearray(NIFTI2_HEADER_SIZE)
    struct.pack_into("<i", header, 0, NIFTI2_HEADER_SIZE)  # sizeof_hdr
    header[4:12] = b"n+2\0\r\n\032\n"  # magic
    struct.pack_into("<hh", header, 12, datatype, bitpix)  # datatype, bitpix
    dim = [len(dims)] + list(dims) + [1] * (7 - len(dims))
    struct.pack_into("<8q", header, 16, *dim)  # dim[8]
    struct.pack_into("<8d", header, 104, 1, 1, 1, 1, 1, 1, 1, 1)  # pixdim[8]
    struct.pack_into("<q", header, 168, NIFTI2_VOX_OFFSET)  # vox_offset
    struct.pack_into("<d", header, 176, 1.0)  # scl_slope
    return bytes(header) + b"\0\0\0\0" + data


def metaimage(dims, element_type, data, data_file="LOCAL"):
    """A MetaImage header; with ElementDataFile = LOCAL, its data after it."""
    header = (
        "ObjectType = Image\nNDims = 3\nDimSize = %d %d %d\nElementType = %s\n"
        "ElementSpacing = 1 1 1\nBinaryData = True\nBinaryDataByteOrderMSB = False\n"
        "ElementDataFile = %s\n" % (dims[0], dims[1], dims[2], element_type, data_file)
    )
    return header.encode("ascii") + (data if data_file == "LOCAL" else b"")


def files():
    """name -> contents."""
    ramp = bytes(range(64)) * 8  # 8 x 8 x 8 uint8
    return {
        # datatype 9999 is none of NIfTI's: VTK 9.1's reader runs off the end of its table.
        "nifti-datatype.nii": nifti1((8, 8, 8), 9999, 16),
        # int16 (datatype 4) says bitpix 16; 8 is a corrupt header.
        "nifti-bitpix.nii": nifti1((8, 8, 8), 4, 8, data=bytes(8 * 8 * 8 * 2)),
        # dim[2] = 0: no voxels along y.
        "nifti-dim.nii": nifti1((8, 0, 8), 2, 8, data=b""),
        # vox_offset inside the header.
        "nifti-vox-offset.nii": nifti1((8, 8, 8), 2, 8, vox_offset=100, data=ramp),
        # vox_offset far past the end of the file.
        "nifti-vox-offset-past-end.nii": nifti1((8, 8, 8), 2, 8, vox_offset=1.0e12, data=ramp),
        # A gzip stream cut inside the header (its 10-byte gzip header and 6 bytes of deflate).
        "nifti-gzip-cut.nii.gz": gzip.compress(nifti1((8, 8, 8), 2, 8, data=ramp))[:16],
        # A NIfTI header claiming 30000^3 int16 voxels (about 50 TiB), with no data.
        "nifti-huge.nii": nifti1((30000, 30000, 30000), 4, 16),
        # The same in a gzip file.
        "nifti-huge.nii.gz": gzip.compress(nifti1((30000, 30000, 30000), 4, 16)),
        # MetaImage files that cannot be read: no header, a data file that is not there, data
        # short of what the header asks (100 of 512 bytes).
        "meta-garbage.mhd": b"this is not a MetaImage header\n",
        "meta-missing-raw.mhd": metaimage((8, 8, 8), "MET_UCHAR", b"", data_file="missing.raw"),
        "meta-short.mhd": metaimage((8, 8, 8), "MET_UCHAR", bytes(100)),
        # A MetaImage header claiming 1e5^3 int16 voxels (about 1.8 PiB), with 2 bytes of data.
        "meta-huge.mhd": metaimage((100000, 100000, 100000), "MET_SHORT", b"\0\0"),
        # One voxel: nothing to march through.
        "single-voxel.mhd": metaimage((1, 1, 1), "MET_UCHAR", b"\x80"),
        # One slice (8 x 8 x 1): no thickness.
        "single-slice.mhd": metaimage((8, 8, 1), "MET_UCHAR", bytes(range(64))),
        # Good NIfTI files the header check must let through: big-endian NIfTI-1 int16,
        # NIfTI-2 uint8, gzip-compressed NIfTI-1.
        "nifti-big-endian.nii": nifti1((8, 8, 8), 4, 16, order=">",
                                       data=struct.pack(">512h", *range(-256, 256))),
        "nifti2.nii": nifti2((8, 8, 8), 2, 8, ramp),
        "nifti-gzip.nii.gz": gzip.compress(nifti1((8, 8, 8), 2, 8, data=ramp)),
        # The smallest volume that has an extent along each axis: 2 x 2 x 2.
        "two-cubed.mhd": metaimage((2, 2, 2), "MET_UCHAR", bytes((0, 255) * 4)),
    }


def main(argv):
    if len(argv) != 1:
        print("usage: write-bad-volumes.py OUTDIR", file=sys.stderr)
        return 2
    os.makedirs(argv[0], exist_ok=True)
    for name, contents in files().items():
        with open(os.path.join(argv[0], name), "wb") as out:
            out.write(contents)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
