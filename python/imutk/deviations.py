"""The Allan deviation family with AllanTools' calls (``import imutk as allantools`` works for these).

``adev oadev mdev hdev ohdev tdev totdev(data, rate=1.0, data_type="phase", taus=None)`` take AllanTools' arguments
with its meaning and return its tuple ``(taus_used, devs, errors, ns)``:

- ``data_type``: ``"phase"`` (phase samples x, AllanTools' default; an IMU angle) or ``"freq"`` (frequency samples
  y; an IMU rate such as a gyro's deg/s);
- ``taus``: a list or array of taus in seconds (each rounded to the nearest averaging factor m = round(tau * rate),
  duplicates removed), ``"octave"`` (m = 1, 2, 4, ... up to 2^floor(log2 N)), ``"decade"`` (1, 2, 4, 10, 20, 40,
  ...), ``"log10"`` (about 10 per decade) or ``"all"`` (every m), N being the number of phase samples; ``None`` or
  ``[]``: octave;
- ``errors`` = devs / sqrt(ns), ``ns`` the number of terms of each estimate (as AllanTools counts them: float
  arrays); a tau whose estimate has one term or none is left out, as AllanTools leaves it out.

Where the toolkit differs: taus beyond the toolkit's largest averaging factor for the estimator
(``imutk._core.max_averaging_factor``: ADEV, OADEV, TOTDEV (N-1)/2; MDEV, TDEV N/3; HDEV, OHDEV (N-1)/3) are left
out (AllanTools computes TOTDEV up to N-2); ``"all"`` is refused above 100 000 samples (quadratic cost), as the
command refuses it.

What AllanTools lacks: ``ci=0.683`` (any two-sided level) adds Greenhall-Riley / SP 1065 confidence bounds, the
equivalent degrees of freedom and the identified power-law noise exponent of each tau (``noise_id="monotone"`` or
``"stable32"``, as ``allan-variance --noise-id``). The result is a ``DeviationResult``: it unpacks as AllanTools'
4-tuple and has the attributes ``taus devs errors ns m lo hi edf alpha`` (the last four None without ``ci``).
"""
import math

import numpy as np

from . import _core
from .errors import InputError, UsageError

_DATA_TYPES = {"phase": "angle", "freq": "rate"}
ALL_TAUS_SAMPLE_LIMIT = 100000


class DeviationResult(tuple):
    """``(taus, devs, errors, ns)``, AllanTools' result, with the toolkit's extras as attributes."""

    def __new__(cls, taus, devs, errors, ns, **extras):
        result = super().__new__(cls, (taus, devs, errors, ns))
        result.taus, result.devs, result.errors, result.ns = taus, devs, errors, ns
        for name in ("m", "lo", "hi", "edf", "alpha", "confidence", "deviation", "data_type"):
            setattr(result, name, extras.get(name))
        return result


def _rate(rate):
    try:
        value = float(rate)
    except (TypeError, ValueError):
        raise UsageError("rate must be a number of samples per second, got %r" % (rate,)) from None
    if not math.isfinite(value) or value <= 0.0:
        raise UsageError("rate must be positive and finite, got %r" % (rate,))
    return value


def _data(data):
    array = np.asarray(data, dtype=np.float64)  # no copy for a float64 array
    if array.ndim != 1:
        raise UsageError("data must be 1-D, got an array of shape %s" % (array.shape,))
    return np.ascontiguousarray(array)


def averaging_factors(taus, rate, phase_samples):
    """AllanTools' averaging factors for ``taus`` on ``phase_samples`` phase samples (sorted, unique, 0 < m < N)."""
    n = phase_samples
    if taus is None or (isinstance(taus, (list, tuple)) and len(taus) == 0):
        taus = "octave"
    if isinstance(taus, str):
        # AllanTools' tau0 * 2^k and tau0 * {1, 2, 4} * 10^k round to exactly these factors: no float round trip.
        if taus == "octave":
            return np.array([2 ** k for k in range(int(math.floor(math.log2(n))) + 1) if 2 ** k < n], dtype=np.int64)
        if taus == "decade":
            top = int(math.floor(math.log10(n)))
            return np.array(sorted(f * 10 ** k for k in range(top + 1) for f in (1, 2, 4) if f * 10 ** k < n),
                            dtype=np.int64)
        if taus == "log10":
            top = math.log10(n)
            taus = np.logspace(0, top, int(10 * top), base=10.0) / rate
        elif taus == "all":
            if n - 1 > ALL_TAUS_SAMPLE_LIMIT:
                raise UsageError("taus='all' is refused above %d samples (its cost is quadratic): give 'log10', "
                                 "'octave' or a list" % ALL_TAUS_SAMPLE_LIMIT)
            return np.arange(1, n, dtype=np.int64)
        else:
            raise UsageError("taus %r: expected a list of taus in seconds, 'octave', 'decade', 'log10' or 'all'" % taus)
    try:
        taus = np.asarray(taus, dtype=np.float64).reshape(-1)
    except (TypeError, ValueError):
        raise UsageError("taus must be numbers of seconds or 'octave', 'decade', 'log10', 'all'") from None
    if not np.all(np.isfinite(taus)):
        raise UsageError("taus must be finite numbers of seconds")
    m = np.round(taus * rate)
    m = np.unique(m[(m > 0) & (m < n)])
    return m.astype(np.int64)


def _deviation(name, data, rate, data_type, taus, ci, noise_id):
    if data_type not in _DATA_TYPES:
        raise UsageError("data_type must be 'phase' or 'freq', got %r" % (data_type,))
    if ci is not None and not (isinstance(ci, (int, float)) and 0.0 < ci < 1.0):
        raise UsageError("ci must be a confidence level in (0, 1), e.g. 0.683, got %r" % (ci,))
    rate = _rate(rate)
    x = _data(data)
    if x.size == 0:
        raise InputError("data has no samples")
    phase_samples = x.size if data_type == "phase" else x.size + 1
    factors = averaging_factors(taus, rate, phase_samples)
    factors = factors[factors <= _core.max_averaging_factor(name, phase_samples)]
    curve = _core.deviation(x, rate, _DATA_TYPES[data_type], name, factors,
                            None if ci is None else float(ci), noise_id)
    keep = curve["n"] > 1
    ns = curve["n"][keep].astype(np.float64)
    devs = curve["dev"][keep]
    extras = {"m": curve["m"][keep], "confidence": ci, "deviation": name, "data_type": data_type}
    if ci is not None:
        extras.update({key: curve[key][keep] for key in ("lo", "hi", "edf", "alpha")})
    return DeviationResult(curve["tau"][keep], devs, devs / np.sqrt(ns), ns, **extras)


def adev(data, rate=1.0, data_type="phase", taus=None, ci=None, noise_id="monotone"):
    """Allan deviation (non-overlapping), NIST SP 1065 eq. (7)."""
    return _deviation("adev", data, rate, data_type, taus, ci, noise_id)


def oadev(data, rate=1.0, data_type="phase", taus=None, ci=None, noise_id="monotone"):
    """Overlapping Allan deviation, SP 1065 eq. (11)."""
    return _deviation("oadev", data, rate, data_type, taus, ci, noise_id)


def mdev(data, rate=1.0, data_type="phase", taus=None, ci=None, noise_id="monotone"):
    """Modified Allan deviation, SP 1065 eq. (14)."""
    return _deviation("mdev", data, rate, data_type, taus, ci, noise_id)


def tdev(data, rate=1.0, data_type="phase", taus=None, ci=None, noise_id="monotone"):
    """Time deviation, tau / sqrt(3) x MDEV, SP 1065 eq. (15); in phase units (seconds for AllanTools' phase)."""
    return _deviation("tdev", data, rate, data_type, taus, ci, noise_id)


def hdev(data, rate=1.0, data_type="phase", taus=None, ci=None, noise_id="monotone"):
    """Hadamard deviation (non-overlapping), SP 1065 eq. (18)."""
    return _deviation("hdev", data, rate, data_type, taus, ci, noise_id)


def ohdev(data, rate=1.0, data_type="phase", taus=None, ci=None, noise_id="monotone"):
    """Overlapping Hadamard deviation, SP 1065 eq. (20)."""
    return _deviation("ohdev", data, rate, data_type, taus, ci, noise_id)


def totdev(data, rate=1.0, data_type="phase", taus=None, ci=None, noise_id="monotone"):
    """Total deviation (phase reflected at both ends), SP 1065 eq. (25)."""
    return _deviation("totdev", data, rate, data_type, taus, ci, noise_id)
