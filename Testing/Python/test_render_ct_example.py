"""The Python example Examples/Python/render_ct.py from the outside, as a user runs it: bad
files get status 1 and a message (never a PNG), its defaults lie in the repository's build/
whatever the current folder, and its --help is whole. Run by ctest (label python) under Xvfb."""
import importlib.util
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


def load_bad_volumes():
    """Testing/write-bad-volumes.py, which writes the render command's bad volumes too."""
    spec = importlib.util.spec_from_file_location(
        "write_bad_volumes", os.path.join(REPOSITORY, "Testing", "write-bad-volumes.py"))
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


BAD_VOLUMES = load_bad_volumes()


def small_ct(path):
    """A 16^3 int16 volume in Hounsfield units: air around a cube of bone."""
    values = [1000 if all(4 <= c < 12 for c in (x, y, z)) else -1000
              for z in range(16) for y in range(16) for x in range(16)]
    with open(path, "wb") as out:
        out.write(BAD_VOLUMES.metaimage((16, 16, 16), "MET_SHORT",
                                        struct.pack("<%dh" % len(values), *values)))


# Files the render command refuses, and words the example's message must hold too.
REFUSED = {
    "meta-garbage.mhd": "not a valid",
    "meta-missing-raw.mhd": "cannot read",
    "meta-short.mhd": "is short: 100 bytes, 512 expected",
    "single-voxel.mhd": "1 x 1 x 1 points",
    "nifti-datatype.nii": "datatype = 9999",
}


@pytest.mark.parametrize("name", sorted(REFUSED))
def test_a_bad_volume_gets_status_1_a_message_and_no_image(name):
    with tempfile.TemporaryDirectory() as folder:
        path, words = os.path.join(folder, name), REFUSED[name]
        with open(path, "wb") as out:
            out.write(BAD_VOLUMES.files()[name])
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
