"""imutk.analyse is allan-variance: on the same log and options its document equals the command's JSON in every
value (to the last printed digit: JSON prints doubles to round trip), with and without the noise fit."""

import numpy as np
import pytest

import imutk
from conftest import command_json, same_document, shared


def test_deviations_and_fit_equal_the_commands_json(synth_log):
    command = command_json("allan-variance", synth_log, "--deviation", "oadev,mdev", "--fit")
    analysis = imutk.analyse(synth_log, deviations=["oadev", "mdev"], fit=True)
    same_document(analysis, command)
    gx = analysis.curve("gx", "oadev")
    assert gx.noise.fit.N.value > 0 and gx.noise.fit.N.units == command["results"][0]["noise"]["fit"]["N"]["units"]
    np.testing.assert_array_equal(gx.dev, [p["dev"] for p in command["results"][0]["points"]])
    assert np.all(gx.lo < gx.dev) and np.all(gx.dev < gx.hi)


def test_options_are_the_commands_options(white_log):
    path, _, _ = white_log
    command = command_json("allan-variance", path, "--columns", "gx", "--taus", "decade", "--confidence", "0.95",
                           "--noise-id", "stable32", "--deviation", "adev,totdev")
    python = imutk.analyse(path, columns=["gx"], taus="decade", confidence=0.95, noise_id="stable32",
                           deviations=["adev", "totdev"], threads=1)
    same_document(python, command)


def test_a_log_already_read_gives_the_same_document(white_log):
    path, _, _ = white_log
    log = imutk.read_log(path)
    same_document(imutk.analyse(log, fit=True, fit_range=(None, 20.0)),
                  command_json("allan-variance", path, "--fit", "--fit-range", ":20"))


def test_listed_taus(white_log):
    path, _, _ = white_log
    same_document(imutk.analyse(path, taus=[0.02, 0.2, 2.0]),
                  command_json("allan-variance", path, "--taus", "0.02,0.2,2"))


def test_real_epfl_gyro_log_with_fit():
    path = shared("real/epfl_gyro_100hz.csv")
    same_document(imutk.analyse(path, fit=True), command_json("allan-variance", path, "--fit"))


def test_thesis_gyro_readings_with_fit():
    path = shared("thesis/Gyroreadings.mat")
    same_document(imutk.analyse(path, fit=True, variable="GyroData", scale=0.00875, units="deg/s", rate=95),
                  command_json("allan-variance", path, "--fit", "--variable", "GyroData", "--scale", "0.00875",
                               "--units", "deg/s", "--rate", "95"))


@pytest.mark.parametrize("arguments, error", [
    (dict(deviations=["oadev", "bogus"]), imutk.UsageError),
    (dict(deviations=["mdev"], fit=True), imutk.UsageError),
    (dict(fit_range=(1.0, 2.0)), imutk.UsageError),
    (dict(fit=True, fit_range=(5.0, 1.0)), imutk.UsageError),
    (dict(taus="weekly"), imutk.UsageError),
    (dict(confidence=1.0), imutk.UsageError),
    (dict(threads=-1), imutk.UsageError),
    (dict(columns=["nope"]), imutk.InputError),  # as allan-variance: exit 3
])
def test_bad_arguments(white_log, arguments, error):
    path, _, _ = white_log
    with pytest.raises(error):
        imutk.analyse(path, **arguments)


def test_reading_options_with_a_log_are_refused(white_log):
    path, _, _ = white_log
    with pytest.raises(imutk.UsageError, match="already read"):
        imutk.analyse(imutk.read_log(path), columns=["gx"])
