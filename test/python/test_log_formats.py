"""The log formats' table as Python sees it: imutk.log_suffixes() and imutk.fleet's suffix list are io's table, a
folder scan picks exactly the files with those suffixes, and the commands' help names every one of them."""
import re

import imutk
import imutk.fleet
from conftest import command


def test_suffixes_are_the_table():
    formats = imutk.log_formats()
    from_table = tuple(e for f in formats for e in f["extensions"])
    assert imutk.fleet.LOG_SUFFIXES == tuple(imutk.log_suffixes()) == from_table
    assert len(set(from_table)) == len(from_table)
    assert all(re.fullmatch(r"\.[a-z0-9]+", e) for e in from_table)
    assert len({f["name"] for f in formats}) == len(formats) and all(f["description"] for f in formats)


def test_a_folder_scan_picks_the_files_of_every_suffix(tmp_path):
    expected = []
    for i, suffix in enumerate(imutk.log_suffixes()):
        for name in ("log%d%s" % (i, suffix), "LOG%d%s" % (i, suffix.upper())):
            (tmp_path / name).write_text("t,x\n")
            expected.append(str(tmp_path / name))
    for other in ("notes.md", "README", "log.csv.bak", "plot.png"):
        (tmp_path / other).write_text("not a log")
    (tmp_path / "folder.csv").mkdir()
    assert imutk.fleet.log_paths(tmp_path) == sorted(expected)


def test_the_commands_help_names_every_format():
    for name, option in (("allan-variance", "LOG"), ("qr-tune", "--replay")):
        text = " ".join(command(name, "--help").stdout.split())
        line = text[text.index(option):]
        for f in imutk.log_formats():
            assert f["description"] in line, (name, f["name"])
            for e in f["extensions"]:
                assert e in line, (name, e)
