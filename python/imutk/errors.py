"""The exceptions of imutk, one per exit code of the commands.

Every error the library raises is an ``imutk.Error``; its ``exit_code`` is the code the command-line tools exit with
for the same problem, so a script can map Python failures exactly as it maps the commands':

==================  =========  ===========================================================================
class               exit_code  raised for
==================  =========  ===========================================================================
``UsageError``      2          bad arguments (an unknown deviation, a negative rate, a bad ``taus`` value)
``InputError``      3          bad data (a malformed log, too few samples); ``file``, ``line``, ``column``
``IoError``         4          a file that cannot be opened, read or written
``ComputationError`` 1         a computation that failed (a solver that did not converge)
==================  =========  ===========================================================================

``UsageError`` and ``InputError`` are also ``ValueError``s and ``IoError`` an ``OSError``, so generic handlers catch
them too.
"""


class Error(Exception):
    """Any error of the imutk library."""

    exit_code = 1


class ComputationError(Error):
    """A numerical computation did not succeed."""

    exit_code = 1


class UsageError(Error, ValueError):
    """Wrong or inconsistent arguments."""

    exit_code = 2


class InputError(Error, ValueError):
    """Malformed or unusable input data; ``file``, ``line`` and ``column`` say where (0 when not applicable)."""

    exit_code = 3
    file = ""
    line = 0
    column = 0


class IoError(Error, OSError):
    """A file that cannot be opened, read or written."""

    exit_code = 4
