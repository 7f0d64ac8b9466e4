"""Straight numpy transcriptions of NIST SP 1065's estimators on phase data x (the equations named), written for
the tests only: slow where it does not matter, and independent of the toolkit's kernels."""
import numpy as np


def adev(x, m, tau0):  # eq. (7) on x decimated by m
    xs = x[::m]
    d = xs[2:] - 2 * xs[1:-1] + xs[:-2]
    return np.sqrt(np.sum(d * d) / (2 * (m * tau0) ** 2 * d.size)), d.size


def oadev(x, m, tau0):  # eq. (11)
    d = x[2 * m:] - 2 * x[m:-m] + x[:-2 * m]
    return np.sqrt(np.sum(d * d) / (2 * (m * tau0) ** 2 * d.size)), d.size


def mdev(x, m, tau0):  # eq. (14): sums of m consecutive second differences
    d = x[2 * m:] - 2 * x[m:x.size - m] + x[:x.size - 2 * m]
    c = np.concatenate(([0.0], np.cumsum(d)))
    s = c[m:] - c[:-m]
    return np.sqrt(np.sum(s * s) / (2 * m * m * (m * tau0) ** 2 * s.size)), s.size


def tdev(x, m, tau0):  # eq. (15)
    dev, n = mdev(x, m, tau0)
    return m * tau0 * dev / np.sqrt(3.0), n


def hdev(x, m, tau0):  # eq. (18) on x decimated by m
    xs = x[::m]
    d = xs[3:] - 3 * xs[2:-1] + 3 * xs[1:-2] - xs[:-3]
    return np.sqrt(np.sum(d * d) / (6 * (m * tau0) ** 2 * d.size)), d.size


def ohdev(x, m, tau0):  # eq. (20)
    n = x.size
    d = x[3 * m:] - 3 * x[2 * m:n - m] + 3 * x[m:n - 2 * m] - x[:n - 3 * m]
    return np.sqrt(np.sum(d * d) / (6 * (m * tau0) ** 2 * d.size)), d.size


def totdev(x, m, tau0):  # eq. (25): x reflected about both end points, x*(1-j) = 2x(1) - x(1+j), j = 1..N-2
    n = x.size
    inner = x[n - 2:0:-1]
    extended = np.concatenate((2 * x[0] - inner, x, 2 * x[-1] - inner))
    centre = np.arange(1, n - 1) + (n - 2)
    d = extended[centre - m] - 2 * extended[centre] + extended[centre + m]
    return np.sqrt(np.sum(d * d) / (2 * (m * tau0) ** 2 * (n - 2))), n - 2


ESTIMATORS = {"adev": adev, "oadev": oadev, "mdev": mdev, "tdev": tdev, "hdev": hdev, "ohdev": ohdev, "totdev": totdev}
