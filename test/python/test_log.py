"""imutk.read_log: every format through the library's one entry point, channels as numpy views without copies,
units and the recording metadata as the commands' JSON reports them, and the documented exceptions."""
import gc
import os
import threading

import numpy as np
import pytest

import imutk
from conftest import command, command_json, shared, without_timings


def test_channels_are_the_files_values_as_read_only_views(white_log):
    path, rate, channels = white_log
    log = imutk.read_log(path)
    assert log.channel_names == ["gx", "gy"] and log.rate_hz == pytest.approx(rate, rel=1e-9)
    assert log.units == {"gx": "deg/s", "gy": "deg/s"} and len(log) == 3000
    np.testing.assert_array_equal(log.channels["gx"], channels["gx"])
    first, second = log.channels["gy"], log.channels["gy"]
    assert np.shares_memory(first, second)  # both views of the library's own vector: no copy per access
    assert not first.flags.writeable
    with pytest.raises(ValueError):
        first[0] = 1.0
    np.testing.assert_allclose(log.time_s[:3], [0.0, 0.02, 0.04], rtol=1e-12)


def test_a_view_keeps_its_log_alive(white_log):
    path, _, channels = white_log
    view = imutk.read_log(path).channels["gx"]
    gc.collect()
    np.testing.assert_array_equal(view, channels["gx"])


def test_metadata_is_the_commands_input_section(white_log):
    path, _, _ = white_log
    metadata = dict(imutk.read_log(path).metadata)
    expected = command_json("allan-variance", path)["input"]
    for key in ("read_s", "compute_s"):
        metadata.pop(key), expected.pop(key)
    assert metadata == expected
    assert metadata["recording"] is None and metadata["has_time"] is True


def test_reading_options_mean_what_the_commands_options_mean(white_log):
    path, _, channels = white_log
    log = imutk.read_log(path, columns=["gy"], scale=2.0, units="rad/s")
    assert log.channel_names == ["gy"] and log.units == {"gy": "rad/s"}
    np.testing.assert_allclose(log.channels["gy"], 2.0 * channels["gy"], rtol=1e-15)
    log = imutk.read_log(path, scale={"gx": 0.5}, units={"gx": "g"})
    np.testing.assert_allclose(log.channels["gx"], 0.5 * channels["gx"], rtol=1e-15)
    assert log.units["gx"] == "g"


def test_from_arrays_copies_and_checks(white_log):
    _, rate, channels = white_log
    log = imutk.Log.from_arrays({"gx": channels["gx"]}, rate, units="deg/s")
    assert log.samples == 3000 and log.units == {"gx": "deg/s"} and log.time_s is None
    assert not np.shares_memory(log.channels["gx"], channels["gx"])
    with pytest.raises(imutk.InputError, match="sample 2 is not finite"):
        imutk.Log.from_arrays({"gx": np.array([1.0, 2.0, np.nan])}, 10.0)
    with pytest.raises(imutk.InputError, match="has 2 samples"):
        imutk.Log.from_arrays({"a": np.ones(3), "b": np.ones(2)}, 10.0)
    with pytest.raises(imutk.UsageError):
        imutk.Log.from_arrays({"a": np.ones(3)}, -1.0)


def test_errors_carry_the_commands_exit_codes(tmp_path):
    with pytest.raises(imutk.IoError) as caught:
        imutk.read_log(tmp_path / "absent.csv")
    assert caught.value.exit_code == 4 and isinstance(caught.value, OSError)
    bad = tmp_path / "bad.csv"
    bad.write_text("t,gx\n" + "".join("%d,%d\n" % (i, i) for i in range(20)) + "20,abc\n")
    with pytest.raises(imutk.InputError) as caught:
        imutk.read_log(bad)
    assert caught.value.exit_code == 3 and caught.value.line == 22 and str(bad) in caught.value.file
    with pytest.raises(imutk.UsageError, match="unknown keyword 'colums'"):
        imutk.read_log(bad, colums=["gx"])
    with pytest.raises(imutk.UsageError, match="rate"):
        imutk.read_log(bad, rate=-5)


def test_real_epfl_gyro_log():
    log = imutk.read_log(shared("real/epfl_gyro_100hz.csv"))
    assert log.channel_names == ["gx"] and log.units == {"gx": "rad/s"}
    assert log.samples > 400000 and log.rate_hz == pytest.approx(100.0, rel=1e-6)


def test_thesis_mat_file():
    path = shared("thesis/Gyroreadings.mat")
    options = dict(variable="GyroData", scale=0.00875, units="deg/s", rate=95)
    log = imutk.read_log(path, **options)
    assert log.samples > 10000 and log.units == {name: "deg/s" for name in log.channel_names}
    expected = command_json("allan-variance", path, "--variable", "GyroData", "--scale", "0.00875", "--units", "deg/s",
                            "--rate", "95")
    assert without_timings({"input": log.metadata}) == without_timings({"input": expected["input"]})


def test_threads_is_the_readers_worker_count(tmp_path):
    """threads=1 starts no worker thread, threads=2 one beside the caller: the process's OS threads, sampled by a
    watcher thread while the text reader parses a 30 MB log (the GIL is released, so the watcher keeps sampling)."""
    path = tmp_path / "long.csv"
    command("imu-synth", "-o", path, "--rate", 200, "--duration", "20min", "--seed", 4, "--preset", "mpu6050-6axis",
            "--quiet")

    def most_threads(threads):
        seen, stop = [0], threading.Event()

        def watch():
            while not stop.is_set():
                seen[0] = max(seen[0], len(os.listdir("/proc/self/task")))

        watcher = threading.Thread(target=watch)
        watcher.start()
        while seen[0] == 0:
            pass
        baseline = seen[0]  # this thread, the watcher and whatever the interpreter runs already
        for _ in range(3):
            imutk.read_log(path, threads=threads)
        stop.set()
        watcher.join()
        return seen[0] - baseline

    assert most_threads(1) == 0
    assert most_threads(2) == 1
