"""Fleet-scale analysis: many logs on a Dask cluster, one task per log, gathered into one table and an HTML summary.

    from dask.distributed import Client
    import imutk.fleet
    client = Client("tcp://scheduler.example:8786")          # a real cluster (imutk installed on every worker)
    table = imutk.fleet.analyse_logs("/data/robots/2026-12-19", client=client, fit=True, columns=["gx", "gy", "gz"])
    table.write_csv("fleet.csv"); table.write_html("fleet.html")

``logs`` is a folder (every log file in it, sorted; ``pattern`` narrows it) or a list of paths; each log is one task
running ``summarise_log`` (``imutk.analyse`` with the given options). A log that fails is a row with its error class,
exit code and message, not a failed job. Without a client the logs are analysed one after another in this process
(the serial baseline).

Threads: a task runs the library on ``threads=1`` (the read, the deviations and the fit; ``threads=k`` overrides
it), so the cluster's parallelism is its worker count: one worker process with one thread per core
(``LocalCluster(n_workers=cores, threads_per_worker=1)``, or ``dask worker --nworkers cores --nthreads 1``). Per task
the cluster adds its scheduling and the transfer of the rows (about 1 kB per log): 8 ms per task measured
(bench/python_fleet_bench.py), against 0.15 to 0.4 s per 2-minute 6-axis log analysed with the fit.
"""
import csv
import html
import math
import os
import pathlib
import tempfile

from . import log_suffixes
from .errors import Error, UsageError

LOG_SUFFIXES = tuple(log_suffixes())  # io's table of log formats (io/log_formats.hpp)
COLUMNS = ("log", "channel", "units", "deviation", "samples", "rate_hz", "duration_s", "gaps", "points", "tau_min_dev_s",
           "min_dev", "N", "N_sigma", "B", "B_sigma", "K", "K_sigma", "fit_quality", "error", "exit_code")


def log_paths(logs, pattern=None):
    """The logs a folder holds (files with a log suffix, or matching ``pattern``, sorted), or the list given."""
    if isinstance(logs, (str, os.PathLike)):
        folder = pathlib.Path(logs)
        if not folder.is_dir():
            raise UsageError("logs: %s is not a folder (give a folder or a list of paths)" % folder)
        files = folder.glob(pattern) if pattern else (p for p in folder.iterdir() if p.suffix.lower() in LOG_SUFFIXES)
        return sorted(str(p) for p in files if p.is_file())
    return [os.fspath(p) for p in logs]


def _term(fit, name):
    term = fit.get(name) if fit else None
    return (term["value"], term["sigma"]) if isinstance(term, dict) and "value" in term else (None, None)


def summarise_log(path, **options):
    """One log's rows: per channel and deviation its size, the minimum of the deviation and, with ``fit=True``, the
    fitted N, B, K with their sigmas (the JSON's values). A failure gives one row naming it."""
    from . import analyse  # imported in the worker process
    options.setdefault("threads", 1)
    try:
        analysis = analyse(path, **options)
    except Error as error:
        return [{"log": path, "error": "%s: %s" % (type(error).__name__, error), "exit_code": error.exit_code}]
    source = analysis["input"]
    rows = []
    for result in analysis["results"]:
        points = result["points"]
        best = min(points, key=lambda p: p["dev"]) if points else None
        fit = (result.get("noise") or {}).get("fit")
        row = {"log": path, "channel": result["channel"], "units": result["units"], "deviation": result["deviation"],
               "samples": source["samples"], "rate_hz": source["rate_hz"], "duration_s": source["duration_s"],
               "gaps": source["gaps"], "points": len(points), "tau_min_dev_s": best["tau"] if best else None,
               "min_dev": best["dev"] if best else None, "fit_quality": fit.get("quality") if fit else None,
               "error": None, "exit_code": 0}
        for term in ("N", "B", "K"):
            row[term], row[term + "_sigma"] = _term(fit, term)
        rows.append(row)
    return rows


class FleetTable:
    """The rows of every log, in the order of the logs; ``failed`` lists the rows of logs that could not be read."""

    def __init__(self, rows, logs):
        self.rows = rows
        self.logs = logs

    @property
    def failed(self):
        return [row for row in self.rows if row.get("error")]

    def __len__(self):
        return len(self.rows)

    def to_pandas(self):
        import pandas
        return pandas.DataFrame(self.rows, columns=COLUMNS)

    def write_csv(self, path):
        """The table as CSV (RFC 4180 quoting), written to a temporary file and renamed."""
        def write(stream):
            writer = csv.DictWriter(stream, fieldnames=COLUMNS, extrasaction="ignore")
            writer.writeheader()
            for row in self.rows:
                writer.writerow({key: "" if row.get(key) is None else row.get(key) for key in COLUMNS})
        _write_atomically(path, write)

    def html(self):
        """A self-contained HTML summary: per channel and deviation the spread over the logs, then every row."""
        return _summary_html(self)

    def write_html(self, path):
        _write_atomically(path, lambda stream: stream.write(self.html()))


def analyse_logs(logs, client=None, pattern=None, **options):
    """Analyses every log, one Dask task per log on ``client`` (a ``dask.distributed.Client``; None: serially here),
    and gathers the rows in the order of the logs into a ``FleetTable``. ``options``: ``imutk.analyse``'s."""
    paths = log_paths(logs, pattern)
    if not paths:
        raise UsageError("logs: no log files in %s" % (logs,))
    if client is None:
        per_log = [summarise_log(path, **options) for path in paths]
    else:
        futures = client.map(summarise_log, paths, pure=False, **options)
        per_log = client.gather(futures)
    return FleetTable([row for rows in per_log for row in rows], paths)


def _write_atomically(path, write):
    path = pathlib.Path(path)
    if not path.parent.is_dir():
        raise UsageError("output folder %s does not exist" % path.parent)
    handle, temporary = tempfile.mkstemp(prefix=path.name + ".tmp.", dir=path.parent)
    try:
        with os.fdopen(handle, "w", encoding="utf-8", newline="") as stream:
            write(stream)
        os.replace(temporary, path)
    except BaseException:
        os.unlink(temporary)
        raise


def _number(value):
    if value is None:
        return ""
    if isinstance(value, float):
        return "%.4g" % value
    return str(value)


def _quantiles(values):
    values = sorted(v for v in values if v is not None and math.isfinite(v))
    if not values:
        return None
    pick = lambda q: values[min(len(values) - 1, int(round(q * (len(values) - 1))))]
    return values[0], pick(0.5), values[-1]


def _summary_html(table):
    groups = {}
    for row in table.rows:
        if not row.get("error"):
            groups.setdefault((row["channel"], row["deviation"], row["units"]), []).append(row)
    summary = []
    for (channel, deviation, units), rows in sorted(groups.items()):
        cells = [channel, deviation, units, str(len(rows))]
        for key in ("min_dev", "N", "B", "K"):
            spread = _quantiles(row[key] for row in rows)
            cells.append("" if spread is None else " / ".join("%.4g" % v for v in spread))
        poor = sum(1 for row in rows if row.get("fit_quality") == "poor")
        cells.append(str(poor))
        summary.append("<tr>" + "".join("<td>%s</td>" % html.escape(c) for c in cells) + "</tr>")
    body = ["<tr>" + "".join("<td>%s</td>" % html.escape(_number(row.get(key))) for key in COLUMNS) + "</tr>"
            for row in table.rows]
    head = lambda names: "<tr>" + "".join("<th>%s</th>" % html.escape(n) for n in names) + "</tr>"
    return """<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>imutk fleet summary</title>
<style>body{font-family:sans-serif;margin:2em}table{border-collapse:collapse;margin-bottom:2em}
td,th{border:1px solid #bbb;padding:2px 6px;font-size:13px;text-align:right}th{background:#eee}</style></head>
<body><h1>Fleet summary</h1>
<p>%d logs, %d rows, %d logs failed.</p>
<h2>Per channel and deviation (minimum / median / maximum over the logs)</h2>
<table>%s%s</table>
<h2>Every log</h2>
<table>%s%s</table>
</body></html>
""" % (len(table.logs), len(table.rows), len(table.failed),
       head(("channel", "deviation", "units", "logs", "min dev", "N", "B", "K", "poor fits")), "".join(summary),
       head(COLUMNS), "".join(body))
