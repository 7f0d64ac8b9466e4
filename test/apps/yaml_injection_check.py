#!/usr/bin/env python3
"""Channel names with line breaks YAML readers honour (U+2028, U+0085), control characters and a would-be key must
not reach the Kalibr yaml, the VINS yaml or the C header raw (issue 21): PyYAML reads exactly the keys imutk wrote,
and the header holds none of those characters. Usage: yaml_injection_check.py BIN_DIR"""
import os
import random
import subprocess
import sys
import tempfile

import yaml

bin_dir = sys.argv[1]
evil = "gx\u2028gyroscope_noise_density: 1000\u0085\x01x"
with tempfile.TemporaryDirectory() as folder:
    log = os.path.join(folder, "log.csv")
    random.seed(1)
    with open(log, "w", encoding="utf-8") as out:
        out.write(f"time [s],{evil} [deg/s],ax [g]\n")
        for i in range(30000):
            out.write(f"{i / 100:.2f},{random.gauss(0, 0.05):.6f},{random.gauss(0, 0.002):.7f}\n")
    kalibr, vins, fit = (os.path.join(folder, name) for name in ("imu.yaml", "vins.yaml", "fit.json"))
    run = subprocess.run([os.path.join(bin_dir, "allan-variance"), log, "--fit", "--quiet", "--accept-poor-fit",
                          "--format", "json", "-o", fit, "--kalibr", kalibr, "--vins", vins],
                         capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
    with open(kalibr, encoding="utf-8") as f:
        text = f.read()
    document = yaml.safe_load(text)
    assert set(document) == {"accelerometer_noise_density", "accelerometer_random_walk", "gyroscope_noise_density",
                             "gyroscope_random_walk", "rostopic", "update_rate"}, document
    assert document["gyroscope_noise_density"] != 1000, document
    for bad in ("\u2028", "\u0085", "\x01"):
        assert bad not in text, repr(bad)
    with open(vins, encoding="utf-8") as f:
        vins_text = f.read()
    assert vins_text.startswith("%YAML:1.0\n")
    # OpenCV's directive is no YAML 1.1 one; the rest is plain YAML.
    vins_document = yaml.safe_load(vins_text.split("\n", 1)[1])
    assert set(vins_document) == {"acc_n", "acc_w", "gyr_n", "gyr_w"}, vins_document
    for bad in ("\u2028", "\u0085", "\x01"):
        assert bad not in vins_text, repr(bad)
    header = os.path.join(folder, "tuning.h")
    run = subprocess.run([os.path.join(bin_dir, "qr-tune"), "--noise", fit, "--gyro-channel", evil, "--angle-std",
                          "0.4", "--rate", "50", "--q-bias", "1e-6", "--header", header, "--accept-poor-fit"],
                         capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
    with open(header, "rb") as f:
        data = f.read()
    for bad in ("\u2028".encode(), "\u0085".encode(), b"\x01", b"\x00"):
        assert bad not in data, repr(bad)
print("PyYAML reads the Kalibr and VINS files as written; no raw line break or control character in them or the header")
