"""The report's metrics (mpsval) on signals whose answer is known exactly:
linear interpolation is exact for piecewise-linear signals, so each metric
must give its value to round-off. usage: check_mpsval.py"""
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import mpsval  # noqa: E402

failures = []


def expect(what, got, want, tol=1e-12):
    same = (math.isnan(want) and math.isnan(got)) or abs(got - want) <= tol
    print("%s %s: %r (expected %r)" % ("ok  " if same else "FAIL", what, got, want))
    if not same:
        failures.append(what)


# first_crossing: y = 2 t sampled coarsely reaches 1 at t = 0.5 exactly.
t = np.array([0.0, 0.3, 0.6, 0.9])
expect("first_crossing, linear ramp", mpsval.first_crossing(t, 2 * t, 1.0), 0.5)
expect("first_crossing, level at or below the first sample", mpsval.first_crossing(t, 2 * t, -1.0), 0.0)
expect("first_crossing, level never reached", mpsval.first_crossing(t, 2 * t, 5.0), float("nan"))
# The first crossing, not a later one: y rises to 1, falls, rises again.
expect("first_crossing, first of two", mpsval.first_crossing([0, 1, 2, 3, 4], [0, 1, 0, 1, 0], 0.5), 0.5)

# zhou_first_passage: dry until 0.3 s, a linear rise to a 0.1 m head at
# 0.4 s, then 0.08 m, and 0.2 m at 0.6 s, after the head's 0.1 s window.
# h = 0.04 m at 0.34 s; the head is the maximum within 0.1 s after it.
tt = np.linspace(0.0, 1.0, 1001)
h = np.where(tt < 0.3, 0.0, np.where(tt < 0.4, (tt - 0.3), 0.08))
h[(tt >= 0.4) & (tt < 0.401)] = 0.1
h[np.abs(tt - 0.6) < 0.005] = 0.2
arrival, head = mpsval.zhou_first_passage(tt, h)
expect("zhou_first_passage arrival [s]", arrival, 0.34, 1e-9)
expect("zhou_first_passage head [m]", head, 0.1)
arrival, head = mpsval.zhou_first_passage(tt, np.zeros_like(tt))
expect("zhou_first_passage, dry gauge: arrival", arrival, float("nan"))
expect("zhou_first_passage, dry gauge: head", head, float("nan"))

# zhou_reflected_wave: only what comes after 1 s counts (0.3 m at 0.5 s does not);
# then h = 0.5 (t - 1.5) reaches 0.2 m at 1.9 s and 0.35 m at 2.2 s.
t3 = np.linspace(0.0, 2.5, 2501)
h3 = np.where(np.abs(t3 - 0.5) < 0.01, 0.3, 0.0) + np.where(t3 >= 1.5, 0.5 * (t3 - 1.5), 0.0)
arrival, height = mpsval.zhou_reflected_wave(t3, h3)
expect("zhou_reflected_wave arrival [s]", arrival, 1.9, 1e-9)
expect("zhou_reflected_wave height [m]", height, 0.35, 1e-9)

# rms_error / mean_abs_rel_error: the simulation sampled elsewhere than the reference.
ts = np.linspace(0.0, 2.0, 7)
tr = np.linspace(0.1, 1.9, 13)
expect("rms_error, offset by 0.01", mpsval.rms_error(ts, 3 * ts + 0.01, tr, 3 * tr), 0.01, 1e-12)
expect("mean_abs_rel_error, 10 % high", mpsval.mean_abs_rel_error(ts, 1.1 * (ts + 1), tr, tr + 1), 0.1, 1e-12)

# moving_average: a centred odd window leaves a linear signal unchanged away from the ends.
y = 0.5 * np.arange(20.0) + 2
ma = mpsval.moving_average(y, 5)
expect("moving_average of a line, interior", float(np.max(np.abs(ma[2:-2] - y[2:-2]))), 0.0, 1e-12)

# time_average: exact for a line sampled unevenly (1 ms, then 4 ms apart), away
# from the ends; a 2 ms window centred on a step from 0 to 1 between samples at
# 0.499 and 0.5 s reads (0.5 * 1 ms + 1 ms) / 2 ms = 0.75 there, 0 two samples before.
tu = np.concatenate([np.arange(0, 0.1, 0.001), np.arange(0.1, 0.3, 0.004)])
ta = mpsval.time_average(tu, 3 * tu + 1, 0.01)
inner = (tu > 0.01) & (tu < 0.29)
expect("time_average of an unevenly sampled line, interior", float(np.max(np.abs(ta[inner] - (3 * tu + 1)[inner]))), 0.0,
       1e-12)
ts_ = np.arange(0, 1.0001, 0.001)
step = np.where(ts_ < 0.5, 0.0, 1.0)
expect("time_average of a step at the step", float(mpsval.time_average(ts_, step, 0.002)[500]), 0.75, 1e-9)
expect("time_average of a step 2 ms before it", float(mpsval.time_average(ts_, step, 0.002)[498]), 0.0, 1e-12)

# window_mean: the mean of the piecewise-linear signal, not of the samples. A
# line sampled every 1 ms over [0, 0.1] s and every 4 ms after reads its value at
# the window's middle (the samples' mean would lean towards the dense part); a
# window reaching past the record is clipped to it; one outside it is nan.
expect("window_mean of an unevenly sampled line", mpsval.window_mean(tu, 3 * tu + 1, 0.05, 0.25), 3 * 0.15 + 1, 1e-12)
sel = (tu >= 0.05) & (tu <= 0.25)
expect("the samples' mean of the same line differs", abs(float(np.mean((3 * tu + 1)[sel])) - (3 * 0.15 + 1)) > 0.01, True, 0)
expect("window_mean clipped to the record", mpsval.window_mean(tu, 3 * tu + 1, 0.2, 0.5),
       3 * (0.2 + tu[-1]) / 2 + 1, 1e-12)
expect("window_mean of a step", mpsval.window_mean(ts_, step, 0.4, 0.6), 0.5 + 0.5 * 0.001 / 0.2, 1e-12)
expect("window_mean outside the record", mpsval.window_mean(tu, tu, 0.5, 0.6), float("nan"))

if failures:
    print("%d failed: %s" % (len(failures), ", ".join(failures)))
    sys.exit(1)
print("all ok")
