"""The numpy-only baseline of scripts/bench_allan.sh (issue 25): the same log, the overlapping Allan deviation at the
octave taus of every channel, without confidence bounds or noise identification, in the plainest fast numpy
(the C tokenizer of numpy.fromstring, cumulative sums, vectorised second differences; NIST SP 1065 eq. 11).
pandas and AllanTools are not installable here (neither Debian 12 nor npm has AllanTools), so this stands in for
them, and it does less work than the command: it is a floor for a Python pipeline, not a like-for-like tool.
Usage: python3 numpy_oadev.py LOG.csv   (header line, a time column first, comma-separated numbers)
Prints: "numpy-only OADEV: read X s, compute Y s, C channels, P points"."""
import sys
import time

import numpy as np


def main(path):
    start = time.perf_counter()
    with open(path, "rb") as f:
        header = f.readline().decode()
        text = f.read()
    columns = header.count(",") + 1
    values = np.fromstring(text.replace(b"\n", b","), sep=",")  # noqa: NPY deprecated but the fast C path
    del text
    table = values.reshape(-1, columns)
    read = time.perf_counter() - start
    start = time.perf_counter()
    time_s = table[:, 0]
    rate = 1.0 / np.median(np.diff(time_s))
    points = 0
    for c in range(1, columns):
        y = table[:, c]
        x = np.concatenate(([0.0], np.cumsum(y - y.mean()) / rate))
        m = 1
        while 2 * m < x.size:
            d = x[2 * m:] - 2.0 * x[m:-m] + x[: x.size - 2 * m]
            tau = m / rate
            _ = np.sqrt(np.dot(d, d) / (2.0 * tau * tau * d.size))
            points += 1
            m *= 2
    compute = time.perf_counter() - start
    print(f"numpy-only OADEV: read {read:.2f} s, compute {compute:.2f} s, {columns - 1} channels, {points} points")


if __name__ == "__main__":
    main(sys.argv[1])
