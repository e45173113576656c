#!/usr/bin/python3
"""results.h5 read back with h5py against the CSV tables (issue 14 item 5).

Runs two small studies through rubstudy with hdf5 = "both": a transient one (the
Jeffcott snub, two clearances, history.csv) and a harmonic one (the Duffing
oscillator, frf.csv); checks that every column of every table is a dataset of
results.h5 with the same values (bit for bit: both are the CSV text's
float64), units attributes where the unit is known, the study table in the study
folder's results.h5; then hdf5 = "only": the case CSVs are gone, results.h5 and
study.csv are whole. Then rubtm and rubhb alone with [output] hdf5: the
bladed disk's contacts.csv becomes /contacts, and "only" leaves results.h5 with
every table and no CSV. Exit 77 (skip) without h5py.
Usage: test_results_h5.py RUBSTUDY EXAMPLES_DIR RUBTM RUBHB
"""
import csv
import math
import os
import subprocess
import sys
import tempfile

try:
    import h5py
except ImportError:
    print("SKIP: python3-h5py is not installed (scripts/install-deps.sh)")
    sys.exit(77)

rubstudy, examples, rubtm, rubhb = sys.argv[1:5]
failures = []


def check(cond, what):
    if not cond:
        failures.append(what)
        print("FAIL:", what)


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    return rows[0], [list(c) for c in zip(*rows[1:])] if len(rows) > 1 else [[] for _ in rows[0]]


def same_table(h5, group, csv_path):
    header, cols = read_csv(csv_path)
    for name, col in zip(header, cols):
        key = f"/{group}/{name}"
        check(key in h5, f"{key} in {h5.filename}")
        if key not in h5:
            continue
        d = h5[key][()]
        check(len(d) == len(col), f"{key}: {len(d)} rows, the CSV has {len(col)}")
        if h5[key].dtype.kind == "f":
            for x, s in zip(d, col):
                want = float(s) if s else math.nan
                if not (x == want or (math.isnan(x) and math.isnan(want))):
                    check(False, f"{key}: {x!r} != {s}")
                    break
        else:
            got = [v.decode() for v in d]
            check(got == col, f"{key}: strings differ")


def units(h5, key):
    u = h5[key].attrs["units"]
    return u.decode() if isinstance(u, bytes) else str(u)


with tempfile.TemporaryDirectory() as d:
    tm = os.path.join(d, "tm.toml")
    with open(tm, "w") as f:
        f.write(f'''case = "{examples}/jeffcott_snub.toml"
output = "tm"
hdf5 = "both"
set = {{ timedomain.duration = 0.05, output.fft_channels = [] }}
[list]
keys = ["element.2.clearance"]
rows = [[5e-5], [3e-4]]
[[metric]]
name = "max_force"
kind = "max"
channel = "element.2:normal_force"
''')
    hb = os.path.join(d, "hb.toml")
    with open(hb, "w") as f:
        f.write(f'''case = "{examples}/duffing.toml"
program = "rubhb"
output = "hb"
hdf5 = "both"
set = {{ harmonic.step = 0.05 }}
[list]
keys = ["element.1.k3"]
rows = [[0.1]]
[[metric]]
name = "peak"
kind = "hb_peak"
channel = "q1:max"
''')
    for study in (tm, hb):
        subprocess.run([rubstudy, study, "-q"], check=True, cwd=d)
    case = os.path.join(d, "tm", "cases", "0001")
    with h5py.File(os.path.join(case, "results.h5"), "r") as h5:
        same_table(h5, "history", os.path.join(case, "history.csv"))
        check(units(h5, "/history/t") == "s", "units of t")
        check(units(h5, "/history/omega") == "rad/s", "units of omega")
        check(units(h5, "/history/disk.x") == "m", "units of disk.x")
        check(units(h5, "/history/element.2:normal_force") == "N", "units of the normal force")
        check(h5.attrs["program"] in (b"rubtm", "rubtm"), "program attribute")
        check(max(h5["/history/element.2:normal_force"][()]) > 0, "the ring is touched at 5e-5")
    with h5py.File(os.path.join(d, "tm", "results.h5"), "r") as h5:
        same_table(h5, "study", os.path.join(d, "tm", "study.csv"))
        check(units(h5, "/study/wall_time_s") == "s", "units of wall_time_s")
    case = os.path.join(d, "hb", "cases", "0001")
    with h5py.File(os.path.join(case, "results.h5"), "r") as h5:
        same_table(h5, "frf", os.path.join(case, "frf.csv"))
        check(units(h5, "/frf/omega") == "rad/s", "units of omega (frf)")
        check(units(h5, "/frf/stable") == "1", "units of stable")
        check(len(h5["/frf/omega"]) > 5, "a continuation of several points")

    # hdf5 = "only": the tables of each case are converted, then removed.
    with open(tm) as f:
        text = f.read().replace('hdf5 = "both"', 'hdf5 = "only"').replace('output = "tm"', 'output = "only"')
    with open(tm, "w") as f:
        f.write(text)
    subprocess.run([rubstudy, tm, "-q"], check=True, cwd=d)
    case = os.path.join(d, "only", "cases", "0001")
    check(not os.path.exists(os.path.join(case, "history.csv")), "hdf5 = only removes history.csv")
    with h5py.File(os.path.join(case, "results.h5"), "r") as h5:
        check(len(h5["/history/t"]) > 100, "hdf5 = only keeps the history in results.h5")
    _, cols = read_csv(os.path.join(d, "only", "study.csv"))
    ref_header, ref = read_csv(os.path.join(d, "tm", "study.csv"))
    check(cols[2] == ref[2], "hdf5 = only: the metrics are taken before the CSVs go")

    # rubtm and rubhb alone: [output] hdf5 = "both" converts every table at the end
    # of the run (contacts.csv included), "only" removes the CSVs of a finished run.
    tm_both, tm_only = os.path.join(d, "tm_both"), os.path.join(d, "tm_only")
    case = os.path.join(examples, "bladed_disk_12.toml")
    subprocess.run([rubtm, case, "-o", tm_both, "--set", 'output.hdf5="both"'], check=True,
                   capture_output=True)
    subprocess.run([rubtm, case, "-o", tm_only, "--set", 'output.hdf5="only"'], check=True,
                   capture_output=True)
    with h5py.File(os.path.join(tm_both, "results.h5"), "r") as h5:
        same_table(h5, "history", os.path.join(tm_both, "history.csv"))
        same_table(h5, "contacts", os.path.join(tm_both, "contacts.csv"))
        check(units(h5, "/contacts/t_start") == "s", "units of t_start (contacts)")
        check(units(h5, "/contacts/contacts") == "1", "units of contacts")
        check(sum(h5["/contacts/contacts"][()]) > 0, "the bladed disk touches the ramp")
        with h5py.File(os.path.join(tm_only, "results.h5"), "r") as only:
            for key in ("/history/t", "/contacts/contacts"):
                check(list(only[key][()]) == list(h5[key][()]), f"hdf5 = only: {key} as with both")
    for name in ("history.csv", "contacts.csv"):
        check(not os.path.exists(os.path.join(tm_only, name)), f"rubtm hdf5 = only removes {name}")
    check(os.path.exists(os.path.join(tm_only, "summary.json")), "summary.json stays")
    hb_dir = os.path.join(d, "hb_alone")
    subprocess.run([rubhb, os.path.join(examples, "duffing.toml"), "-o", hb_dir, "--set",
                    'output.hdf5="both"', "--set", "harmonic.step=0.05"], check=True,
                   capture_output=True)
    with h5py.File(os.path.join(hb_dir, "results.h5"), "r") as h5:
        same_table(h5, "frf", os.path.join(hb_dir, "frf.csv"))
        check(h5.attrs["program"] in (b"rubhb", "rubhb"), "program attribute (rubhb)")
    bad = subprocess.run([rubtm, case, "-o", os.path.join(d, "bad"), "--set", 'output.hdf5="yes"'],
                         capture_output=True, text=True)
    check(bad.returncode == 2 and "hdf5" in bad.stderr and "none, both or only" in bad.stderr,
          f"a bad [output] hdf5 is refused with exit 2 naming the key: {bad.returncode} {bad.stderr!r}")

print("results.h5: %s" % ("OK" if not failures else f"{len(failures)} failures"))
sys.exit(1 if failures else 0)
