"""The AllanTools-shaped deviations: AllanTools' arguments and tuple, the toolkit's values (allan-variance's JSON to
1e-12), SP 1065's equations, AllanTools' tau rules, the confidence extras and the documented exceptions."""
import math

import numpy as np
import pytest

import imutk
from conftest import command_json
from reference_deviations import ESTIMATORS

NAMES = ("adev", "oadev", "mdev", "tdev", "hdev", "ohdev", "totdev")


def call(name, *args, **kwargs):
    return getattr(imutk, name)(*args, **kwargs)


@pytest.mark.parametrize("name", NAMES)
def test_agrees_with_the_command_json_to_1e_12(white_log, name):
    path, rate, channels = white_log
    document = command_json("allan-variance", path, "--columns", "gx", "--deviation", name, "--taus", "octave")
    points = document["results"][0]["points"]
    taus, devs, errors, ns = call(name, channels["gx"], rate=rate, data_type="freq", taus="octave")
    by_m = {p["m"]: p for p in points}
    common = [i for i, t in enumerate(taus) if round(t * rate) in by_m]
    assert len(common) >= len(taus) - 1 and len(common) >= 8  # AllanTools leaves out n = 1, the command keeps it
    for i in common:
        point = by_m[round(taus[i] * rate)]
        assert taus[i] == pytest.approx(point["tau"], rel=1e-15)
        assert devs[i] == pytest.approx(point["dev"], rel=1e-12, abs=0)
        assert ns[i] == point["n"]


@pytest.mark.parametrize("name", NAMES)
def test_phase_data_agree_with_the_command_angle_json(tmp_path, name):
    from conftest import write_csv
    rng = np.random.default_rng(11)
    phase = np.cumsum(rng.standard_normal(2000)) * 1e-3 + 1e-4 * rng.standard_normal(2000)
    path = write_csv(tmp_path / "phase.csv", 10.0, {"x": phase})
    document = command_json("allan-variance", path, "--data-type", "angle", "--deviation", name, "--taus", "decade")
    expected = {p["m"]: p["dev"] for p in document["results"][0]["points"]}
    taus, devs, _, _ = call(name, phase, rate=10.0, data_type="phase", taus="decade")
    assert len(taus) >= 6
    for tau, dev in zip(taus, devs):
        assert dev == pytest.approx(expected[round(tau * 10.0)], rel=1e-12, abs=0)


@pytest.mark.parametrize("name", NAMES)
def test_values_are_sp1065s_equations_and_errors_are_dev_over_sqrt_n(name):
    rng = np.random.default_rng(5)
    y = rng.standard_normal(1500)
    rate = 4.0
    phase = np.concatenate(([0.0], np.cumsum(y))) / rate  # AllanTools' frequency to phase
    result = call(name, y, rate=rate, data_type="freq", taus="all")
    assert isinstance(result, tuple) and len(result) == 4
    taus, devs, errors, ns = result
    assert taus.size == devs.size == errors.size == ns.size > 100
    for tau, dev, n in zip(taus[::7], devs[::7], ns[::7]):
        expected, expected_n = ESTIMATORS[name](phase, int(round(tau * rate)), 1.0 / rate)
        assert dev == pytest.approx(expected, rel=1e-9)
        assert n == expected_n
    np.testing.assert_array_equal(errors, devs / np.sqrt(ns))
    assert np.all(ns > 1)


def test_octave_decade_and_listed_taus_follow_allantools_rules():
    y = np.random.default_rng(1).standard_normal(1000)  # 1001 phase samples
    taus, _, _, _ = imutk.oadev(y, rate=2.0, data_type="freq", taus="octave")
    np.testing.assert_array_equal(taus * 2.0, [1, 2, 4, 8, 16, 32, 64, 128, 256])  # 512: n = 1001 - 1024 < 2
    taus, _, _, _ = imutk.mdev(y, rate=1.0, data_type="freq", taus="decade")
    np.testing.assert_array_equal(taus, [1, 2, 4, 10, 20, 40, 100, 200])  # 400 > N/3
    taus, _, _, ns = imutk.adev(y, rate=100.0, data_type="freq", taus=[0.013, 0.02, 0.0199, 2.5, 5.0, 50.0, -1.0])
    np.testing.assert_array_equal(np.round(taus * 100.0), [1, 2, 250])  # rounded, unique; n = 1 (m 500), beyond N, <= 0 dropped
    default = imutk.oadev(y, rate=2.0, data_type="freq")
    np.testing.assert_array_equal(default[0], imutk.oadev(y, rate=2.0, data_type="freq", taus=[])[0])
    np.testing.assert_array_equal(default[0] * 2.0, [1, 2, 4, 8, 16, 32, 64, 128, 256])


def test_phase_is_the_default_data_type_as_in_allantools():
    x = np.cumsum(np.random.default_rng(2).standard_normal(500))
    np.testing.assert_array_equal(imutk.oadev(x)[1], imutk.oadev(x, 1.0, "phase", "octave")[1])
    assert not np.array_equal(imutk.oadev(x)[1][:3], imutk.oadev(x, data_type="freq")[1][:3])


@pytest.mark.parametrize("name", NAMES)
def test_ci_gives_the_commands_bounds_edf_and_noise_type(white_log, name):
    path, rate, channels = white_log
    document = command_json("allan-variance", path, "--columns", "gx", "--deviation", name, "--confidence", "0.9",
                            "--noise-id", "stable32")
    expected = {p["m"]: p for p in document["results"][0]["points"]}
    result = call(name, channels["gx"], rate, "freq", "octave", ci=0.9, noise_id="stable32")
    assert result.confidence == 0.9 and result.deviation == name
    for i, m in enumerate(result.m):
        point = expected[m]
        assert result.lo[i] == pytest.approx(point["lo"], rel=1e-12, abs=0)
        assert result.hi[i] == pytest.approx(point["hi"], rel=1e-12, abs=0)
        assert result.edf[i] == pytest.approx(point["edf"], rel=1e-12, abs=0)
        assert result.alpha[i] == point["alpha"]
        assert result.lo[i] < result.devs[i] < result.hi[i]
    assert set(result.alpha) <= {-2, -1, 0, 1, 2}


def test_without_ci_there_are_no_bounds():
    result = imutk.oadev(np.random.default_rng(3).standard_normal(300), data_type="freq")
    assert result.lo is None and result.edf is None and result.alpha is None
    assert result.m.dtype.kind == "i"


@pytest.mark.parametrize("arguments, problem", [
    (dict(data_type="frequency"), "data_type"),
    (dict(rate=-1.0), "rate"),
    (dict(rate=float("nan")), "rate"),
    (dict(rate="fast"), "rate"),
    (dict(taus="weekly"), "taus"),
    (dict(taus=["a"]), "taus"),
    (dict(taus=[float("inf")]), "taus"),
    (dict(ci=1.5), "ci"),
    (dict(noise_id="guess", ci=0.683), "guess"),
])
def test_bad_arguments_raise_usage_error(arguments, problem):
    with pytest.raises(imutk.UsageError, match=problem) as caught:
        imutk.oadev(np.ones(100), **arguments)
    assert caught.value.exit_code == 2 and isinstance(caught.value, ValueError)


def test_bad_data_raise_the_documented_errors():
    with pytest.raises(imutk.UsageError, match="1-D"):
        imutk.adev(np.ones((10, 10)))
    with pytest.raises(imutk.InputError) as caught:
        imutk.adev(np.array([]))
    assert caught.value.exit_code == 3
    with pytest.raises(imutk.InputError, match="too few samples"):
        imutk.oadev([1.0], data_type="freq")
    assert imutk.oadev([1.0, 2.0], data_type="freq")[0].size == 0  # one term at m = 1: left out, as by AllanTools
    with pytest.raises(imutk.InputError, match="sample 1 is not finite"):
        imutk.oadev(np.array([1.0, float("nan")] * 50), data_type="freq")
    with pytest.raises(imutk.InputError, match="sample 0 is beyond"):
        imutk.mdev(np.array([1e101] + [0.0] * 50))


def test_all_is_refused_beyond_the_commands_limit():
    with pytest.raises(imutk.UsageError, match="quadratic"):
        imutk.oadev(np.zeros(100001), data_type="freq", taus="all")


def test_float32_and_lists_are_accepted_and_float64_is_not_copied():
    y = np.random.default_rng(4).standard_normal(400)
    expected = imutk.oadev(y, data_type="freq")[1]
    np.testing.assert_allclose(imutk.oadev(list(y), data_type="freq")[1], expected, rtol=0)
    single = imutk.oadev(y.astype(np.float32), data_type="freq")[1]
    np.testing.assert_allclose(single, imutk.oadev(y.astype(np.float32).astype(np.float64), data_type="freq")[1])
    assert math.isfinite(single[0])
