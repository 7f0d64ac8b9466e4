"""Long calls release the GIL: a Python thread counting in a loop keeps counting while imutk.oadev and
imutk.read_log work. The measure is the share of the call's time the counter ran at its own speed (measured just
before, under the same load): 0.45 to 0.98 measured for oadev at load averages 11 on 2 cores (its own threads take
the cores), 0.005 to 0.013 for a call that holds the GIL (sorted() of 3 million floats); the bound is 0.1. The call
is repeated for half a second, so that a fast machine still gives a long enough window."""
import threading
import time

import numpy as np

import imutk
from conftest import command


class Counter:
    """A thread incrementing a counter until stopped; `rate` is its increments per second with the GIL free."""

    def __init__(self):
        self.count = 0
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._run, daemon=True)

    def _run(self):
        while not self._stop.is_set():
            self.count += 1

    def __enter__(self):
        self._thread.start()
        start, before = time.perf_counter(), self.count
        time.sleep(0.2)  # the main thread sleeps without the GIL: the counter's own speed
        self.rate = (self.count - before) / (time.perf_counter() - start)
        return self

    def __exit__(self, *_):
        self._stop.set()
        self._thread.join()


def counted_during(call, at_least=0.5):
    """The share of the time the counter thread kept counting at its own speed while call() ran, repeated until
    `at_least` seconds have passed (100 switch intervals: long enough to tell, however fast the machine)."""
    with Counter() as counter:
        before = counter.count
        start = time.perf_counter()
        while time.perf_counter() - start < at_least:
            call()
        elapsed = time.perf_counter() - start
        during = counter.count - before
    return during / (counter.rate * elapsed)


def test_oadev_releases_the_gil():
    data = np.random.default_rng(1).standard_normal(4_000_000)
    share = counted_during(lambda: imutk.oadev(data, rate=100.0, data_type="freq", taus="octave", ci=0.683))
    assert share > 0.1, share


def test_read_log_releases_the_gil(tmp_path):
    path = tmp_path / "long.csv"
    command("imu-synth", "-o", path, "--rate", 200, "--duration", "40min", "--seed", 5, "--preset", "mpu6050-6axis",
            "--quiet")
    share = counted_during(lambda: imutk.read_log(path, threads=1))
    assert share > 0.1, share
