"""The exception classes match the commands' exit codes: the same bad input gives the command's exit code as the
exception's exit_code."""
import pytest

import imutk
from conftest import command


def test_hierarchy():
    assert (imutk.UsageError.exit_code, imutk.InputError.exit_code, imutk.IoError.exit_code,
            imutk.ComputationError.exit_code) == (2, 3, 4, 1)
    for error in (imutk.UsageError, imutk.InputError, imutk.IoError, imutk.ComputationError):
        assert issubclass(error, imutk.Error)


@pytest.mark.parametrize("make, args, call", [
    (None, ["/no/such/log.csv"], lambda path: imutk.analyse("/no/such/log.csv")),
    ("t,gx\n0,1\n1,x\n", [], lambda path: imutk.analyse(path)),
    ("t,gx\n" + "".join("%d,%d\n" % (i, i * i % 7) for i in range(100)), ["--deviation", "wobble"],
     lambda path: imutk.analyse(path, deviations=["wobble"])),
    ("t,gx\n" + "".join("%d,%d\n" % (i, i * i % 7) for i in range(100)), ["--taus", "0.5"],
     lambda path: imutk.analyse(path, taus=[0.5])),
])
def test_same_input_same_exit_code(tmp_path, make, args, call):
    path = tmp_path / "log.csv"
    if make is not None:
        path.write_text(make)
    run = command("allan-variance", *(args if make is None else [path, *args]), check=False)
    assert run.returncode in (2, 3, 4)
    with pytest.raises(imutk.Error) as caught:
        call(path)
    assert caught.value.exit_code == run.returncode
    assert str(caught.value).splitlines()[0] in run.stderr  # the command's one line carries the same message
