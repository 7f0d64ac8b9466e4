"""imutk.fleet on a Dask LocalCluster of two workers: one task per generated log, the rows gathered in the logs'
order equal the serial run's, a bad log is a row naming its error, and the HTML summary and CSV are written."""
import csv

import pytest

import imutk
import imutk.fleet
from conftest import command

distributed = pytest.importorskip("distributed")


@pytest.fixture(scope="module")
def fleet_folder(tmp_path_factory):
    folder = tmp_path_factory.mktemp("fleet")
    for seed in range(1, 5):
        command("imu-synth", "-o", folder / ("robot%d.csv" % seed), "--rate", 100, "--duration", "60s", "--seed", seed,
                "--channel", "gx:units=deg/s,white=0.01,rw=0.0005", "--quiet")
    (folder / "robot9.csv").write_text("t,gx\n0,1\n1,oops\n")
    (folder / "notes.md").write_text("not a log")
    return folder


def test_two_workers_give_the_serial_table(fleet_folder, tmp_path):
    serial = imutk.fleet.analyse_logs(fleet_folder, fit=True)
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster, \
            distributed.Client(cluster) as client:
        parallel = imutk.fleet.analyse_logs(fleet_folder, client=client, fit=True)
    assert parallel.rows == serial.rows
    assert parallel.logs == [str(fleet_folder / ("robot%d.csv" % i)) for i in (1, 2, 3, 4, 9)]
    good = [row for row in parallel.rows if not row["error"]]
    assert len(good) == 4 and all(row["N"] > 0 and row["channel"] == "gx" for row in good)
    assert [row["exit_code"] for row in parallel.failed] == [3]
    assert "InputError" in parallel.failed[0]["error"]
    parallel.write_html(tmp_path / "fleet.html")
    parallel.write_csv(tmp_path / "fleet.csv")
    page = (tmp_path / "fleet.html").read_text()
    assert "5 logs, 5 rows, 1 logs failed" in page and "robot9.csv" in page
    with open(tmp_path / "fleet.csv", newline="") as stream:
        rows = list(csv.DictReader(stream))
    assert len(rows) == 5 and float(rows[0]["N"]) == good[0]["N"]


def test_a_list_of_logs_and_bad_arguments(fleet_folder, tmp_path):
    table = imutk.fleet.analyse_logs([fleet_folder / "robot2.csv"], deviations=["oadev", "mdev"])
    assert [row["deviation"] for row in table.rows] == ["oadev", "mdev"]
    with pytest.raises(imutk.UsageError):
        imutk.fleet.analyse_logs(tmp_path / "absent")
    with pytest.raises(imutk.UsageError):
        imutk.fleet.analyse_logs(tmp_path)  # no logs in it
    with pytest.raises(imutk.UsageError):
        table.write_html(tmp_path / "absent" / "fleet.html")


def test_a_task_runs_the_library_on_one_thread(fleet_folder, monkeypatch):
    """The cluster's workers are the parallelism: each task asks the library for one thread, unless told."""
    asked = []
    real = imutk.analyse

    def spy(path, **options):
        asked.append(options["threads"])
        return real(path, **options)

    monkeypatch.setattr(imutk, "analyse", spy)
    imutk.fleet.analyse_logs([fleet_folder / "robot1.csv"])
    imutk.fleet.analyse_logs([fleet_folder / "robot1.csv"], threads=2)
    assert asked == [1, 2]
