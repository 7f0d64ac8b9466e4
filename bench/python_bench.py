#!/usr/bin/env python3
"""imutk.oadev against a numpy-only overlapping ADEV (and AllanTools, when it is installed) on 10^7 samples with
octave taus, and the call overhead on 1000 samples. Not a timed test: its figures go into the README.

usage: PYTHONPATH=build/python python3 bench/python_bench.py [--samples 10000000] [--repeats 3]
"""
import argparse
import os
import statistics
import time

import numpy as np

import imutk


def numpy_oadev(y, rate):
    """The numpy baseline: AllanTools' algorithm in plain numpy (phase by cumsum, one vectorised pass per tau)."""
    x = np.concatenate(([0.0], np.cumsum(y))) / rate
    top = int(np.floor(np.log2(x.size)))
    taus, devs = [], []
    for m in (2 ** k for k in range(top + 1)):
        if x.size - 2 * m < 2:
            break
        d = x[2 * m:] - 2.0 * x[m:-m] + x[:-2 * m]
        taus.append(m / rate)
        devs.append(np.sqrt(np.mean(d * d) / 2.0) / (m / rate))
    return np.array(taus), np.array(devs)


def best(function, repeats):
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        result = function()
        times.append(time.perf_counter() - start)
    return min(times), statistics.median(times), result


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--samples", type=int, default=10_000_000)
    parser.add_argument("--repeats", type=int, default=3)
    arguments = parser.parse_args()
    rate = 100.0
    y = np.random.default_rng(1).standard_normal(arguments.samples)
    print("load average before: %.2f %.2f %.2f; %d cores" % (*os.getloadavg(), os.cpu_count()))

    fast, fast_median, (taus, devs, _, _) = best(lambda: imutk.oadev(y, rate, "freq", "octave"), arguments.repeats)
    print("imutk.oadev, %d samples, %d octave taus: best %.3f s, median %.3f s" %
          (y.size, taus.size, fast, fast_median))
    ci, ci_median, _ = best(lambda: imutk.oadev(y, rate, "freq", "octave", ci=0.683), arguments.repeats)
    print("imutk.oadev with ci=0.683 (noise id, edf, bounds): best %.3f s, median %.3f s" % (ci, ci_median))
    slow, slow_median, (ref_taus, ref_devs) = best(lambda: numpy_oadev(y, rate), arguments.repeats)
    common = min(taus.size, ref_taus.size)
    agreement = np.max(np.abs(devs[:common] / ref_devs[:common] - 1.0))
    print("numpy-only OADEV, %d taus: best %.3f s, median %.3f s; ratio %.1fx; largest relative difference %.1e" %
          (ref_taus.size, slow, slow_median, slow / fast, agreement))
    try:
        import allantools
    except ImportError:
        print("AllanTools: not installed (no Debian package), no ratio against it")
    else:
        at, at_median, _ = best(lambda: allantools.oadev(y, rate=rate, data_type="freq", taus="octave"),
                                arguments.repeats)
        print("AllanTools %s oadev: best %.3f s, median %.3f s; ratio %.1fx" %
              (allantools.__version__, at, at_median, at / fast))

    small = y[:1000]
    calls = 2000
    factors = imutk.averaging_factors("octave", rate, small.size + 1)[:-1].tolist()
    for label, function in (("imutk.oadev", lambda: imutk.oadev(small, rate, "freq", "octave")),
                            ("of which imutk._core.deviation", lambda: imutk._core.deviation(small, rate, "rate",
                                                                                              "oadev", factors)),
                            ("numpy-only", lambda: numpy_oadev(small, rate))):
        times = []
        for _ in range(5):
            start = time.perf_counter()
            for _ in range(calls):
                function()
            times.append((time.perf_counter() - start) / calls)
        print("%s, 1000 samples, octave: %.1f us per call (best of 5 x %d calls)" % (label, min(times) * 1e6, calls))
    print("load average after: %.2f %.2f %.2f" % os.getloadavg())


if __name__ == "__main__":
    main()
