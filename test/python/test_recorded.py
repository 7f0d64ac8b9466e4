"""imutk.read_log and imutk.analyse on the recorded formats (PX4 ULog, MCAP, ROS 2 .db3, ROS 1 bag) that the C++
tests build (test/io/recorded/make_logs.sh, the io_recorded_logs ctest fixture): the channels are the reference
CSV's values, the metadata and the analysis are the command's JSON, gaps are analysed across, and threads= changes
no value."""
import json
import os
import subprocess
import sys

import numpy as np
import pytest

import imutk
from conftest import BUILD, command_json, same_document, without_timings

RECORDED = BUILD / "test-data" / "recorded"
FORMATS = {"imu.ulg": "ulog", "imu_zstd.mcap": "mcap", "imu.db3": "ros2-sqlite3", "imu_lz4.bag": "ros1-bag"}


def recorded(name):
    path = RECORDED / name
    if not path.exists():
        if os.environ.get("CI") == "true":
            pytest.fail("CI=true but %s was not generated (ctest -R io_recorded_logs)" % path)
        pytest.skip("%s not generated (run ctest -R io_recorded_logs)" % path)
    return path


def reference(name):
    """The CSV holding the same samples: the ULog's own (float32 values, microsecond times) or the ROS one."""
    return imutk.read_log(recorded("imu_ulog.csv" if name.endswith(".ulg") else "imu.csv"))


@pytest.mark.parametrize("name", sorted(FORMATS))
def test_read_log_gives_the_reference_csvs_values(name):
    log = imutk.read_log(recorded(name))
    csv = reference(name)
    assert log.channel_names == csv.channel_names == ["gyro_x", "gyro_y", "gyro_z", "accel_x", "accel_y", "accel_z"]
    assert log.units == csv.units and log.samples == 2000
    assert log.rate_hz == pytest.approx(200.0, rel=1e-9)
    for channel in log.channel_names:
        np.testing.assert_array_equal(log.channels[channel], csv.channels[channel])
    recording = log.metadata["recording"]
    assert recording["format"] == FORMATS[name] and recording["messages"] == 2000
    assert recording["topic"] == ("sensor_combined:0" if name.endswith(".ulg") else "/imu")


@pytest.mark.parametrize("name", sorted(FORMATS))
def test_metadata_and_analysis_are_the_commands_json(name):
    path = recorded(name)
    expected = command_json("allan-variance", path, "--columns", "gyro_x,accel_z", "--fit")
    log = imutk.read_log(path, columns=["gyro_x", "accel_z"])
    assert without_timings({"input": log.metadata}) == without_timings({"input": expected["input"]})
    same_document(imutk.analyse(path, columns=["gyro_x", "accel_z"], fit=True), expected)


@pytest.mark.parametrize("name", ["imu_gaps.ulg", "imu_gaps.db3", "imu_gaps_zstd.mcap", "imu_gaps.bag"])
def test_dropouts_are_analysed_across(name):
    path = recorded(name)
    analysis = imutk.analyse(path, columns=["gyro_x"])
    source = analysis["input"]
    assert source["gaps"] == 8 and source["samples"] == 2000 - sum(range(3, 11))
    assert [gap["missing_samples"] for gap in source["gap_list"]] == list(range(3, 11))
    assert source["gaps_analysed_across"] is True
    same_document(analysis, command_json("allan-variance", path, "--columns", "gyro_x"))
    with pytest.raises(imutk.InputError, match="gap in the time column"):  # as --strict-gaps
        imutk.read_log(path, strict_gaps=True)


def test_several_imu_topics_and_a_bad_topic():
    path = recorded("imu_two.db3")
    with pytest.raises(imutk.UsageError, match="/imu2"):
        imutk.read_log(path)
    assert imutk.read_log(path, topic="/imu2").samples == 100
    with pytest.raises(imutk.InputError, match="not an IMU message type"):
        imutk.read_log(recorded("imu_two.bag"), topic="/rosout_text")


@pytest.mark.parametrize("name", ["imu.csv", "imu_zstd.mcap"])
def test_threads_change_no_value(name):
    path = recorded(name)
    many, one = imutk.read_log(path, threads=0), imutk.read_log(path, threads=1)
    for channel in many.channel_names:
        np.testing.assert_array_equal(many.channels[channel], one.channels[channel])
    for bad in (-1, 1.5, True, "2"):
        with pytest.raises(imutk.UsageError, match="threads"):
            imutk.read_log(path, threads=bad)


def test_a_binary_log_on_standard_input_is_spooled():
    """read_log("-") in a Python process whose standard input is a pipe holding a ULog: the file's values."""
    path = recorded("imu.ulg")
    script = "import imutk, json; print(json.dumps(imutk.read_log('-').channels['gyro_x'].tolist()))"
    with open(path, "rb") as log:
        feed = subprocess.Popen(["cat"], stdin=log, stdout=subprocess.PIPE)
        run = subprocess.run([sys.executable, "-c", script], stdin=feed.stdout, capture_output=True, text=True)
        feed.stdout.close()
        feed.wait()
    assert run.returncode == 0, run.stderr
    assert json.loads(run.stdout) == imutk.read_log(path).channels["gyro_x"].tolist()
