"""Case files: OUT/config.toml repeats a run bit-identically, command-line
flags override the file, and bad files are refused before anything is written
with a message naming the key and the file.
usage: check_config.py EXECUTABLE WORK_DIR"""
import os
import shutil
import subprocess
import sys

exe, work = sys.argv[1], sys.argv[2]
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
failures = []


def run(*args):
    return subprocess.run([exe] + list(args), capture_output=True, text=True, timeout=300)


def p(*a):
    return os.path.join(work, *a)


base = ["--dx", "0.02", "--end-time", "0.05", "--threads", "1"]
r = run("--out", p("first"), *base)
assert r.returncode == 0, r.stderr
cfg = open(p("first", "config.toml")).read()
for key in ("dx=0.02", "end-time=0.05", "beta=0.97"):
    if key not in cfg:
        failures.append("config.toml lacks %r" % key)
# c0, not given, is the case's (10 x its expected maximum speed): config.toml
# records the value the run used, not a comment.
c0 = [line for line in cfg.splitlines() if line.startswith("c0=")]
if len(c0) != 1 or not float(c0[0][3:]) > 0:
    failures.append("config.toml does not record the c0 used: %r" % c0)
r = run("--config", p("first", "config.toml"), "--out", p("again"))
if r.returncode != 0:
    failures.append("--config OUT/config.toml: exit %d: %s" % (r.returncode, r.stderr[-300:]))
elif open(p("first", "probes.csv"), "rb").read() != open(p("again", "probes.csv"), "rb").read():
    failures.append("the run repeated from config.toml differs")
else:
    print("ok   --config first/config.toml --out again: probes.csv identical")

# A flag on the command line overrides the file.
open(p("case.toml"), "w").write("dx = 0.02\nend-time = 0.05\nbeta = 0.9\nthreads = 1\n")
r = run("--config", p("case.toml"), "--beta", "0.95", "--out", p("override"))
used = open(p("override", "config.toml")).read() if r.returncode == 0 else ""
if "beta=0.95" not in used:
    failures.append("command-line --beta did not override the file: exit %d %s" % (r.returncode, r.stderr[-200:]))
else:
    print("ok   --beta 0.95 overrides beta = 0.9 from the file")

bad = [
    ("unknown_key", "dx = 0.02\nbogus = 3\n", ["unknown key 'bogus'"]),
    ("wrong_type", "dx = \"abc\"\n", ["--dx", "must be a number", "'abc'"]),
    ("out_of_range", "beta = 1.5\n", ["--beta", "(0, 1]", "1.5"]),
    ("malformed", "dx = 0.02\n[section\n", ["unknown key"]),
    ("negative_integer", "reorder-every = -1\n", ["--reorder-every", "[0,"]),
]
for name, text, words in bad:
    f = p(name + ".toml")
    open(f, "w").write(text)
    out = p("bad_" + name)
    r = run("--config", f, "--out", out, "--end-time", "0.01")
    msg = r.stdout + r.stderr
    problems = []
    if not (100 <= r.returncode < 128):
        problems.append("exit %d (expected a bad-flag code 1xx)" % r.returncode)
    problems += ["message lacks %r" % w for w in words + [f] if w not in msg]
    if os.path.exists(out):
        problems.append("wrote %s" % out)
    if problems:
        failures.append("%s: %s: %s" % (name, "; ".join(problems), msg.strip()[:300]))
    else:
        print("ok   %s -> exit %d: %s" % (name, r.returncode, msg.strip().splitlines()[0][:160]))
r = run("--config", p("no_such.toml"), "--out", p("bad_missing"))
if not (100 <= r.returncode < 128) or "no_such.toml" not in r.stderr or os.path.exists(p("bad_missing")):
    failures.append("missing file: exit %d: %s" % (r.returncode, r.stderr[-200:]))
else:
    print("ok   missing file -> exit %d: %s" % (r.returncode, r.stderr.strip().splitlines()[0][:160]))
for f in failures:
    print("FAIL", f)
sys.exit(1 if failures else 0)
