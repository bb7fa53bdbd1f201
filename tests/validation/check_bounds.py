"""Checks metrics.json of a validation run against bounds.json.
Bounds were set from the run on the project's 2-core machine (2026-12-13,
see bounds.json "_rule"): unsigned errors may grow by 25 % plus an absolute
margin; signed errors may move by 25 % of their size plus 0.03 either way.
usage: check_bounds.py METRICS_JSON [BOUNDS_JSON]
       check_bounds.py --make METRICS_JSON > bounds.json   (re-derive after a deliberate change)"""
import json
import os
import sys

here = os.path.dirname(os.path.abspath(__file__))
if sys.argv[1] == "--make":
    metrics = json.load(open(sys.argv[2]))
    out = {"_rule": "unsigned: [0, 1.25 v + a], a = 0.01 (relative), 0.005 m, 0.05 m/s or p/(rho g H); "
                    "signed: v -+ (0.25 |v| + 0.03)"}
    for case, ms in metrics.items():
        for name, v in ms.items():
            if "error" not in name or v != v:
                continue
            if "RMS" in name or name.startswith(("Z error", "H error")):
                a = 0.005 if "[m]" in name else 0.05 if "rho g H" in name else 0.01
                out.setdefault(case, {})[name] = [0.0, round(1.25 * v + a, 4)]
            else:
                m = 0.25 * abs(v) + 0.03
                out.setdefault(case, {})[name] = [round(v - m, 4), round(v + m, 4)]
    print(json.dumps(out, indent=1))
    sys.exit(0)
metrics = json.load(open(sys.argv[1]))
bounds = json.load(open(sys.argv[2] if len(sys.argv) > 2 else os.path.join(here, "bounds.json")))
bad = 0
for case, ms in bounds.items():
    if case.startswith("_"):
        continue
    for name, (lo, hi) in ms.items():
        v = metrics.get(case, {}).get(name)
        ok = v is not None and lo <= v <= hi
        bad += not ok
        print("%s %s / %s = %s, bounds [%g, %g]" % ("ok  " if ok else "FAIL", case, name, v, lo, hi))
sys.exit(1 if bad else 0)
