"""The README's TOML case file runs: extracted, given to the example with
--config (end time and output folder overridden on the command line, so it
stays short), and its keys appear in the run's config.toml.
usage: check_readme_toml.py README.md EXECUTABLE WORK_DIR"""
import os
import re
import shutil
import subprocess
import sys

readme, exe, work = sys.argv[1:4]
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
blocks = re.findall(r"^```toml\n(.*?)^```", open(readme).read(), flags=re.S | re.M)
assert blocks, "no TOML block in the README"
case = os.path.join(work, "case.toml")
open(case, "w").write(blocks[0])
out = os.path.join(work, "out")
r = subprocess.run([exe, "--config", case, "--end-time", "0.01", "--out", out], capture_output=True, text=True,
                   timeout=300)
assert r.returncode == 0, r.stderr
used = open(os.path.join(out, "config.toml")).read()
for line in blocks[0].splitlines():
    if line and not line.startswith("#") and not line.startswith("out") and not line.startswith("end-time"):
        key, value = [v.strip() for v in line.split("=", 1)]
        assert "%s=%s" % (key, value) in used, (key, value)
print("README case file ran: %s" % r.stderr.strip().splitlines()[-1])
