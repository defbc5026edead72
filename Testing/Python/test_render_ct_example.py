"""The Python example Examples/Python/render_ct.py from the outside, as a user runs it: bad
files get status 1 and a message (never a PNG), its defaults lie in the repository's build/
whatever the current folder, and its --help is whole. Run by ctest (label python) under Xvfb."""
import os
import shutil
import struct
import subprocess
import sys
import tempfile

import pytest

from vtkmodules.vtkIOImage import vtkPNGReader

REPOSITORY = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
EXAMPLE = os.path.join(REPOSITORY, "Examples", "Python", "render_ct.py")


def run_example(args, cwd=None, script=EXAMPLE):
    return subprocess.run([sys.executable, script] + args, cwd=cwd, capture_output=True,
                          text=True, timeout=120)


def metaimage(path, dims, data, element_type="MET_UCHAR", data_file="LOCAL"):
    """A MetaImage header (and, for LOCAL, its voxels after it)."""
    header = ("ObjectType = Image\nNDims = 3\nDimSize = %d %d %d\nElementType = %s\n"
              "ElementSpacing = 1 1 1\nBinaryDataByteOrderMSB = False\nElementDataFile = %s\n"
              % (dims + (element_type, data_file)))
    with open(path, "wb") as out:
        out.write(header.encode("ascii") + (data if data_file == "LOCAL" else b""))


def nifti1_with_datatype(path, datatype):
    """An 8^3 single-file NIfTI-1 image whose header says this datatype (bitpix 8)."""
    header = bytearray(348)
    struct.pack_into("<i", header, 0, 348)  # sizeof_hdr
    struct.pack_into("<8h", header, 40, 3, 8, 8, 8, 1, 1, 1, 1)  # dim
    struct.pack_into("<hh", header, 70, datatype, 8)  # datatype, bitpix
    struct.pack_into("<8f", header, 76, *([1.0] * 8))  # pixdim
    struct.pack_into("<f", header, 108, 352.0)  # vox_offset
    header[344:348] = b"n+1\0"
    with open(path, "wb") as out:
        out.write(bytes(header) + bytes(4) + bytes(512))


def small_ct(path):
    """A 16^3 int16 volume in Hounsfield units: air around a cube of bone."""
    values = [1000 if all(4 <= c < 12 for c in (x, y, z)) else -1000
              for z in range(16) for y in range(16) for x in range(16)]
    metaimage(path, (16, 16, 16), struct.pack("<%dh" % len(values), *values), "MET_SHORT")


def bad_volumes(folder):
    """name -> (path, words the message must hold), each a file the render command refuses."""
    garbage = os.path.join(folder, "garbage.mhd")
    with open(garbage, "w") as out:
        out.write("this is not a MetaImage header\n")
    missing_raw = os.path.join(folder, "missing-raw.mhd")
    metaimage(missing_raw, (8, 8, 8), b"", data_file="missing.raw")
    short = os.path.join(folder, "short.mhd")
    metaimage(short, (8, 8, 8), bytes(100))
    voxel = os.path.join(folder, "one-voxel.mhd")
    metaimage(voxel, (1, 1, 1), b"\x80")
    nifti = os.path.join(folder, "datatype.nii")
    nifti1_with_datatype(nifti, 9999)
    return {
        "garbage": (garbage, "not a valid"),
        "missing-raw": (missing_raw, "cannot read"),
        "short": (short, "is short: 100 bytes, 512 expected"),
        "one-voxel": (voxel, "1 x 1 x 1 points"),
        "nifti-datatype": (nifti, "datatype = 9999"),
    }


@pytest.mark.parametrize("name", ["garbage", "missing-raw", "short", "one-voxel",
                                  "nifti-datatype"])
def test_a_bad_volume_gets_status_1_a_message_and_no_image(name):
    with tempfile.TemporaryDirectory() as folder:
        path, words = bad_volumes(folder)[name]
        out = os.path.join(folder, "out.png")
        done = run_example([path, out, "--size", "64"])
        assert done.returncode == 1, (done.returncode, done.stdout, done.stderr)
        assert path in done.stderr and words in done.stderr, done.stderr
        assert not os.path.exists(out), "a PNG was written for a volume that cannot be read"


def test_a_missing_output_folder_gets_status_1():
    with tempfile.TemporaryDirectory() as folder:
        ct = os.path.join(folder, "ct.mhd")
        small_ct(ct)
        done = run_example([ct, os.path.join(folder, "no-such-folder", "out.png")])
        assert done.returncode == 1 and "no-such-folder" in done.stderr, done.stderr


def test_defaults_are_in_the_repositorys_build_folder_whatever_the_current_folder():
    # A copy of the script in a repository of its own, whose build/Data holds a small CT:
    # run from elsewhere without arguments, it reads that CT and writes beside it.
    with tempfile.TemporaryDirectory() as repository, tempfile.TemporaryDirectory() as elsewhere:
        script = os.path.join(repository, "Examples", "Python", "render_ct.py")
        os.makedirs(os.path.dirname(script))
        shutil.copy(EXAMPLE, script)
        data = os.path.join(repository, "build", "Data", "cranium")
        os.makedirs(data)
        small_ct(os.path.join(data, "cranium.mhd"))
        done = run_example(["--size", "64"], cwd=elsewhere, script=script)
        assert done.returncode == 0, done.stderr
        image = os.path.join(repository, "build", "cranium-python.png")
        assert os.path.isfile(image), done.stdout
        assert os.listdir(elsewhere) == [], "the script wrote into the current folder"
        reader = vtkPNGReader()
        reader.SetFileName(image)
        reader.Update()
        assert reader.GetOutput().GetDimensions()[:2] == (64, 64)


def test_help_is_whole_and_names_the_defaults():
    # A wide terminal: argparse would otherwise break a long path at its hyphens.
    done = subprocess.run([sys.executable, EXAMPLE, "--help"], cwd=tempfile.gettempdir(),
                          capture_output=True, text=True, timeout=60,
                          env=dict(os.environ, COLUMNS="1000"))
    assert done.returncode == 0, done.stderr
    text = " ".join(done.stdout.split())
    assert ("Render a CT volume to a PNG from VTK's Python with vtkRayMarchVolumeMapper, or side "
            "by side with VTK's vtkGPUVolumeRayCastMapper (same property, step and camera).") \
        in text, done.stdout
    assert "Exit status: 0 success, 1 runtime error" in text
    default_input = os.path.join(REPOSITORY, "build", "Data", "cranium", "cranium.mhd")
    assert "(default: %s)" % default_input in text, done.stdout
