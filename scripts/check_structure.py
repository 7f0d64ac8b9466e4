#!/usr/bin/env python3
"""The structural rules of issue 14, measured on the tree; exit status 1 naming every breach.

- every command's apps/*/main.cpp is under 250 lines (commands parse, call the library and write);
- worker threads are started in one place only, src/core/parallel.cpp;
- no domain value is compared as a string ("enabled"/"disabled" motor states);
- only io opens log files (matio, SQLite, compressed streams, rosbag);
- no library function over 60 lines without a reason at its top (scripts/long_functions.py);
- the layer order: a library module includes headers of, and links to, lower layers only (LAYERS below);
- the Python extension (python/src) is held to the same thread and file rules as the library (it calls the
  library, which starts the threads and opens the logs), and of the Python package (python/imutk) only fleet.py
  reaches for parallelism, through Dask (no module starts threads or processes itself).

usage: python3 scripts/check_structure.py [ROOT]
"""
import pathlib
import re
import subprocess
import sys

root = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else pathlib.Path(__file__).resolve().parent.parent)
breaches = []


def code(path):
    """The file without // comments, so that a comment naming std::thread is not a breach."""
    return "\n".join(line.split("//", 1)[0] for line in path.read_text(encoding="utf-8").split("\n"))


sources = [p for d in ("src", "apps", "include", "python/src") for p in (root / d).rglob("*")
           if p.suffix in (".cpp", ".hpp")]

for main in sorted((root / "apps").glob("*/main.cpp")):
    lines = main.read_text(encoding="utf-8").count("\n")
    if lines >= 250:
        breaches.append("%s: %d lines (a command's main.cpp stays under 250)" % (main.relative_to(root), lines))

thread_start = re.compile(r"std::(thread|jthread)\s*[({]|std::async\s*\(|pthread_create\s*\(|std::(thread|jthread)\s+\w+\s*[({]")
log_opening = re.compile(r"\b(Mat_Open|Mat_CreateVer|sqlite3_open\w*|gzopen|ZSTD_createDStream|rosbag::Bag)\b")
string_state = re.compile(r"""[=!]=\s*"(enabled|disabled)"|"(enabled|disabled)"\s*[=!]=""")
for path in sources:
    text = code(path)
    name = str(path.relative_to(root))
    if thread_start.search(text) and name != "src/core/parallel.cpp":
        breaches.append(name + ": starts a thread (core/parallel is the one place that does)")
    if log_opening.search(text) and not name.startswith(("src/io/", "include/imutk/io/")):
        breaches.append(name + ": opens a log file (io is the only module that does)")
    if string_state.search(text):
        breaches.append(name + ': compares a motor state as a string (use the vocabulary type)')

# The layers as the CMake targets have them (DESIGN.md's sketch puts kalman, stats and sim side by side; sim in fact
# sits above kalman and stats, since it simulates the tuned filter at each placement). A module may use modules of
# lower layers only, so no arrow runs back up and two modules of one layer stay independent.
LAYERS = {"core": 0, "io": 1, "figure": 1, "allan": 2, "synth": 2, "noise": 3, "stats": 3, "kalman": 4, "sim": 5,
          "report": 6}
included = re.compile(r'^\s*#\s*include\s+"imutk/(\w+)/', re.MULTILINE)
for folder in ("src", "include/imutk"):
    for path in sorted((root / folder).rglob("*")):
        if path.suffix not in (".cpp", ".hpp"):
            continue
        module = path.relative_to(root / folder).parts[0]
        if module not in LAYERS:
            breaches.append("%s: module '%s' has no layer (add it to LAYERS)" % (path.relative_to(root), module))
            continue
        for used in sorted(set(included.findall(path.read_text(encoding="utf-8"))) - {module}):
            if LAYERS.get(used, 99) >= LAYERS[module]:
                breaches.append("%s: %s (layer %d) includes %s (layer %s): against the layer order" %
                                (path.relative_to(root), module, LAYERS[module], used, LAYERS.get(used, "none")))
for cmake in sorted((root / "src").glob("*/CMakeLists.txt")):
    module = cmake.parent.name
    for used in sorted(set(re.findall(r"imutk::(\w+)", cmake.read_text(encoding="utf-8"))) - {module}):
        if module in LAYERS and LAYERS.get(used, 99) >= LAYERS[module]:
            breaches.append("%s: %s links to %s: against the layer order" % (cmake.relative_to(root), module, used))

python_parallelism = re.compile(r"^\s*(import|from)\s+(threading|multiprocessing|concurrent|subprocess|dask|distributed)\b",
                                re.MULTILINE)
python_modules = sorted((root / "python/imutk").glob("*.py"))
for path in python_modules:
    name = str(path.relative_to(root))
    found = python_parallelism.search(path.read_text(encoding="utf-8"))
    if found and (name != "python/imutk/fleet.py" or found.group(2) not in ("dask", "distributed")):
        breaches.append(name + ": imports " + found.group(2) + " (only fleet.py distributes work, through Dask)")

long = subprocess.run([sys.executable, str(root / "scripts/long_functions.py"), str(root / "src")],
                      capture_output=True, text=True)
if long.returncode != 0:
    breaches.append("long functions without a reason:\n" + long.stdout.strip())

for breach in breaches:
    print("BREACH " + breach)
print("check_structure: %d files, %d breaches" % (len(sources) + len(python_modules), len(breaches)))
sys.exit(1 if breaches else 0)
