"""Shared fixtures of the Python API's tests: the built commands (to compare with their JSON), generated logs and
the reference data in ../shared (skipped with a message when absent, a failure under CI=true).

Run from the project root after scripts/build.sh: PYTHONPATH=build/python python3 -m pytest test/python
(scripts/test.sh does this). IMUTK_BUILD_DIR names another build folder.
"""
import json
import os
import pathlib
import subprocess

import numpy as np
import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
BUILD = pathlib.Path(os.environ.get("IMUTK_BUILD_DIR", ROOT / "build"))
SHARED = ROOT.parent / "shared"


def command(name, *args, check=True):
    """Runs a built command; returns the completed process (stdout and stderr as text)."""
    run = subprocess.run([str(BUILD / "bin" / name), *map(str, args)], capture_output=True, text=True)
    if check and run.returncode != 0:
        raise AssertionError("%s %s: exit %d: %s" % (name, " ".join(map(str, args)), run.returncode, run.stderr))
    return run


def command_json(name, *args):
    return json.loads(command(name, *args, "--format", "json", "--quiet").stdout)


def shared(relative):
    path = SHARED / relative
    if not path.exists():
        if os.environ.get("CI") == "true":
            pytest.fail("CI=true but the reference data %s is missing" % path)
        pytest.skip("reference data %s is absent (it is expected in ../shared)" % path)
    return path


def write_csv(path, rate, channels):
    """A CSV log with a time column and the channels at full precision (repr round-trips every double)."""
    names = list(channels)
    count = len(channels[names[0]])
    with open(path, "w") as out:
        out.write(",".join(["time [s]"] + ["%s [deg/s]" % n for n in names]) + "\n")
        for i in range(count):
            out.write(",".join([repr(i / rate)] + [repr(float(channels[n][i])) for n in names]) + "\n")
    return path


@pytest.fixture(scope="session")
def white_log(tmp_path_factory):
    """3000 samples of white rate noise plus a random walk at 50 Hz, two channels, with the arrays written."""
    rng = np.random.default_rng(7)
    rate = 50.0
    gx = 0.02 * rng.standard_normal(3000) + np.cumsum(1e-4 * rng.standard_normal(3000))
    gy = 0.5 + 0.01 * rng.standard_normal(3000)
    path = write_csv(tmp_path_factory.mktemp("white") / "white.csv", rate, {"gx": gx, "gy": gy})
    return path, rate, {"gx": gx, "gy": gy}


@pytest.fixture(scope="session")
def synth_log(tmp_path_factory):
    """A generated 10-minute MPU-6050 6-axis log (imu-synth's preset) at 100 Hz."""
    path = tmp_path_factory.mktemp("synth") / "mpu.csv"
    command("imu-synth", "-o", path, "--rate", 100, "--duration", "10min", "--seed", 3, "--preset", "mpu6050-6axis",
            "--quiet")
    return path


def without_timings(document):
    """The JSON document with the measured read and compute times (which differ run to run) removed."""
    document = json.loads(json.dumps(document))
    for key in ("read_s", "compute_s"):
        document["input"].pop(key, None)
    return document


def same_document(python, command):
    """The Python document equals the command's JSON in every value and key, timings aside."""
    python, command = without_timings(python), without_timings(command)
    assert json.dumps(python, sort_keys=True) == json.dumps(command, sort_keys=True)


def numbers(document, skip=()):
    """Every number of a JSON document by its path (keys in `skip` left out, wherever they are): two documents with
    equal numbers agree to the last printed digit, whatever their text fields (sources, descriptions) say."""
    found = {}

    def walk(value, path):
        if isinstance(value, dict):
            for key, item in value.items():
                if key not in skip:
                    walk(item, path + "." + key)
        elif isinstance(value, list):
            for index, item in enumerate(value):
                walk(item, "%s[%d]" % (path, index))
        elif isinstance(value, (int, float)) and not isinstance(value, bool):
            found[path] = value

    walk(document, "")
    return found
