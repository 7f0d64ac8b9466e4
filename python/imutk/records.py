"""Results as Python objects that hold exactly what the commands' JSON files hold.

``Record`` is a dict (``json.dumps(record)`` writes the command's document) whose keys also read as attributes,
nested: ``analysis.results[0].noise.fit.N.value``.
"""
import numpy as np


def _wrap(value):
    if isinstance(value, dict) and not isinstance(value, Record):
        return Record(value)
    if isinstance(value, list):
        return [_wrap(item) for item in value]
    return value


class Record(dict):
    """A JSON object of one of the toolkit's documents, with attribute access to its keys."""

    def __getattr__(self, name):
        try:
            return _wrap(self[name])
        except KeyError:
            raise AttributeError(name) from None

    def __getitem__(self, key):
        return _wrap(dict.__getitem__(self, key))

    def __dir__(self):
        return list(self.keys()) + list(super().__dir__())


class Curve(Record):
    """One result of ``imutk.analyse`` (a deviation of one channel), with its points as numpy arrays."""

    def column(self, key):
        """The points' ``key`` (tau, m, n, dev, lo, hi, alpha, edf) as a numpy array."""
        return np.array([point[key] for point in dict.__getitem__(self, "points")])

    tau = property(lambda self: self.column("tau"))
    m = property(lambda self: self.column("m"))
    n = property(lambda self: self.column("n"))
    dev = property(lambda self: self.column("dev"))
    lo = property(lambda self: self.column("lo"))
    hi = property(lambda self: self.column("hi"))
    alpha = property(lambda self: self.column("alpha"))
    edf = property(lambda self: self.column("edf"))


class Analysis(Record):
    """The document of ``allan-variance --format json [--fit]``: ``input`` and one ``Curve`` per result."""

    @property
    def results(self):
        return [Curve(result) for result in dict.__getitem__(self, "results")]

    def curve(self, channel, deviation="oadev"):
        """The result of that channel and deviation (KeyError naming what there is when absent)."""
        for result in self.results:
            if result["channel"] == channel and result["deviation"] == deviation:
                return result
        present = ", ".join("%s/%s" % (r["channel"], r["deviation"]) for r in self.results)
        raise KeyError("no %s result for channel %r (present: %s)" % (deviation, channel, present))
