#!/usr/bin/env python3
"""Hostile files and option values against every command (issue 13's acceptance rule, run by ctest).

Each case must end within 10 s with exit 0-4 (no signal), print at most three lines on standard error (a failure's
error line first: no blank line before it), leave no
output file (nor temporary) when it fails, fail when the request is impossible, and any C header it writes must
compile with no user text turned into code (gcc -fsyntax-only, and #error / injected text only inside comments).
Usage: hostile_commands.py BIN_DIR   (the folder with allan-variance, balance-sim, imu-synth, placement-compare,
qr-tune). Prints one line per failed case and a summary; exit 1 when any case failed.
"""
import json, os, shutil, subprocess, sys, tempfile, threading

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
BIN = os.path.abspath(sys.argv[1])
work = tempfile.mkdtemp(prefix="imutk-hostile-")
failures, cases = [], 0
# 10 s as the issue asks; a sanitizer build (several times slower) sets IMUTK_HOSTILE_TIMEOUT.
TIMEOUT = float(os.environ.get("IMUTK_HOSTILE_TIMEOUT", "10"))
INJECT = "gx */ #error injected /*\n#error injected \\"
# Under the sanitizers (where each process start costs most of a case) the cases that repeat another case's code
# path up to its failure are left to the release suite: the JSON-output twin of a text log the reader refuses, and
# balance-sim reading a bad fit or placement file through the same reader qr-tune's case has just run (issue 25).
SANITIZED = os.environ.get("IMUTK_HOSTILE_SANITIZED") == "1"


def path(name):
    return os.path.join(work, name)


def write(name, data):
    with open(path(name), "wb") as f:
        f.write(data if isinstance(data, bytes) else data.encode("utf-8", "surrogateescape"))
    return path(name)


def rows(n, step=0.01, value=lambda i: "%.6f" % ((i * 7919 % 1000) / 1000.0 - 0.5)):
    return "".join("%r,%s\n" % (i * step, value(i)) for i in range(n))


def run(name, argv, outputs=(), must_fail=False, header=None, exits=None, names=None, prefix=(), stdin=None,
        secret=None):
    """Runs one case; outputs: files that must not exist when it fails; exits: the exit codes allowed (else 0-4);
    names: text standard error must hold (the file at fault); prefix: a command to run it under (prlimit);
    stdin: bytes given on standard input; secret: text of the input that standard error must not show."""
    global cases
    cases += 1
    out_dir = os.path.join(work, "out-%d" % cases)
    os.makedirs(out_dir)
    argv = [a.replace("@OUT", out_dir) for a in argv]
    outputs = [o.replace("@OUT", out_dir) for o in outputs]
    header = header.replace("@OUT", out_dir) if header else None
    try:
        p = subprocess.run(list(prefix) + [os.path.join(BIN, argv[0])] + argv[1:], capture_output=True,
                           timeout=TIMEOUT, cwd=work, input=stdin, stdin=None if stdin is not None else subprocess.DEVNULL)
    except subprocess.TimeoutExpired:
        failures.append("%s: did not end within %g s" % (name, TIMEOUT))
        return
    err = p.stderr.decode("utf-8", "replace")
    lines = [l for l in err.split("\n") if l.strip()]
    problems = []
    if p.returncode < 0 or p.returncode > 4:
        problems.append("exit %d (%s)" % (p.returncode, "signal" if p.returncode < 0 else "not 0-4"))
    if len(lines) > 3:
        problems.append("%d lines on standard error" % len(lines))
    if must_fail and p.returncode == 0:
        problems.append("reported success for an impossible request")
    if exits is not None and p.returncode not in exits and 0 <= p.returncode <= 4:
        problems.append("exit %d, expected %s" % (p.returncode, " or ".join(map(str, exits))))
    if names is not None and p.returncode != 0 and names not in err:
        problems.append("the message does not name %s" % names)
    if p.returncode != 0 and (err.startswith("\n") or "\n\n" in err):
        problems.append("a blank line on standard error (the error must be the first line)")
    if secret is not None and secret in err:
        problems.append("standard error shows the input's content (%s)" % secret)
    if p.returncode != 0:
        left = [o for o in outputs if os.path.exists(o)]
        left += [os.path.join(out_dir, f) for f in os.listdir(out_dir) if ".tmp." in f]
        if left:
            problems.append("left output behind: %s" % ", ".join(os.path.basename(o) for o in left))
    if header and os.path.exists(header):
        text = open(header, encoding="utf-8", errors="replace").read()
        for line in text.split("\n"):
            code = line.split("//")[0]
            directive = code.lstrip().startswith("#")
            if "#error" in code or "injected" in code or (
                    directive and not code.startswith(("#ifndef ", "#define ", "#endif"))):
                problems.append("user text in code: %r" % line[:80])
        compiled = subprocess.run(["gcc", "-fsyntax-only", "-x", "c", header], capture_output=True)
        if compiled.returncode != 0:
            problems.append("header does not compile: %s" % compiled.stderr.decode()[:200])
    if problems:
        failures.append("%s: %s [stderr: %s]" % (name, "; ".join(problems), " | ".join(lines[:4])[:300]))


# ---- hostile files ------------------------------------------------------------------------------------------
good = write("good.csv", "time,gx,gy\n" + "".join("%r,%f,%f\n" % (i * 0.01, (i * 37 % 101) / 100.0, (i * 53 % 97) / 97.0)
                                                 for i in range(3000)))
texts = {
    "gap-1e300.csv": "time,gx\n" + rows(20, 0.001) + "1e300,1\n",
    "values-1e308.csv": "time,gx\n" + rows(200, 0.01, lambda i: "1e308" if i % 2 else "-1e308"),
    "step-1e-300.csv": "time,gx\n" + "".join("%de-300,%d\n" % (i, i % 7) for i in range(200)),
    "step-1e300.csv": "time,gx\n" + "".join("%de300,%d\n" % (i, i % 7) for i in range(200)),
    "nul.csv": b"\0" * 100000,
    "nul-name.csv": b"time,g\0x\n" + rows(100).encode(),
    "utf8.csv": b"time,g\xffx\n" + rows(300).encode(),
    "newline-name.csv": "time,\"gx\n#error\"\n" + rows(50),
    "blank.csv": "\n" * 2000000,
    "empty.csv": "",
    "header-only.csv": "time,gx\n",
    "wide.csv": ",".join("c%d" % (i % 50000) for i in range(100000)) + "\n" + ",".join(["1"] * 100000) + "\n",
    "ragged.csv": "time,gx\n0,1\n0.01\n",
    "injection.csv": "time,=HYPERLINK(\"x\"),*/ #error x /*\n" + rows(300, 0.01, lambda i: "%d,%d" % (i % 5, i % 3)),
    "nan.csv": "time,gx\n" + rows(100, 0.01, lambda i: "nan"),
    "dup-time.csv": "time,gx\n" + "0,1\n" * 100,
}
for name, data in texts.items():
    f = write(name, data)
    refused = name not in ("injection.csv", "utf8.csv", "newline-name.csv", "gap-1e300.csv")
    run("allan-variance " + name, ["allan-variance", f, "--quiet", "-o", "@OUT/a.txt"], ["@OUT/a.txt"], must_fail=refused)
    if SANITIZED and refused:
        continue
    run("allan-variance --format json " + name, ["allan-variance", f, "--format", "json", "--quiet", "-o", "@OUT/a.json"],
        ["@OUT/a.json"], must_fail=refused)
# Issue 21: gaps are analysed across by default (the 1e300 s one too: 20 samples before it); --strict-gaps refuses.
run("allan-variance --strict-gaps gap-1e300.csv", ["allan-variance", path("gap-1e300.csv"), "--strict-gaps", "--quiet",
                                                   "-o", "@OUT/a.txt"], ["@OUT/a.txt"], must_fail=True)
run("allan-variance csv injection", ["allan-variance", path("injection.csv"), "--format", "csv", "-o", "@OUT/a.csv"])

mats = {}
import struct
mats["v4-huge.mat"] = (struct.pack("<5i", 0, 10000, 10000, 0, 9) + b"GyroData\0").ljust(186, b"\0")
mats["v4-neg.mat"] = struct.pack("<5i", 0, -5, 3, 0, 2) + b"x\0"
v5 = b"MATLAB 5.0 MAT-file".ljust(116, b" ") + b"\0" * 8 + b"\x00\x01IM"
mats["v5-huge-element.mat"] = v5 + struct.pack("<II", 14, 0xFFFFFFF0) + b"\0" * 64
mats["v5-only-header.mat"] = v5
mats["v73-fake.mat"] = v5[:124] + b"\x00\x02IM" + b"\0" * 1000
mats["text.mat"] = b"time,gx\n0,1\n"
# The recorded formats' magic bytes followed by garbage (read_log probes the magic before the extension).
mats["bag.bag"] = b"#ROSBAG V2.0\n" + b"\xff" * 300
mats["mcap.mcap"] = b"\x89MCAP0\r\n" + b"\x01" + b"\xff" * 300
mats["sqlite.db3"] = b"SQLite format 3\0" + b"\x00\x10" + b"\xff" * 300
mats["ulog.ulg"] = b"ULog\x01\x12\x35\x01" + b"\xff" * 300
mats["gzip.csv.gz"] = b"\x1f\x8b\x08\x00" + b"\xff" * 300
mats["zstd.csv.zst"] = b"\x28\xb5\x2f\xfd" + b"\xff" * 300
mats["csv-quote-open.csv"] = b'time,gx,note\n0,1,"open\n0.01,2,x\n'  # an unclosed quote in a data row


# ROS 1 bags whose records lie to rosbag_storage: a chunk header length of 2.3 GB (the fuzzer's out-of-memory
# find), an lz4 block larger than its frame's buffer (roslz4 would copy past it), a chunk declaring 4 GB.
def bag_record(fields, data):
    header = b"".join(struct.pack("<I", len(k) + 1 + len(v)) + k + b"=" + v for k, v in fields)
    return struct.pack("<I", len(header)) + header + struct.pack("<I", len(data)) + data


def bag(chunk):
    head = lambda index_pos: bag_record([(b"op", b"\x03"), (b"index_pos", struct.pack("<Q", index_pos)),
                                         (b"conn_count", b"\0" * 4), (b"chunk_count", b"\0" * 4)], b" " * 64)
    return b"#ROSBAG V2.0\n" + head(13 + len(head(0)) + len(chunk)) + chunk


lz4_frame = b"\x04\x22\x4d\x18\x64\x40\xa7" + struct.pack("<I", 0x7FFFFFF0) + b"\0" * 64
chunk = lambda codec, size, data: bag_record([(b"op", b"\x05"), (b"compression", codec),
                                              (b"size", struct.pack("<I", size))], data)
mats["bag-header-len.bag"] = bag(b"\xef\xcd\xab\x89" + b"\0" * 64)
mats["bag-lz4-block.bag"] = bag(chunk(b"lz4", 1000, lz4_frame))
mats["bag-4gb-chunk.bag"] = bag(chunk(b"bz2", 0xFFFFFFFF, b"BZh9" + b"\0" * 64))
for name, data in mats.items():
    run("allan-variance " + name, ["allan-variance", write(name, data), "--quiet", "-o", "@OUT/a.txt"], ["@OUT/a.txt"],
        must_fail=True)
# The same MAT files named in a placement manifest, which lists the file's variables before reading it: the
# structure check must come first there too.
for name in [n for n in mats if n.endswith(".mat")]:
    listed = write("listing-%d.json" % len(name), json.dumps({"name": "x", "signal": {"name": "angle", "units": "deg"},
        "groups": [{"placement": p, "recordings": [{"file": path(name), "variable": "GyroData", "rate_hz": 95}] * 2}
                   for p in "AB"]}))
    run("placement-compare with " + name, ["placement-compare", listed, "-o", "@OUT/r", "--quiet"], ["@OUT/r"],
        must_fail=True, exits=(3,), names=name)

# Finding 6: allocations (and thread starts) failing inside the text reader's worker threads, the address space
# capped with prlimit, end as one error line, not an abort (134): bad input or I/O (3, 4), "out of memory" (1), or
# a log that fitted after all (0). Not under the sanitizers, which reserve terabytes of address space up front.
if os.environ.get("IMUTK_HOSTILE_SANITIZED") != "1" and shutil.which("prlimit"):
    limited = [write("rows-1m.csv", "time,gx,gy,gz\n" + "".join(
                   "%.3f,%.6f,%.6f,%.6f\n" % (i * 0.005, (i * 7919 % 1000) / 1e3, (i * 104729 % 997) / 997.0,
                                              (i * 15485863 % 991) / 991.0) for i in range(1000000))),
               write("blank-20mb.csv", "time,gx\n" + "\n" * 20000000)]
    for megabytes in (80, 100, 120, 150, 250, 350):
        for f in limited:
            run("allan-variance %s under prlimit --as=%d MB" % (os.path.basename(f), megabytes),
                ["allan-variance", f, "--quiet", "-o", "@OUT/a.txt"], ["@OUT/a.txt"], exits=(0, 1, 3, 4),
                names="error:", prefix=["prlimit", "--as=%d" % (megabytes * 1000000)])

# ---- issue 21: inputs read once in order, a db3 cut at its end, compressed MAT sizes, paths outside -------------
# A FIFO was opened, probed, closed and opened again (blocking forever); a pipe's or /proc file's size reads 0.
def fifo(name, data):
    f = path(name)
    os.mkfifo(f)
    threading.Thread(target=lambda: open(f, "wb").write(data), daemon=True).start()
    return f


good_text = open(good, "rb").read()
import gzip as gzip_module
run("allan-variance FIFO", ["allan-variance", fifo("log.fifo", good_text), "--quiet", "-o", "@OUT/a.txt"], exits=(0,))
run("allan-variance FIFO of gzip text", ["allan-variance", fifo("gz.fifo", gzip_module.compress(good_text)), "--quiet",
                                         "-o", "@OUT/a.txt"], exits=(0,))
# A binary log on a FIFO is spooled and read as the file (issue 21): this broken one is bad data, not hung.
run("allan-variance FIFO of an MCAP file", ["allan-variance", fifo("mcap.fifo", b"\x89MCAP0\r\n" + b"\0" * 300),
                                            "--quiet", "-o", "@OUT/a.txt"], ["@OUT/a.txt"], must_fail=True, exits=(3,))
for stdin_name in ("-", "/dev/stdin", "/proc/self/fd/0"):
    run("allan-variance " + stdin_name + " from a pipe", ["allan-variance", stdin_name, "--quiet", "-o", "@OUT/a.txt"],
        exits=(0,), stdin=good_text)
zstd_text = subprocess.run(["zstd", "-q", "-c"], input=good_text, capture_output=True).stdout
run("allan-variance - of streamed zstd text", ["allan-variance", "-", "--quiet", "-o", "@OUT/a.txt"], exits=(0,),
    stdin=zstd_text)
run("allan-variance <(cat log.csv)", ["allan-variance", good], exits=(0,),
    prefix=["bash", "-c", '"$0" <(cat "$1") --quiet -o /dev/null'])
run("allan-variance empty pipe", ["allan-variance", "-", "--quiet", "-o", "@OUT/a.txt"], ["@OUT/a.txt"],
    must_fail=True, exits=(3,), stdin=b"")

# A ROS 2 bag of 300 IMU messages (make_logs.py's writer) without its last 2786 bytes: was read as 297, exit 0.
sys.path.insert(0, os.path.join(ROOT, "test", "io", "recorded"))
import make_logs
bag_dir = path("bag300")
os.makedirs(bag_dir)
make_logs.write_db3(os.path.join(bag_dir, "imu300.db3"), [("/imu", "sensor_msgs/msg/Imu", [
    (t, make_logs.cdr_imu(t, row)) for t, row in zip(make_logs.stamps(300, 5_000_000), make_logs.samples(300))])])
whole_db3 = open(os.path.join(bag_dir, "imu300.db3"), "rb").read()
run("allan-variance db3 without its last 2786 bytes", ["allan-variance", write("cut.db3", whole_db3[:-2786]),
                                                       "--quiet", "-o", "@OUT/a.txt"], ["@OUT/a.txt"], must_fail=True,
    exits=(3,), names="truncated")
run("allan-variance db3 of 300 messages", ["allan-variance", os.path.join(bag_dir, "imu300.db3"), "--quiet", "-o",
                                           "@OUT/a.txt"], exits=(0,))

# A 170-byte v5 file whose compressed cell array claims 46341 x 46341 cells: matio allocated them (17 GB).
run("allan-variance compressed MAT cell of 2e9 cells", ["allan-variance", os.path.join(
    ROOT, "test", "fuzz", "regressions", "mat", "v5-compressed-cell-17GB.mat"), "--quiet", "-o", "@OUT/a.txt"],
    ["@OUT/a.txt"], must_fail=True, exits=(3,))

# A manifest naming a file outside its folder: refused unless allowed; a file that is no log never shows its text.
secret = "SECRETHASH0123456789"
write("fake-shadow", "root:$y$j9T$%s:19000:0:99999:7:::\ndaemon:*:19000:0:99999:7:::\n" % secret)
os.makedirs(path("study/sub"))
outside = write("study/sub/m.json", json.dumps({"name": "x", "groups": [
    {"position": p, "motor": "enabled", "recordings": [{"file": "../../fake-shadow", "value_column": "gx"}] * 2}
    for p in "AB"]}))
run("placement-compare manifest naming ../../fake-shadow", ["placement-compare", outside, "-o", "@OUT/r", "--quiet"],
    ["@OUT/r"], must_fail=True, exits=(3,), names="outside", secret=secret)
run("placement-compare --allow-outside-paths, not a log", ["placement-compare", outside, "-o", "@OUT/r", "--quiet",
                                                           "--allow-outside-paths"], ["@OUT/r"], must_fail=True,
    exits=(3,), secret=secret)
run("allan-variance a file that is no log", ["allan-variance", path("fake-shadow"), "--quiet", "--columns", "gx"],
    must_fail=True, exits=(3,), secret=secret)
os.makedirs(path("bag-outside"))
with open(path("bag-outside/metadata.yaml"), "w") as f:
    f.write("rosbag2_bagfile_information:\n  version: 5\n  storage_identifier: sqlite3\n"
            "  relative_file_paths:\n    - ../bag300/imu300.db3\n")
run("allan-variance bag folder naming ../bag300/imu300.db3", ["allan-variance", path("bag-outside"), "--quiet"],
    must_fail=True, exits=(3,), names="outside")
run("allan-variance --allow-outside-paths bag folder", ["allan-variance", path("bag-outside"), "--quiet",
                                                        "--allow-outside-paths", "-o", "@OUT/a.txt"], exits=(0,))

# ---- option values ------------------------------------------------------------------------------------------
for opts in (["--taus", "1e300"], ["--taus", "log:0"], ["--taus", "nan"], ["--rate", "nan"], ["--rate", "1e300"],
             ["--rate", "-1"], ["--scale", "inf"], ["--scale", "0"], ["--confidence", "2"], ["--confidence", "nan"],
             ["--deviation", "bogus"], ["--fit", "--fit-range", "5:1"], ["--fit", "--fit-range", "nan:1"],
             ["--columns", "nope"], ["--time-unit", "parsec"], ["--taus", "1e-300"]):
    run("allan-variance " + " ".join(opts), ["allan-variance", good, "--quiet", "-o", "@OUT/a.txt"] + opts,
        ["@OUT/a.txt"], must_fail=True)
run("allan-variance missing folder", ["allan-variance", good, "-o", "@OUT/missing/a.txt"], must_fail=True)
run("allan-variance output is a folder", ["allan-variance", good, "-o", "@OUT"], must_fail=True)

for opts, impossible in ((["--duration", "1e300"], True), (["--rate", "1e12"], True), (["--rate", "nan"], True),
                         (["--duration", "nan"], True), (["--duration", "-5"], True), (["--decimals", "2147483647"], True),
                         (["--duration", "1e-300"], True), (["--preset", "nope"], True), (["--seed", "-1"], False)):
    run("imu-synth " + " ".join(opts), ["imu-synth", "--preset", "mpu6050-6axis", "--duration", "2", "--quiet",
                                        "-o", "@OUT/s.csv"] + opts, ["@OUT/s.csv"], must_fail=impossible)

# ---- JSON files between commands -----------------------------------------------------------------------------
fit = {"results": [{"channel": INJECT, "units": "deg/s", "noise": {"units": "deg/s", "fit": {
    "N": {"value": 0.01, "sigma": 0.001, "units": "deg/s/sqrt(Hz)"}, "K": {"value": 0.0001, "units": "deg/s/sqrt(s)"}}}}]}
inject_fit = write("inject-fit.json", json.dumps(fit))
run("qr-tune injected channel", ["qr-tune", "--noise", inject_fit, "--angle-std", "0.3", "--rate", "50",
                                 "--header", "@OUT/k.h", "-o", "@OUT/t.txt"], header="@OUT/k.h")
groups = {"confidence": 0.95, "groups": [{"position": "A */ #error x /*\n#error y", "motor": "enabled\n#error z",
                                          "label": "*/ #error w", "pooled_std": 0.3, "pooled_std_ci": [0.2, 0.4]}]}
inject_groups = write("inject-results.json", json.dumps(groups))
run("qr-tune injected placements", ["qr-tune", "--placements", inject_groups, "--gyro-noise", inject_fit,
                                    "--gyro-channel", INJECT, "--rate", "50", "--header", "@OUT/k.h"], header="@OUT/k.h")
bad_json = {
    "huge-number.json": '{"results":[{"channel":"gx","units":"deg/s","noise":{"fit":{"N":{"value":1e400}}}}]}',
    "huge-integer.json": '{"schema_version":18446744073709551616,"results":[],"groups":[]}',
    "negative-integer.json": '{"schema_version":-1,"results":[],"groups":[]}',
    "not-json.json": "{\"results\": [",
    "nul.json": b"\0\0\0",
    "deep.json": "[" * 200000 + "]" * 200000,
    "negative-std.json": json.dumps({"groups": [{"position": "A", "pooled_std": -1}]}),
    "reversed-ci.json": json.dumps({"groups": [{"position": "A", "pooled_std": 1, "pooled_std_ci": [2, 1]}]}),
    "nan-fit.json": '{"results":[{"channel":"gx","units":"deg/s","noise":{"fit":{"N":{"value":-1}}}}]}',
    "wrong-types.json": '{"results":[{"channel":5,"units":[],"noise":{"fit":{"N":{"value":"x"}}}}]}',
    "utf8.json": b'{"results":[{"channel":"g\xff","units":"deg/s"}]}',
}
for name, data in bad_json.items():
    f = write(name, data)
    bad_input = {"exits": (3,), "names": f}  # finding 13: bad input (exit 3) naming the file, whatever broke
    run("qr-tune --noise " + name, ["qr-tune", "--noise", f, "--angle-std", "0.3", "--rate", "50", "--header",
                                    "@OUT/k.h", "-o", "@OUT/t.txt"], ["@OUT/k.h", "@OUT/t.txt"], must_fail=True,
        **bad_input)
    run("qr-tune --placements " + name, ["qr-tune", "--placements", f, "--gyro-noise", inject_fit, "--rate", "50",
                                         "--header", "@OUT/k.h"], ["@OUT/k.h"], must_fail=True, **bad_input)
    if not SANITIZED:
        run("balance-sim --noise " + name, ["balance-sim", "--plant", os.path.join(ROOT, "data/plants/thesis-text.json"),
                                            "--noise", f, "--runs", "2", "--duration", "0.5", "-o", "@OUT/b.txt"],
            ["@OUT/b.txt"], must_fail=True, **bad_input)
        run("balance-sim --placements " + name, ["balance-sim", "--plant", os.path.join(ROOT, "data/plants/thesis-text.json"),
                                                 "--placements", f, "--runs", "2", "--duration", "0.5", "-o", "@OUT/b.txt"],
            ["@OUT/b.txt"], must_fail=True, **bad_input)
    run("balance-sim --plant " + name, ["balance-sim", "--plant", f, "--runs", "2", "--duration", "0.5", "-o",
                                        "@OUT/b.txt"], ["@OUT/b.txt"], must_fail=True, **bad_input)
    run("placement-compare " + name, ["placement-compare", f, "-o", "@OUT/r", "--quiet"], ["@OUT/r"], must_fail=True,
        **bad_input)
run("qr-tune --noise FOLDER", ["qr-tune", "--noise", work, "--angle-std", "0.3", "--rate", "50"], must_fail=True)
for opts in (["--rate", "nan"], ["--rate", "1e300"], ["--rate", "-1"], ["--angle-std", "nan"], ["--angle-std", "-1"],
             ["--angle-std", "1e308"], ["--accel-bandwidth", "nan"], ["--tilt", "inf"]):
    base = ["qr-tune", "--noise", inject_fit, "--angle-std", "0.3", "--rate", "50", "--header", "@OUT/k.h"]
    run("qr-tune " + " ".join(opts), base + opts, ["@OUT/k.h"], must_fail=True)

plant = json.load(open(os.path.join(ROOT, "data/plants/thesis-text.json")))
def scaled(x, v):
    if isinstance(x, dict):
        return {k: (v if k == "value" and isinstance(val, (int, float)) and not isinstance(val, bool) else scaled(val, v))
                for k, val in x.items()}
    return x
for name, v in (("plant-huge.json", 1e300), ("plant-negative.json", -1), ("plant-zero.json", 0)):
    f = write(name, json.dumps(scaled(plant, v)))
    run("balance-sim --plant " + name, ["balance-sim", "--plant", f, "--runs", "2", "--duration", "0.5", "-o",
                                        "@OUT/b.txt"], ["@OUT/b.txt"], must_fail=True)
thesis = os.path.join(ROOT, "data/plants/thesis-text.json")
for opts in (["--sensor-rate", "1e12"], ["--duration", "1e300"], ["--rate", "1e9"], ["--rate", "nan"],
             ["--max-initial-angle", "nan"], ["--max-initial-angle", "1e300"], ["--kp", "inf"], ["--kp", "nan"],
             ["--vibration-coupling", "nan"], ["--q-angle", "-1"], ["--r-measure", "nan"], ["--runs", "0"],
             ["--duration", "nan"], ["--confidence", "nan"], ["-o", "@OUT/missing/b.txt"], ["--plot", "@OUT/missing/p.svg"],
             ["--sensor-rate", "inf"], ["--delay", "-1"], ["--runs", "2147483647"], ["--runs", "1e9"],
             ["--max-steps", "nan"], ["--threads", "-1"]):
    run("balance-sim " + " ".join(opts), ["balance-sim", "--plant", thesis, "--runs", "2", "--duration", "0.5",
                                          "-o", "@OUT/b.txt"] + opts, ["@OUT/b.txt", "@OUT/missing"], must_fail=True)

manifest = {"name": "x", "groups": [{"position": "A", "motor": "enabled", "recordings": [
    {"file": "good.csv", "value_column": "gx"}, {"file": "good.csv", "value_column": "gy"}],
    "published": {"std": 0.5}}]}
for name, text in (("m-exp-min.json", json.dumps(manifest).replace('"std": 0.5', '"std": 0.5e-2147483648')),
                   ("m-exp-prec.json", json.dumps(manifest).replace('"std": 0.5', '"std": 0e-2147483647')),
                   ("m-stoi.json", json.dumps(manifest).replace('"std": 0.5', '"std": 1e99999999999999999999')),
                   ("m-deep.json", '{"name": ' + "[" * 100000 + "]" * 100000 + "}"),
                   ("m-keys.json", "{" + ",".join('"k%d":1' % i for i in range(300000)) + "}"),
                   ("m-dup.json", '{"name":"a","name":"b"}'),
                   ("m-values.json", json.dumps(manifest).replace("good.csv", "values-1e308.csv")),
                   ("m-html.json", json.dumps(manifest).replace('"x"', '"<script>alert(1)</script> */ #error"'))):
    f = write(name, text)
    run("placement-compare " + name, ["placement-compare", f, "-o", "@OUT/r", "--quiet"], ["@OUT/r"],
        must_fail=name not in ("m-html.json",))
run("placement-compare --confidence nan", ["placement-compare", "--demo", "-o", "@OUT/r", "--confidence", "nan"],
    ["@OUT/r"], must_fail=True)
report = os.path.join(work, "out-%d" % (cases - 1), "r")
for name in ("report.html", "report.md"):
    if os.path.exists(os.path.join(report, name)) and "<script>" in open(os.path.join(report, name)).read():
        failures.append("placement-compare m-html.json: raw <script> from the manifest in " + name)

shutil.rmtree(work, ignore_errors=True)
for failure in failures:
    print("FAIL " + failure)
print("hostile_commands: %d cases, %d failed" % (cases, len(failures)))
sys.exit(1 if failures else 0)
