"""The placement study, Kalman tuning and balance simulation from Python equal placement-compare's results.json,
qr-tune's and balance-sim's JSON on the same inputs."""
import json

import pytest

import imutk
from conftest import command, command_json, numbers, shared

VOLATILE = ("provenance",)  # the tool name, command line and time of the run


def comparable(document):
    return json.dumps({k: v for k, v in document.items() if k not in VOLATILE}, sort_keys=True)


@pytest.fixture(scope="module")
def thesis_study(tmp_path_factory):
    manifest = shared("thesis/placements.json")
    out = tmp_path_factory.mktemp("thesis")
    command("placement-compare", manifest, "-o", out, "--format", "json", "--quiet")
    return manifest, json.loads((out / "results.json").read_text())


def test_placement_study_equals_results_json(thesis_study, tmp_path):
    manifest, expected = thesis_study
    study = imutk.placement_study(manifest, out_dir=tmp_path, formats="json")
    assert comparable(study) == comparable(expected)
    assert study.written == [str(tmp_path / "results.json")]
    assert study.groups[0].pooled_std == expected["groups"][0]["pooled_std"]
    assert study.provenance.tool.startswith("imutk (Python)")


def test_kalman_tuning_equals_qr_tune(synth_log, tmp_path):
    fit = imutk.analyse(synth_log, columns=["gx"], fit=True)
    fit_file = tmp_path / "fit.json"
    fit_file.write_text(json.dumps(fit))
    expected = command_json("qr-tune", "--noise", fit_file, "--gyro-channel", "gx", "--angle-std", "0.42", "--rate", 50)
    tuned = imutk.tune_kalman(fit_file, rate=50, gyro_channel="gx", angle_std=0.42)
    assert numbers(tuned) == numbers(expected) and len(numbers(expected)) > 20
    assert tuned.keys() == expected.keys() and tuned.basis == expected["basis"]
    from_dict = imutk.tune_kalman(fit, rate=50, gyro_channel="gx", angle_std=0.42)
    assert from_dict.Q_angle == expected["Q_angle"] and from_dict.R_measure == expected["R_measure"]


def test_placement_tuning_equals_qr_tune(thesis_study, synth_log, tmp_path):
    manifest, expected_results = thesis_study
    results = tmp_path / "results.json"
    results.write_text(json.dumps(expected_results))
    fit_file = tmp_path / "fit.json"
    fit_file.write_text(json.dumps(imutk.analyse(synth_log, columns=["gx"], fit=True)))
    expected = command_json("qr-tune", "--placements", results, "--gyro-noise", fit_file, "--rate", 50)
    tuned = imutk.tune_placements(results, fit_file, rate=50)
    assert numbers(tuned) == numbers(expected) and len(numbers(expected)) > 100
    assert [group["name"] for group in tuned["groups"]] == [group["name"] for group in expected["groups"]]
    assert len(tuned.groups) == len(expected_results["groups"])


def test_balance_simulation_equals_balance_sim():
    expected = command_json("balance-sim", "--plant", imutk.DEFAULT_PLANT, "--runs", 8, "--duration", 2,
                            "--controller", "lqr", "--rate", 200, "--seed", 4)
    prediction = imutk.simulate_balance(runs=8, duration=2.0, controller="lqr", rate=200, seed=4, threads=2)
    assert numbers(prediction, skip=("wall_seconds",)) == numbers(expected, skip=("wall_seconds",))
    assert len(numbers(expected)) > 50
    assert prediction.groups[0].runs == 8


@pytest.mark.parametrize("call, error", [
    (lambda: imutk.simulate_balance(controller="bang-bang", runs=2, duration=1.0), imutk.UsageError),
    (lambda: imutk.simulate_balance(runs=2, duration=-1.0), imutk.UsageError),
    (lambda: imutk.simulate_balance(plant="/no/such/plant.json", runs=2), imutk.IoError),
    (lambda: imutk.tune_kalman({"results": []}, rate=50, angle_std=0.4), imutk.InputError),
    (lambda: imutk.tune_kalman("/no/such/fit.json", rate=50, angle_std=0.4), imutk.IoError),
    (lambda: imutk.tune_kalman({}, rate=0, angle_std=0.4), imutk.UsageError),
    (lambda: imutk.placement_study("/no/such/manifest.json"), imutk.IoError),
    (lambda: imutk.placement_study(__file__, criterion="loudest"), imutk.UsageError),
])
def test_bad_arguments(call, error):
    with pytest.raises(error):
        call()
