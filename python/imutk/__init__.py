"""imutk: IMU noise analysis from Python, on the toolkit's C++ library.

    import imutk
    taus, devs, errors, ns = imutk.oadev(gyro_x, rate=200.0, data_type="freq", taus="octave")  # as AllanTools
    fit = imutk.analyse("imu.csv", columns=["gx"], fit=True).results[0].noise.fit             # allan-variance --fit

- AllanTools-shaped deviations ``adev oadev mdev hdev ohdev tdev totdev`` (imutk.deviations), plus ``ci=``;
- ``read_log`` (every format the commands read) returning a ``Log`` whose channels are numpy views;
  ``log_formats()`` and ``log_suffixes()`` list those formats and their extensions (io's table);
- ``analyse`` (allan-variance), ``placement_study`` (placement-compare), ``tune_kalman`` / ``tune_placements``
  (qr-tune), ``simulate_balance`` (balance-sim): the commands' JSON documents as ``Record`` objects;
- exceptions whose ``exit_code`` is the commands' (imutk.errors);
- ``imutk.fleet``: many logs on a Dask cluster, one task per log.

Long calls release the GIL; ``threads=`` sets the library's worker count (0: every core).
"""
import math as _math

from .errors import ComputationError, Error, InputError, IoError, UsageError  # before _core: its translator uses them
from . import _core
from ._core import Log, log_formats, log_suffixes, read_log
from .deviations import DeviationResult, adev, averaging_factors, hdev, mdev, oadev, ohdev, tdev, totdev
from .records import Analysis, Curve, Record

__version__ = _core.__version__
DEFAULT_PLANT = _core.data_dir + "/plants/thesis-text.json"

_READ_KEYWORDS = ("columns", "variable", "time_column", "time_unit", "rate", "scale", "units", "accept_gaps",
                  "strict_gaps", "topic", "message", "time_source")


def _threads(threads):
    if not isinstance(threads, int) or isinstance(threads, bool) or threads < 0:
        raise UsageError("threads must be a non-negative integer (0: every core), got %r" % (threads,))
    return threads


def _positive(name, value, allow_none=False):
    if value is None and allow_none:
        return None
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not _math.isfinite(value) or value <= 0:
        raise UsageError("%s must be a positive finite number, got %r" % (name, value))
    return float(value)


def _names(value):
    return [value] if isinstance(value, str) else list(value)


def analyse(log, deviations=("oadev",), data_type="rate", taus="octave", confidence=0.683, noise_id="monotone",
            fit=False, terms="Q,N,B,K,R,GM,GM2,LP", fit_range=None, threads=0, **read_keywords):
    """What ``allan-variance LOG --format json`` computes, for a path or a ``Log``.

    Arguments as the command's options: ``deviations`` (names), ``data_type`` ("rate" or "angle"), ``taus``
    ("octave", "decade", "all", "log:N" or a list of seconds), ``confidence``, ``noise_id``, ``fit`` with
    ``terms`` and ``fit_range=(tmin, tmax)``; reading keywords for a path as ``read_log``'s. Returns an
    ``Analysis``: the command's JSON document (``input``, ``results``), each result a ``Curve`` with numpy
    columns (``.tau``, ``.dev``, ``.lo``, ``.hi``, ...) and, with ``fit=True``, its ``noise`` analysis.
    """
    if not isinstance(taus, str):
        taus = ",".join(repr(float(t)) for t in taus)
    if fit_range is not None:
        fit_range = tuple(fit_range)
    return Analysis(_core.analyse(log, _names(deviations), data_type, taus, confidence, noise_id, bool(fit), terms,
                                  fit_range, _threads(threads), **read_keywords))


def placement_study(manifest, confidence=0.95, criterion="std", exclude=(), simulate=False, plant=None,
                    gyro_noise=None, controller="thesis", rate=50.0, delay=1, runs=200, duration=10.0, threads=0, out_dir=None,
                    formats="html,md,json"):
    """What ``placement-compare MANIFEST`` computes: its results.json document as a ``Record``.

    ``simulate=True`` adds the balance prediction (``plant``, ``gyro_noise``, ``controller``, ``rate``, ``delay``,
    ``runs``, ``duration`` as ``--sim-*``; without ``plant`` and ``gyro_noise`` the manifest's entries, else
    ``UsageError``); ``out_dir`` also writes the report there (``formats``: html, md, json), and the
    files written are in the record's ``written`` attribute.
    """
    import os
    results, written = _core.placement_study(os.fspath(manifest), _positive("confidence", confidence), criterion,
                                             _names(exclude), bool(simulate),
                                             "" if plant is None else os.fspath(plant),
                                             "" if gyro_noise is None else str(gyro_noise), controller,
                                             _positive("rate", rate), int(delay), int(runs),
                                             _positive("duration", duration), _threads(threads),
                                             None if out_dir is None else os.fspath(out_dir), formats)
    record = Record(results)
    record.__dict__["written"] = written
    return record


def tune_kalman(noise, rate, gyro_channel=None, angle_std=None, accel_channels=(), accel_bandwidth=None, tilt=45.0,
                bias_correlation_time=None, q_bias=None):
    """What ``qr-tune --noise FIT --rate RATE`` computes, as its JSON document (``Q_angle``, ``Q_bias``, ...).

    ``noise``: an ``Analysis`` from ``analyse(..., fit=True)``, a dict of that form, or the path of an
    allan-variance JSON file. ``angle_std`` [deg] or two ``accel_channels`` give R_measure.
    """
    return Record(_core.tune_kalman(noise, _positive("rate", rate), gyro_channel,
                                    _positive("angle_std", angle_std, True), _names(accel_channels),
                                    _positive("accel_bandwidth", accel_bandwidth, True), float(tilt),
                                    _positive("bias_correlation_time", bias_correlation_time, True),
                                    _positive("q_bias", q_bias, True)))


def tune_placements(placements, gyro_noise, rate, gyro_channel=None, accel_bandwidth=None, tilt=45.0,
                    bias_correlation_time=None, q_bias=None):
    """What ``qr-tune --placements RESULTS --gyro-noise FIT --rate RATE`` computes: one tuning per group.

    ``placements``: a ``placement_study`` record, a dict of that form or a results.json path; ``gyro_noise`` as
    ``tune_kalman``'s ``noise``.
    """
    return Record(_core.tune_placements(placements, gyro_noise, _positive("rate", rate), gyro_channel,
                                        _positive("accel_bandwidth", accel_bandwidth, True), float(tilt),
                                        _positive("bias_correlation_time", bias_correlation_time, True),
                                        _positive("q_bias", q_bias, True)))


def simulate_balance(plant=DEFAULT_PLANT, controller="thesis", rate=50.0, delay=1, runs=200, duration=10.0, seed=1,
                     noise=None, channel=None, placements=None, sensor_rate=1000.0, max_initial_angle=1.0,
                     confidence=0.95, threads=0, max_steps=2e9, double_filter=False, kp=None, ki=None, kd=None,
                     q_angle=None, q_bias=None, r_measure=None):
    """What ``balance-sim --format json`` computes, with its options' names and defaults, as a ``Record``.

    ``noise``: the gyro's noise fit (an ``Analysis``, dict or path); ``placements``: a ``placement_study`` record,
    dict or results.json path (default: the thesis' Table 4.1 levels).
    """
    import os
    if not isinstance(seed, int) or seed < 0:
        raise UsageError("seed must be a non-negative integer, got %r" % (seed,))
    return Record(_core.simulate_balance(os.fspath(plant), controller, _positive("rate", rate), int(delay), int(runs),
                                         _positive("duration", duration), seed, noise, channel, placements,
                                         _positive("sensor_rate", sensor_rate),
                                         _positive("max_initial_angle", max_initial_angle),
                                         _positive("confidence", confidence), _threads(threads),
                                         _positive("max_steps", max_steps), bool(double_filter), kp, ki, kd,
                                         _positive("q_angle", q_angle, True), _positive("q_bias", q_bias, True),
                                         _positive("r_measure", r_measure, True)))
