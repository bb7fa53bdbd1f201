"""Hard kills and full disks: a killed run, restarted, ends bit-identical to an
uninterrupted one; the user is told what a restart found and did.
usage: check_crash_safety.py EXECUTABLE WORK_DIR [SEED]
 1. five SIGKILLs at seeded random instants (one inside a checkpoint write, by
    the test hook MPS_TEST_CHECKPOINT_DELAY_MS), each followed by --restart;
    probes.csv, frames.pvd, the last frame and the final checkpoint are
    compared byte for byte with an uninterrupted run;
 2. a killed run that wrote no checkpoint: the restart says there is nothing
    to resume from (exit 2);
 3. a damaged checkpoint.mpsc: the restart uses checkpoint.prev.mpsc, says so;
 4. two runs into one folder: the second is refused naming the first's pid;
    after a SIGKILL of the first its stale lock does not block the restart;
 5. a file-size limit (ulimit -f) as a full disk: exit 4 naming the file, and
    after the limit is lifted the restart completes bit-identically."""
import json
import os
import random
import resource
import shutil
import signal
import subprocess
import sys
import time

import mpsval

exe, work = sys.argv[1], sys.argv[2]
seed = int(sys.argv[3]) if len(sys.argv) > 3 else 20261214
rng = random.Random(seed)
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
case = ["--dx", "0.02", "--end-time", "0.6", "--probe-every", "0.005", "--vtu-every", "0.05",
        "--checkpoint-every", "0.02", "--threads", "1"]
failures = []
print("seed", seed)


def path(*p):
    return os.path.join(work, *p)


def run(out, *extra, env=None, limit=None):
    def pre():
        if limit:
            signal.signal(signal.SIGXFSZ, signal.SIG_IGN)  # a write past the limit fails (EFBIG) instead of killing
            resource.setrlimit(resource.RLIMIT_FSIZE, (limit, limit))
    return subprocess.run([exe, "--out", path(out)] + list(extra), capture_output=True, text=True, timeout=300,
                          env=env, preexec_fn=pre)


def start(out, *extra, env=None):
    return subprocess.Popen([exe, "--out", path(out)] + list(extra), stdout=subprocess.DEVNULL,
                            stderr=subprocess.PIPE, text=True, env=env)


def same(a, b, what):
    if not mpsval.same_file(path(a), path(b)):
        failures.append("%s differ: %s vs %s" % (what, a, b))


def frames(out):
    import xml.etree.ElementTree as ET
    return [d.get("file") for d in ET.parse(path(out, "frames.pvd")).getroot().findall("./Collection/DataSet")]


t0 = time.time()
r = run("ref", *case)
assert r.returncode == 0, r.stderr
wall = time.time() - t0
print("uninterrupted run: %.1f s wall, %d frames" % (wall, len(frames("ref"))))

# 1. five kills, then completion
kills = 0
fresh = True
while kills < 5:
    env = dict(os.environ)
    inside_checkpoint = kills == 2
    if inside_checkpoint:
        env["MPS_TEST_CHECKPOINT_DELAY_MS"] = "500"
    args = list(case) + ([] if fresh else ["--restart", path("k", "checkpoint.mpsc")])
    p = start("k", *args, env=env)
    if inside_checkpoint:
        deadline = time.time() + 60
        part = path("k", "checkpoint.next.mpsc.part")
        while time.time() < deadline and not os.path.exists(part) and p.poll() is None:
            time.sleep(0.005)
        delay = 0.1
    else:
        delay = rng.uniform(0.04, 0.12) * wall
        time.sleep(delay)
    if p.poll() is not None:
        _, err = p.communicate()
        failures.append("run ended before kill %d (exit %d): %s" % (kills + 1, p.returncode, err[-300:]))
        break
    if inside_checkpoint:
        time.sleep(delay)
    p.kill()
    _, err = p.communicate()
    kills += 1
    resumed = [l for l in err.splitlines() if "restart from" in l]
    print("kill %d: SIGKILL after %s%s" % (kills, "the checkpoint write began (.part present)" if inside_checkpoint
                                          else "%.2f s" % delay, (" | " + resumed[0]) if resumed else ""))
    fresh = False
r = run("k", *case, "--restart", path("k", "checkpoint.mpsc"))
if r.returncode != 0:
    failures.append("final restart: exit %d: %s" % (r.returncode, r.stderr[-300:]))
else:
    print("final restart:", [l for l in r.stderr.splitlines() if "restart from" in l][0])
    for f in ("probes.csv", "frames.pvd", "checkpoint.mpsc", frames("ref")[-1]):
        same(os.path.join("ref", f), os.path.join("k", f), f)
    if frames("k") != frames("ref"):
        failures.append("frame lists differ")
    if any(f.endswith(".part") for f in os.listdir(path("k"))):
        failures.append("partial files left: %s" % os.listdir(path("k")))
    rec = json.load(open(path("k", "run.json")))
    if rec["status"] != "completed" or "restart" not in rec:
        failures.append("run.json after restarts: status %r, restart record %s" % (rec["status"], "restart" in rec))

# 2. nothing to resume from
p = start("none", *[a if a != "0.02" or i != case.index("--checkpoint-every") + 1 else "0"
                    for i, a in enumerate(case)])
time.sleep(0.3 * wall)
p.kill()
p.communicate()
r = run("none", *case, "--restart", path("none", "checkpoint.mpsc"))
if r.returncode != 2 or "nothing to resume from" not in r.stderr:
    failures.append("restart without a checkpoint: exit %d: %s" % (r.returncode, r.stderr[-300:]))
else:
    print("no checkpoint ->", r.stderr.strip().splitlines()[-1][:160])

# 3. a damaged checkpoint falls back to the previous one
shutil.copytree(path("ref"), path("damaged"))
data = bytearray(open(path("damaged", "checkpoint.mpsc"), "rb").read())
data[len(data) // 2] ^= 0xFF
open(path("damaged", "checkpoint.mpsc"), "wb").write(data)
r = run("damaged", *(case[:3] + ["0.7"] + case[4:]), "--restart", path("damaged", "checkpoint.mpsc"))
if r.returncode != 0 or "corrupted" not in r.stderr or "checkpoint.prev.mpsc instead" not in r.stderr:
    failures.append("damaged checkpoint: exit %d: %s" % (r.returncode, r.stderr[-400:]))
else:
    print("damaged checkpoint ->", [l for l in r.stderr.splitlines() if "instead" in l][0][:200])

# 4. one run per folder; a stale lock does not block
long_case = case[:3] + ["100"] + case[4:]
a = start("locked", *long_case)
deadline = time.time() + 60
while time.time() < deadline and not os.path.exists(path("locked", "run.json")):
    time.sleep(0.02)
r = run("locked", *case)
if r.returncode != 2 or ("in use by process %d" % a.pid) not in r.stderr:
    failures.append("second run into a busy folder: exit %d: %s" % (r.returncode, r.stderr[-300:]))
else:
    print("second run ->", r.stderr.strip().splitlines()[-1][:160])
a.kill()
a.communicate()
r = run("locked", *(case[:3] + ["0.1"] + case[4:]), "--restart", path("locked", "checkpoint.mpsc"))
if r.returncode != 0:
    failures.append("restart after the lock holder was killed: exit %d: %s" % (r.returncode, r.stderr[-300:]))
else:
    print("stale lock: restart ran")

# 5. a full disk (file-size limit)
small = ["--dx", "0.05", "--end-time", "1.0", "--probe-every", "0.0001", "--checkpoint-every", "0.05", "--threads", "1"]
r = run("full_ref", *small)
assert r.returncode == 0, r.stderr
limit = 64 * 1024  # above the checkpoint (~34 kB), below the probes table (~140 kB)
r = run("full", *small, limit=limit)
if r.returncode != 4 or "probes.csv" not in r.stderr:
    failures.append("file-size limit: exit %d (expected 4 naming probes.csv): %s" % (r.returncode, r.stderr[-300:]))
else:
    print("file-size limit %d B -> exit 4: %s" % (limit, [l for l in r.stderr.splitlines() if "error" in l][0][:200]))
    r = run("full", *small, "--restart", path("full", "checkpoint.mpsc"))
    if r.returncode != 0:
        failures.append("restart after the disk was freed: exit %d: %s" % (r.returncode, r.stderr[-300:]))
    else:
        same("full_ref/probes.csv", "full/probes.csv", "probes after a full disk")
        print("restart after the limit was lifted: probes identical to the uninterrupted run")

for f in failures:
    print("FAIL", f)
sys.exit(1 if failures else 0)
