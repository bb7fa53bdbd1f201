"""A run repeated from its OUT/config.toml is bit-identical (probes.csv), and
config.toml holds the given settings.
usage: check_config_repeat.py EXECUTABLE WORK_DIR [KEY=VALUE ...] -- ARGS...
  KEY=VALUE  a line config.toml must contain (what ran, e.g. a default that
             depends on the dimension)
  ARGS       the first run's flags (--out is added)"""
import os
import shutil
import subprocess
import sys

exe, work = sys.argv[1], sys.argv[2]
split = sys.argv.index("--")
expected, args = sys.argv[3:split], sys.argv[split + 1:]
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)


def run(*a):
    r = subprocess.run([exe] + list(a), capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, "exit %d: %s" % (r.returncode, r.stderr[-400:])


first, again = os.path.join(work, "first"), os.path.join(work, "again")
run("--out", first, *args)
cfg = open(os.path.join(first, "config.toml")).read().splitlines()
for line in expected:
    assert line in cfg, "config.toml lacks %r" % line
run("--config", os.path.join(first, "config.toml"), "--out", again)
a = open(os.path.join(first, "probes.csv"), "rb").read()
b = open(os.path.join(again, "probes.csv"), "rb").read()
assert a == b, "the run repeated from config.toml differs"
print("ok: repeated from config.toml, probes.csv identical (%d bytes); config.toml has %s" % (len(a), expected))
