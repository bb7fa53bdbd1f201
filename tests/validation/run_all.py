"""Validation driver: runs every dam-break case of the source paper at its
validation resolution, compares with experiment or the shallow-water solution,
and writes into one folder a PNG per compared quantity, metrics.json and
report.md (a table per case: metric, value, resolution, particles, wall time).

usage: run_all.py --bin build/release/examples --out out/validation [--quick]
                  [--only martin_moyce,janosi,larocque,zhou,implicit,delta,float,kleefsman] [--threads N]
                  [--zhou-fine]
                  [--kleefsman-dx 0.025,0.0125] [--kleefsman-end S] [--kleefsman-scheme wc-mps,delta-wc-mps]
--quick runs coarse, short versions (minutes) to check the pipeline.
The 3D case (kleefsman, Kleefsman et al. 2005) is not in the default --only:
at l0 = 0.025 m 1 s of flow takes about 9 min on two threads (the diffusive scheme 16 min), 6 s
some 1 to 3.5 h; name it and its resolutions
(0.025 and 0.0125 m: the 0.55 m depth is a whole number of spacings)."""
import argparse
import json
import math
import os
import subprocess
import sys
import time

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import analytic  # noqa: E402
import mpsval  # noqa: E402

G, RHO = 9.81, 1000.0
ap = argparse.ArgumentParser()
ap.add_argument("--bin", required=True)
ap.add_argument("--out", required=True)
ap.add_argument("--quick", action="store_true")
ap.add_argument("--only", default="martin_moyce,janosi,larocque,zhou,implicit,delta,float")
ap.add_argument("--zhou-fine", action="store_true",
                help="add the diffusive scheme's Zhou run at l0 = 0.005 m to 1.3 s (about 1 h on one thread)")
ap.add_argument("--threads", type=int, default=0)
ap.add_argument("--kleefsman-dx", default="0.025,0.0125", help="resolutions [m] of the 3D case, comma-separated")
ap.add_argument("--kleefsman-end", type=float, default=6.0, help="end time [s] of the 3D case")
ap.add_argument("--kleefsman-scheme", default="wc-mps",
                help="pressure schemes of the 3D case, comma-separated (wc-mps, delta-wc-mps)")
ap.add_argument("--reuse", action="store_true", help="reuse completed runs already in --out (recompute metrics, plots)")
args = ap.parse_args()
os.makedirs(args.out, exist_ok=True)
only = args.only.split(",")
metrics, tables = {}, {}
t_start = time.time()


run_seconds = {}


def wall_time(r):
    """Solver wall time from t = 0 [s]: over every segment of a restarted run
    (wall_time_total_s), else the last segment's (older run.json files, or a
    restart from a checkpoint that does not record it)."""
    total = r.get("wall_time_total_s")
    return total if total is not None else r["wall_time_s"]


ran = {}  # name -> command of the runs of this invocation (a section repeating one reads it)


def run(exe, name, *flags):
    out = os.path.join(args.out, "runs", name)
    cmd = [os.path.join(args.bin, exe), "--out", out, "--threads", str(args.threads)] + [str(f) for f in flags]
    done = os.path.join(out, "run.json")
    again = ran.get(name) == cmd
    ran[name] = cmd
    if not again and not (args.reuse and os.path.exists(done) and json.load(open(done))["status"] == "completed"):
        print("run:", " ".join(cmd), flush=True)
        subprocess.run(cmd, check=True, stderr=subprocess.DEVNULL if args.quick else None)
    r = json.load(open(done))
    run_seconds[name] = wall_time(r)
    # Every fluid particle is in the tank or, with --remove-spilled, counted
    # as spilled over a wall's top.
    kept = r["fluid_particles_conserved"] or (
        r.get("fluid_particles_spilled", 0) > 0
        and r["fluid_particles_now"] + r["fluid_particles_spilled"] == r["particles"]["fluid"])
    assert r["status"] == "completed" and kept, (name, r["status"])
    return out, r


def row(case, metric, value, r, formula=""):
    tables.setdefault(case, []).append(
        (metric, value, r["parameters"]["case"]["spacing_m"], r["particles"]["total"], wall_time(r), formula))
    metrics.setdefault(case, {})[metric] = value


snapshots = []  # (png, caption)
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools"))
import snapshots as snaps  # noqa: E402


def snapshot(out, png, times, caption):
    """Particles coloured by pressure at `times` (the frames nearest to them)."""
    got = snaps.snapshots(os.path.join(out, "frames.pvd"), os.path.join(args.out, png), times, title=caption)
    snapshots.append((png, "%s, t = %s s" % (caption, ", ".join("%.2f" % t for t in got))))


def save(fig, name):
    fig.tight_layout()
    fig.savefig(os.path.join(args.out, name), dpi=110)
    plt.close(fig)


def hydrostatic_rows(side, label, out, r, l0, H=0.5):
    """Still water (hydrostatic example, depth H): the bed pressure read by a
    sensor on the bed (the fluid pressure interpolated on its middle half),
    its mean against rho g H and its std; the bed row's (the lowest fluid
    particles', l0/2 above the bed) mean against rho g H and against its
    depth H - l0/2, and its std; over t in [0.5, 1] s ([0.1, 0.3] s with
    --quick), and the mean speed at the end."""
    p = mpsval.read_csv(os.path.join(out, "probes.csv"))
    sel, g_h = p["t_s"] >= (0.1 if args.quick else 0.5), RHO * G * H
    pf, pb = p["p_bed_face_Pa"][sel], p["p_bed_Pa"][sel]
    row(side, "%shydrostatic bed sensor mean / rho g H - 1, l0 = %g m" % (label, l0), pf.mean() / g_h - 1, r,
        "t in [0.5, 1] s, sensor on the bed's middle half (target within 2 %)")
    row(side, "%shydrostatic bed sensor std / rho g H, l0 = %g m" % (label, l0), pf.std() / g_h, r,
        "t in [0.5, 1] s (target <= 3 %)")
    row(side, "%shydrostatic bed-pressure mean / rho g H - 1, l0 = %g m" % (label, l0), pb.mean() / g_h - 1, r,
        "t in [0.5, 1] s, the bed row")
    row(side, "%shydrostatic bed-pressure mean / rho g (H - l0/2) - 1, l0 = %g m" % (label, l0),
        pb.mean() / (RHO * G * (H - l0 / 2)) - 1, r, "t in [0.5, 1] s, the bed row's depth")
    row(side, "%shydrostatic bed-pressure std / rho g H, l0 = %g m" % (label, l0), pb.std() / g_h, r,
        "t in [0.5, 1] s, the bed row (target <= 3 %)")
    row(side, "%shydrostatic mean speed at the end / sqrt(g H), l0 = %g m" % (label, l0),
        p["mean_speed_m_s"][-1] / math.sqrt(G * H), r, "at t = 1 s (target <= 0.5 %)")


def reflected_wave_rows(side, label, p, r):
    """Arrival time and height of the wave reflected from the downstream wall
    at H1 and H2 against the experiment (mpsval.zhou_reflected_wave; the
    simulated gauge through its 20 ms moving average), for runs to 2.2 s."""
    if p["t_s"][-1] < 2.2:
        return
    dt_probe = float(np.median(np.diff(p["t_s"])))
    for gname in ("H1", "H2"):
        gd = mpsval.data("zhou_1999_gauge_%s.csv" % gname)
        te, he = mpsval.zhou_reflected_wave(gd["t_s_raw"] - 3.42, gd["h_m"])
        ts, hs = mpsval.zhou_reflected_wave(p["t_s"], mpsval.moving_average(p[gname + "_m"], round(0.02 / dt_probe)))
        row(side, "%sZhou %s reflected wave arrival [s]" % (label, gname), ts, r,
            "first h >= 0.2 m after t = 1 s (20 ms average); experiment %.3f s" % te)
        row(side, "%sZhou %s reflected wave arrival - experiment [s]" % (label, gname), ts - te, r)
        row(side, "%sZhou %s reflected wave height [m]" % (label, gname), hs, r,
            "max of h over t in [1, 2.2] s (20 ms average); experiment %.3f m" % he)


def first_passage_rows(side, label, p, r):
    """The front's first passage at H1 and H2 against the experiment
    (mpsval.zhou_first_passage: first h >= 0.04 m, and the head, the maximum
    of h over the 0.1 s after it), the experiment on t = t_raw - 3.42 s, and
    the gauges' RMS error behind the head, up to 1.3 s."""
    for gname in ("H1", "H2"):
        gd = mpsval.data("zhou_1999_gauge_%s.csv" % gname)
        te, he = mpsval.zhou_first_passage(gd["t_s_raw"] - 3.42, gd["h_m"])
        ts, hs = mpsval.zhou_first_passage(p["t_s"], p[gname + "_m"])
        row(side, "%sZhou %s front arrival - experiment [s]" % (label, gname), ts - te, r,
            "first h >= 0.04 m at %.3f s; experiment %.3f s" % (ts, te))
        row(side, "%sZhou %s front head height [m]" % (label, gname), hs, r,
            "max of h over the 0.1 s after the arrival; experiment %.3f m" % he)
        t = gd["t_s_raw"] - 3.42
        m = (t >= te + 0.1) & (t <= min(1.3, p["t_s"][-1]))
        if m.any():
            row(side, "%sZhou %s RMS behind the head [m]" % (label, gname),
                mpsval.rms_error(p["t_s"], p[gname + "_m"], t[m], gd["h_m"][m]), r,
                "t from the experiment's arrival + 0.1 s to 1.3 s")


def zhou_rows(side, label, out, r):
    """The Zhou gauges before the reflected wave, the reflected wave (runs to
    2.2 s) and, for each P1 sensor, the noise, the mean, the first peak and
    its time and the second peak (runs past t* = 6.5) of one run."""
    h1, h2 = mpsval.data("zhou_1999_gauge_H1.csv"), mpsval.data("zhou_1999_gauge_H2.csv")
    p = mpsval.read_csv(os.path.join(out, "probes.csv"))
    for gname, gd in (("H1", h1), ("H2", h2)):
        t = gd["t_s_raw"] - 3.42
        m = (t >= 0) & (t <= min(1.3, p["t_s"][-1]))
        row(side, "%s Zhou %s RMS error, t <= 1.3 s [m]" % (label, gname),
            mpsval.rms_error(p["t_s"], p[gname + "_m"], t[m], gd["h_m"][m]), r)
        # The data's time origin is an estimate, +-0.03 s (Zhou et al. 1999
        # give the recorder's clock): the same error at either end of it.
        for origin in (3.39, 3.45):
            t = gd["t_s_raw"] - origin
            m = (t >= 0) & (t <= min(1.3, p["t_s"][-1]))
            row(side, "%s Zhou %s RMS at t = t_raw - %.2f s, t <= 1.3 s [m]" % (label, gname, origin),
                mpsval.rms_error(p["t_s"], p[gname + "_m"], t[m], gd["h_m"][m]), r,
                "the time origin's uncertainty (3.42 +- 0.03 s)")
    first_passage_rows(side, label + " ", p, r)
    reflected_wave_rows(side, label + " ", p, r)
    ts = p["t_s"] * math.sqrt(G / 0.6)
    dt_probe = float(np.median(np.diff(p["t_s"])))
    p1 = mpsval.data("zhou_1999_pressure_P1.csv")
    second_exp = float(p1["pstar"][(p1["tstar"] >= 5) & (p1["tstar"] <= 6.5)].max())
    for col, sensor in (("P1_Pa", "wall-particle mean"), ("P1_face_Pa", "face 0.115-0.205 m"),
                       ("P1_point_0.12m_Pa", "point at 0.12 m"), ("P1_band_Pa", "band 0.07-0.16 m")):
        if col not in p:
            continue
        ps = p[col] / (RHO * G * 0.6)
        smooth = mpsval.moving_average(ps, round(0.02 / dt_probe))
        ma5 = mpsval.moving_average(ps, round(0.005 / dt_probe))
        sel = (ts >= 3.2) & (ts <= 5)
        first = (ts >= 2.3) & (ts <= 3.5)
        if sel.any():
            row(side, "%s Zhou P1 noise / rho g H, %s" % (label, sensor),
                float(np.sqrt(np.mean((ps[sel] - smooth[sel]) ** 2))), r,
                "RMS of raw minus its 20 ms moving average, t* in [3.2, 5]")
            row(side, "%s Zhou P1 mean / rho g H, %s" % (label, sensor), float(ps[sel].mean()), r,
                "t* in [3.2, 5] (Buchner 2002: 0.545)")
        if first.any():
            kmax = int(np.argmax(np.where(first, ma5, -np.inf)))
            row(side, "%s Zhou P1 first peak / rho g H, %s" % (label, sensor), float(ma5[kmax]), r,
                "max of the 5 ms moving average, t* in [2.3, 3.5], at t* = %.2f (measured 0.69)" % ts[kmax])
            row(side, "%s Zhou P1 first peak time t*, %s" % (label, sensor), float(ts[kmax]), r)
        if ts[-1] >= 6.5:
            second = (ts >= 5) & (ts <= 6.5)
            k2 = int(np.argmax(np.where(second, ma5, -np.inf)))
            row(side, "%s Zhou P1 second peak / rho g H, %s" % (label, sensor), float(ma5[k2]), r,
                "max of the 5 ms moving average, t* in [5, 6.5], at t* = %.2f (measured %.3f)" % (ts[k2], second_exp))


# ---- 1. Martin & Moyce (1952) -------------------------------------------------
if "martin_moyce" in only:
    a = 0.05715
    for n2 in (2, 1):
        if args.quick:
            series = [a / 10]
        else:
            series = [a / 20, a / 40, 0.00125, 0.00075] if n2 == 2 else [a / 20, 0.00125]
        front, height = mpsval.data("martin_moyce_1952_n2_%d_front.csv" % n2), mpsval.data(
            "martin_moyce_1952_n2_%d_height.csv" % n2)
        end = 0.3 if n2 == 2 else 0.45
        fig, ax = plt.subplots(1, 2, figsize=(11, 4))
        for l0 in series:
            out, r = run("martin_moyce", "mm_n2_%d_l0_%.5f" % (n2, l0), "--n2", n2, "--dx", l0,
                         "--end-time", 0.1 if args.quick else end)
            p = mpsval.read_csv(os.path.join(out, "probes.csv"))
            ez, eh = mpsval.martin_moyce_errors(p, n2)
            case = "Martin & Moyce n2=%d" % n2
            row(case, "Z error, l0=%.5f m" % l0, ez, r, "mean of abs(Z_sim - Z_exp)/Z_exp over the table's T")
            row(case, "H error, l0=%.5f m" % l0, eh, r, "mean of abs(H_sim - H_exp)/H_exp over tau in [0.5, 3]")
            lab = "WC-MPS, l0 = %.2f mm (%d particles)" % (l0 * 1e3, r["particles"]["total"])
            ax[0].plot(p["T"], p["Z"], label=lab)
            ax[1].plot(p["tau"], p["H"], label=lab)
        ax[0].plot(front["T"], front["Z"], "ko", label="Martin & Moyce (1952)")
        ax[1].plot(height["tau"], height["H"], "ko", label="Martin & Moyce (1952)")
        tl = "T = t sqrt(2g/a) [-]" if n2 == 2 else "T = t sqrt(g/a) [-]"
        ax[0].set(xlabel=tl, ylabel="Z = x_front / a [-]", title="Surge front, n^2 = %d" % n2, xlim=(0, 3.5))
        ax[1].set(xlabel="tau = t sqrt(g/a) [-]", ylabel="H = eta / (n^2 a) [-]", title="Residual height at the wall",
                  xlim=(0, 4))
        for x in ax:
            x.legend(fontsize=7)
            x.grid(alpha=0.3)
        save(fig, "martin_moyce_n2_%d.png" % n2)

# ---- 2. Janosi et al. (2004), wet bed vs Stoker -------------------------------
if "janosi" in only:
    h0, L, gate = 0.15, 0.38, 0.38
    for h1 in (0.038, 0.018):
        l0 = 0.01 if args.quick else 0.0025
        end = 0.3 if args.quick else 0.5
        hm, um, S = analytic.stoker(h0, h1)
        for gated in (True, False):
            tag = "gate" if gated else "instant"
            flags = ["--dx", l0, "--end-time", end, "--downstream-depth", h1, "--profile-every", 0.02]
            if not gated:
                flags.append("--no-gate")
            first = h1 == 0.038 and gated
            if first:
                flags += ["--vtu-every", 0.05]
            out, r = run("janosi_wet_bed", "janosi_h1_%.3f_%s" % (h1, tag), *flags)
            if first:
                snapshot(out, "janosi_snapshots.png", [0.1, 0.2, 0.3, 0.4] if not args.quick else [0.1, 0.2],
                         "Janosi h1 = 0.038 m, gate lifted, l0 = %g m" % l0)
            p = mpsval.read_csv(os.path.join(out, "probes.csv"))
            prof = mpsval.read_csv(os.path.join(out, "profiles.csv"))
            # Stoker is valid until the back-wall reflection arrives, t < L / c0.
            t_valid = L / math.sqrt(G * h0)
            sel = (p["t_s"] >= 0.1) & (p["t_s"] <= t_valid)
            s_sim = float(np.polyfit(p["t_s"][sel], p["front_m"][sel], 1)[0])
            # Plateau: middle half of [gate + (u_m - c_m) t, gate + S t] at profile times in the window.
            cm = math.sqrt(G * hm)
            plateau = []
            for t in sorted(set(prof["t_s"])):
                if t < 0.15 or t > t_valid:
                    continue
                xa, xb = gate + (um - cm) * t, gate + S * t
                m = (prof["t_s"] == t) & (prof["x_m"] > xa + 0.25 * (xb - xa)) & (prof["x_m"] < xb - 0.25 * (xb - xa))
                plateau.append(prof["eta_m"][m].mean())
            hm_sim = float(np.mean(plateau))
            case = "Janosi wet bed h1=%.3f m (%s)" % (h1, "gate 1.5 m/s" if gated else "instantaneous")
            row(case, "bore speed [m/s]", s_sim, r, "slope of the bore position over t in [0.1, L/c0]")
            row(case, "bore speed error", (s_sim - S) / S, r, "(S_sim - S_Stoker)/S_Stoker, S_Stoker = %.3f m/s" % S)
            row(case, "plateau depth [m]", hm_sim, r, "mean eta over the middle half of the plateau, t in [0.15, L/c0]")
            row(case, "plateau depth error", (hm_sim - hm) / hm, r, "(h_sim - h_m)/h_m, h_m = %.4f m" % hm)
            fig, ax = plt.subplots(figsize=(10, 4))
            for t in (0.1, 0.2, 0.3):
                m = np.isclose(prof["t_s"], prof["t_s"][np.argmin(np.abs(prof["t_s"] - t))])
                tt = prof["t_s"][m][0]
                ax.plot(prof["x_m"][m], prof["eta_m"][m], label="WC-MPS t = %.2f s" % tt)
                x = np.linspace(0, 2.93, 600)
                xi = x - gate
                hr = np.where(xi < -math.sqrt(G * h0) * tt, h0,
                              np.where(xi < (um - cm) * tt, (2 * math.sqrt(G * h0) - xi / tt) ** 2 / (9 * G),
                                       np.where(xi < S * tt, hm, h1)))
                ax.plot(x, hr, "k--", lw=0.8, label="Stoker t = %.2f s" % tt if t == 0.1 else None)
            ax.set(xlabel="x from the upstream wall [m]", ylabel="free-surface elevation eta [m]",
                   title="Janosi et al. wet bed, h0 = 0.15 m, h1 = %.3f m, %s" % (h1, tag), xlim=(0, 1.2))
            ax.legend(fontsize=7)
            ax.grid(alpha=0.3)
            save(fig, "janosi_h1_%.3f_%s_profiles.png" % (h1, tag))
            fig, ax = plt.subplots(figsize=(6, 4))
            ax.plot(p["t_s"], p["front_m"] - gate, label="WC-MPS bore")
            ax.plot(p["t_s"], S * p["t_s"], "k--", label="Stoker, S = %.3f m/s" % S)
            ax.set(xlabel="t [s]", ylabel="bore position from the gate [m]", title="Bore, h1 = %.3f m, %s" % (h1, tag))
            ax.legend()
            ax.grid(alpha=0.3)
            save(fig, "janosi_h1_%.3f_%s_bore.png" % (h1, tag))

# ---- 3. LaRocque et al. (2013) vs Ritter --------------------------------------
if "larocque" in only:
    gate = 3.37
    for h0 in (0.25, 0.35):
        l0 = 0.03 if args.quick else 0.01
        end = (0.5 if args.quick else 2.0) if h0 == 0.25 else 0.3
        out, r = run("larocque", "larocque_h0_%.2f" % h0, "--h0", h0, "--dx", l0, "--end-time", end)
        prof = mpsval.read_csv(os.path.join(out, "profiles.csv"))
        vel = mpsval.read_csv(os.path.join(out, "velocity_profiles.csv"))
        case = "LaRocque h0=%.2f m" % h0
        fig, ax = plt.subplots(figsize=(10, 4))
        for t in sorted(set(prof["t_s"])):
            m = prof["t_s"] == t
            x = prof["x_m"][m]
            hr, _ = analytic.ritter(x - gate, t, h0)
            up = (x < gate) & (x > 0.5)  # upstream of the gate, away from the back wall
            e = float(np.sqrt(np.mean((prof["eta_m"][m][up] - hr[up]) ** 2)))
            row(case, "profile RMS error upstream, t=%.2f s [m]" % t, e, r,
                "sqrt(mean (eta_sim - h_Ritter)^2) over 0.5 m < x < gate")
            ax.plot(x, prof["eta_m"][m], label="WC-MPS t = %.2f s" % t)
            ax.plot(x, hr, "k--", lw=0.8, label="Ritter" if t == min(prof["t_s"]) else None)
        ax.set(xlabel="x from the upstream wall [m] (gate at 3.37 m)", ylabel="eta [m]",
               title="LaRocque et al. dry bed, h0 = %.2f m" % h0)
        ax.legend(fontsize=7)
        ax.grid(alpha=0.3)
        save(fig, "larocque_h0_%.2f_profiles.png" % h0)
        fig, ax = plt.subplots(figsize=(6, 5))
        for t in sorted(set(vel["t_s"])):
            m = vel["t_s"] == t
            xs = vel["x_m"][m][0]
            _, ur = analytic.ritter(np.array([xs - gate]), t, h0)
            hr, _ = analytic.ritter(np.array([xs - gate]), t, h0)
            w = vel["particles"][m]
            ubar = float(np.sum(vel["u_m_s"][m] * w) / np.sum(w))
            row(case, "depth-averaged u at x=%.2f m, t=%.2f s [m/s]" % (xs, t), ubar, r,
                "particle-weighted mean of u in the strip; Ritter %.3f m/s" % ur[0])
            row(case, "depth-averaged u error, t=%.2f s [m/s]" % t, ubar - ur[0], r, "u_sim - u_Ritter")
            ax.plot(vel["u_m_s"][m], vel["y_m"][m], "o-", ms=3, label="WC-MPS t = %.2f s" % t)
            ax.plot([ur[0], ur[0]], [0, hr[0]], "k--", lw=0.8)
        ax.set(xlabel="horizontal velocity u [m/s]", ylabel="height above the bed y [m]",
               title="Velocity %.1f m upstream of the gate (Ritter: dashed)" % (gate - xs))
        ax.legend(fontsize=7)
        ax.grid(alpha=0.3)
        save(fig, "larocque_h0_%.2f_velocity.png" % h0)

# ---- 4. Zhou et al. (1999) -----------------------------------------------------
if "zhou" in only:
    H, t0 = 0.6, 3.42
    h1, h2, p1 = mpsval.data("zhou_1999_gauge_H1.csv"), mpsval.data("zhou_1999_gauge_H2.csv"), mpsval.data(
        "zhou_1999_pressure_P1.csv")
    runs = [(0.015, 0, 4.0), (0.01, 0, 4.0)] if not args.quick else [(0.03, 0, 1.8)]
    study = [] if args.quick else [(0.015, c, 2.0) for c in (10, 25, 35)]
    results = {}
    for l0, c0, end in runs + study:
        name = "zhou_l0_%.3f_c0_%s" % (l0, c0 or "default")
        frames = (l0, c0, end) == (runs + study)[-1 if args.quick else 1]
        out, r = run("zhou", name, "--dx", l0, "--end-time", end, *(["--c0", c0] if c0 else []),
                     *(["--vtu-every", 0.05] if frames else []))
        if frames:
            snapshot(out, "zhou_snapshots.png", [0.3, 0.6, 0.9, 1.2, 1.6, 2.0] if not args.quick else [0.3, 0.9, 1.5],
                     "Zhou, l0 = %g m" % l0)
        p = mpsval.read_csv(os.path.join(out, "probes.csv"))
        results[(l0, c0)] = (p, r)
        case = "Zhou l0=%.3f m, c0=%s" % (l0, ("%g m/s" % c0) if c0 else "default %.1f m/s" % r["parameters"]["eos"]["sound_speed_m_s"])
        tsim = p["t_s"]
        for gname, g in (("H1", h1), ("H2", h2)):
            t = g["t_s_raw"] - t0
            m = (t >= 0) & (t <= tsim[-1])
            row(case, "%s RMS error [m]" % gname, mpsval.rms_error(tsim, p[gname + "_m"], t[m], g["h_m"][m]), r,
                "sqrt(mean (h_sim - h_exp)^2) over the recorded window, t = t_raw - 3.42 s")
        first_passage_rows(case, "", p, r)
        reflected_wave_rows(case, "", p, r)
        ps = p["P1_Pa"] / (RHO * G * H)
        ts = tsim * math.sqrt(G / H)
        # Peaks of the 20 ms moving average (raw WC-MPS pressure is noisy): the
        # impact peak, t* in [2, 4.5], and the second peak, t* in [5, 6.5].
        dt = float(np.median(np.diff(tsim)))
        w = max(1, int(round(0.02 / dt)))
        smooth = mpsval.moving_average(p["P1_Pa"], w)
        pss = smooth / (RHO * G * H)
        for label, lo, hi in (("impact", 2.0, 4.5), ("second", 5.0, 6.5)):
            sel_s, sel_e = (ts >= lo) & (ts <= hi), (p1["tstar"] >= lo) & (p1["tstar"] <= hi)
            if not sel_s.any():
                continue
            k = int(np.argmax(np.where(sel_s, pss, -np.inf)))
            ke = int(np.argmax(np.where(sel_e, p1["pstar"], -np.inf)))
            row(case, "P1 %s peak p/(rho g H)" % label, float(pss[k]), r,
                "max of the 20 ms average over t* in [%g, %g]; experiment %.3f" % (lo, hi, p1["pstar"][ke]))
            row(case, "P1 %s peak time t*" % label, float(ts[k]), r, "t* = t sqrt(g/H); experiment %.2f" % p1["tstar"][ke])
        m = (p1["tstar"] >= 2) & (p1["tstar"] <= 7) & (p1["tstar"] <= ts[-1])
        row(case, "P1 RMS error of p/(rho g H), t* in [2, 7]", mpsval.rms_error(ts, ps, p1["tstar"][m], p1["pstar"][m]),
            r, "sqrt(mean (p*_sim - p*_exp)^2)")
        # Noise: RMS of P1 minus its 20 ms centred moving average, after impact.
        after = tsim > 0.6
        row(case, "P1 noise [Pa]", float(np.sqrt(np.mean((p["P1_Pa"][after] - smooth[after]) ** 2))), r,
            "RMS of P1 minus its 20 ms moving average, t > 0.6 s")
    for gname, g in (("H1", h1), ("H2", h2)):
        fig, ax = plt.subplots(figsize=(8, 4))
        for (l0, c0), (p, r) in results.items():
            if c0 == 0:
                ax.plot(p["t_s"], p[gname + "_m"], label="WC-MPS l0 = %g m (%d particles)" % (l0, r["particles"]["total"]))
        ax.plot(g["t_s_raw"] - t0, g["h_m"], "k.", label="Zhou et al. (1999), t = t_raw - 3.42 s")
        ax.set(xlabel="t [s]", ylabel="water height [m]", title="Gauge %s" % gname, xlim=(0, 4))
        ax.legend(fontsize=7)
        ax.grid(alpha=0.3)
        save(fig, "zhou_%s.png" % gname)
    for label, keep in (("resolution", lambda c0: c0 == 0), ("sound_speed", lambda c0: True)):
        fig, ax = plt.subplots(figsize=(8, 4))
        for (l0, c0), (p, r) in results.items():
            if keep(c0) and (label == "resolution" or l0 == 0.015 or args.quick):
                ax.plot(p["t_s"] * math.sqrt(G / H), p["P1_Pa"] / (RHO * G * H), lw=0.8,
                        label="WC-MPS l0 = %g m, c0 = %.0f m/s" % (l0, r["parameters"]["eos"]["sound_speed_m_s"]))
        ax.plot(p1["tstar"], p1["pstar"], "k.", label="Buchner (2002) experiment")
        ax.set(xlabel="t* = t sqrt(g/H) [-]", ylabel="p / (rho g H) [-]", title="Pressure P1 on the downstream wall",
               xlim=(0, 8))
        ax.legend(fontsize=7)
        ax.grid(alpha=0.3)
        save(fig, "zhou_P1_%s.png" % label)

# ---- 5. The three pressure schemes side by side ---------------------------------
# The same cases with the paper's WC-MPS, the diffusive WC-MPS (--scheme
# delta-wc-mps: continuity equation + density diffusion, wall pressure
# extrapolated from the fluid, hydrostatic start, alpha = 0.02, corrected
# gradient, shifting) and the semi-implicit MPS (--scheme implicit-mps,
# C = 0.1): hydrostatic bed pressure and mean speed, the Martin & Moyce front,
# the Zhou gauges before the reflected wave and the P1 noise; steps, CG
# iterations and the wall time per simulated second of each against WC-MPS.
if "implicit" in only:
    side = "The three pressure schemes side by side"
    schemes = ("wc-mps", "delta-wc-mps", "implicit-mps")
    for hl0 in ((0.02,) if args.quick else (0.02, 0.01)):
      for scheme in schemes:
        extra = ["--scheme", scheme] + (["--courant", "0.1"] if scheme == "implicit-mps" else [])
        out, r = run("hydrostatic", "hydro_%s_l0_%.3f" % (scheme, hl0), "--dx", hl0, "--end-time",
                     0.3 if args.quick else 1.0, *extra)
        hydrostatic_rows(side, scheme + " ", out, r, hl0)
        row(side, "%s steps (hydrostatic, l0 = %g m)" % (scheme, hl0), r["steps"], r)
        if "pressure_solver" in r:
            row(side, "%s CG iterations per step, mean (hydrostatic)" % scheme,
                r["pressure_solver"]["mean_iterations_per_step"], r)
    a = 0.05715
    mm_l0 = a / 10 if args.quick else a / 40
    walls = {}
    for scheme in schemes:
        extra = ["--scheme", scheme] + (["--courant", "0.1"] if scheme == "implicit-mps" else [])
        name = ("mm_n2_2_l0_%.5f" % mm_l0) if scheme == "wc-mps" else "mm_%s_l0_%.5f" % (scheme, mm_l0)
        out, r = run("martin_moyce", name, "--n2", 2, "--dx", mm_l0, "--end-time", 0.1 if args.quick else 0.3, *extra)
        ez, eh = mpsval.martin_moyce_errors(mpsval.read_csv(os.path.join(out, "probes.csv")), 2)
        row(side, "%s Martin & Moyce Z error, l0 = a/%d" % (scheme, round(a / mm_l0)), ez, r)
        row(side, "%s Martin & Moyce H error, l0 = a/%d" % (scheme, round(a / mm_l0)), eh, r)
        row(side, "%s steps (Martin & Moyce)" % scheme, r["steps"], r)
        walls[("mm", scheme)] = wall_time(r) / r["simulated_time_s"]
    zl0, zend = (0.03, 1.4) if args.quick else (0.01, 1.5)  # P1 windows end at t* = 5 (1.24 s), gauges at 1.3 s
    for scheme in schemes:
        extra = ["--scheme", scheme] + (["--courant", "0.1"] if scheme == "implicit-mps" else [])
        name = "zhou_%s_l0_%.3f" % (scheme, zl0)  # not section 4's run, which goes on to 4 s
        out, r = run("zhou", name, "--dx", zl0, "--end-time", zend, *extra)
        zhou_rows(side, scheme, out, r)
        row(side, "%s steps (Zhou)" % scheme, r["steps"], r)
        if "pressure_solver" in r:
            row(side, "%s CG iterations per step, mean / max (Zhou)" % scheme,
                r["pressure_solver"]["mean_iterations_per_step"], r,
                "max %d" % r["pressure_solver"]["max_iterations_per_step"])
        walls[("zhou", scheme)] = wall_time(r) / r["simulated_time_s"]
    for case in ("mm", "zhou"):
        for scheme in schemes[1:]:
            row(side, "wall time per simulated second, %s / wc-mps, %s" % (
                scheme, "Martin & Moyce" if case == "mm" else "Zhou"),
                walls[(case, scheme)] / walls[(case, "wc-mps")], r, "same l0, same machine (shared)")

# ---- 5b. The diffusive WC-MPS: resolution, sensors and sound speed ------------
# --scheme delta-wc-mps alone: still water at l0 = 0.02, 0.01, 0.005 m (the
# bed pressure's mean and std over t in [0.5, 1] s, the speed at 1 s); the Zhou
# case to 2.2 s at l0 = 0.02, 0.015, 0.01 m (and 0.005 m to 1.3 s with
# --zhou-fine): the gauges before the reflected wave, the reflected wave's
# arrival and height at H1 and H2, and for each P1 sensor the noise, the mean,
# the first peak and its time and the second peak; then the sound-speed study
# of section 4 (l0 = 0.015 m, c0 = 10, 25, 35 m/s, to 2 s) with this scheme;
# and still water, Zhou (l0 = 0.01 m) and Martin & Moyce (a/40) with
# --surface-extrapolation, with --shifting 0 and with --shifting-tangential.
# The Zhou runs end at 2.2 s, after the reflected wave has passed both gauges:
# with this scheme's lower viscosity a splash particle of the run-up jet went
# over the 2.0 m wall top at t = 2.47 s (l0 = 0.01 m) and the run stopped.
if "delta" in only:
    side = "The diffusive WC-MPS: resolution, sensors and sound speed"
    for hl0 in ((0.02,) if args.quick else (0.02, 0.01, 0.005)):
        out, r = run("hydrostatic", "hydro_delta-wc-mps_l0_%.3f" % hl0, "--dx", hl0, "--end-time",
                     0.3 if args.quick else 1.0, "--scheme", "delta-wc-mps")
        hydrostatic_rows(side, "", out, r, hl0)
    zruns = [(0.03, 1.4)] if args.quick else [(0.02, 2.2), (0.015, 2.2), (0.01, 2.2)] + (
        [(0.005, 1.3)] if args.zhou_fine else [])
    zres = {}
    for zl0, zend in zruns:
        out, r = run("zhou", "zhou_delta-wc-mps_l0_%.3f_to_%gs" % (zl0, zend), "--dx", zl0, "--end-time", zend,
                     "--scheme", "delta-wc-mps")
        zhou_rows(side, "l0 = %g m:" % zl0, out, r)
        zres[zl0] = (mpsval.read_csv(os.path.join(out, "probes.csv")), r)
    # Three variants of the defaults, each on still water and the Zhou case at
    # l0 = 0.01 m and Martin & Moyce at a/40: the surface particles' pressure
    # extrapolated from the interior (--surface-extrapolation, off by default),
    # the defaults without particle shifting (--shifting 0), and the shift
    # tangential near the free surface (--shifting-tangential, off by default).
    hl0, (zl0, zend), mm_l0 = (0.02, (0.03, 1.4), 0.05715 / 10) if args.quick else (0.01, (0.01, 1.5), 0.05715 / 40)
    for label, tag, flags in (("surface extrapolation", "extrapolated", ["--surface-extrapolation"]),
                              ("without shifting", "unshifted", ["--shifting", 0]),
                              ("tangential shifting", "tangential", ["--shifting-tangential"])):
        ext = ["--scheme", "delta-wc-mps"] + flags
        out, r = run("hydrostatic", "hydro_delta-wc-mps_%s_l0_%.3f" % (tag, hl0), "--dx", hl0, "--end-time",
                     0.3 if args.quick else 1.0, *ext)
        hydrostatic_rows(side, label + ": ", out, r, hl0)
        out, r = run("zhou", "zhou_delta-wc-mps_%s_l0_%.3f" % (tag, zl0), "--dx", zl0, "--end-time", zend, *ext)
        zhou_rows(side, "%s, l0 = %g m:" % (label, zl0), out, r)
        out, r = run("martin_moyce", "mm_delta-wc-mps_%s_l0_%.5f" % (tag, mm_l0), "--n2", 2, "--dx", mm_l0,
                     "--end-time", 0.1 if args.quick else 0.3, *ext)
        ez, eh = mpsval.martin_moyce_errors(mpsval.read_csv(os.path.join(out, "probes.csv")), 2)
        row(side, "%s: Martin & Moyce Z error, l0 = a/%d" % (label, round(0.05715 / mm_l0)), ez, r)
        row(side, "%s: Martin & Moyce H error, l0 = a/%d" % (label, round(0.05715 / mm_l0)), eh, r)
    for c0 in (() if args.quick else (10, 25, 35)):
        out, r = run("zhou", "zhou_delta-wc-mps_l0_0.015_c0_%g" % c0, "--dx", 0.015, "--end-time", 2.0, "--c0", c0,
                     "--scheme", "delta-wc-mps")
        zhou_rows(side, "c0 = %g m/s, l0 = 0.015 m:" % c0, out, r)
    p1 = mpsval.data("zhou_1999_pressure_P1.csv")
    fig, axes = plt.subplots(2, 1, figsize=(8, 7), sharex=True)
    for ax, col, sensor in ((axes[0], "P1_face_Pa", "face sensor, 0.115-0.205 m"),
                            (axes[1], "P1_point_0.12m_Pa", "point sensor at 0.12 m")):
        for zl0, (p, r) in zres.items():
            dt_probe = float(np.median(np.diff(p["t_s"])))
            ax.plot(p["t_s"] * math.sqrt(G / 0.6), mpsval.moving_average(p[col], round(0.005 / dt_probe)) / (RHO * G * 0.6),
                    lw=0.8, label="diffusive WC-MPS l0 = %g m (%d particles), 5 ms average" % (zl0, r["particles"]["total"]))
        ax.plot(p1["tstar"], p1["pstar"], "k.", ms=3, label="Buchner (2002) experiment")
        ax.set(ylabel="p / (rho g H) [-]", title="Zhou P1, %s" % sensor, xlim=(0, 8))
        ax.legend(fontsize=7)
        ax.grid(alpha=0.3)
    axes[1].set(xlabel="t* = t sqrt(g/H) [-]")
    save(fig, "delta_zhou_P1_resolution.png")
    fig, axes = plt.subplots(2, 1, figsize=(8, 7), sharex=True)
    for ax, gname in zip(axes, ("H1", "H2")):
        gd = mpsval.data("zhou_1999_gauge_%s.csv" % gname)
        for zl0, (p, r) in zres.items():
            ax.plot(p["t_s"], p[gname + "_m"], lw=0.8, label="diffusive WC-MPS l0 = %g m" % zl0)
        ax.plot(gd["t_s_raw"] - 3.42, gd["h_m"], "k.", ms=3, label="Zhou et al. (1999), t = t_raw - 3.42 s")
        ax.set(ylabel="water height [m]", title="Gauge %s" % gname, xlim=(0, 2.2))
        ax.legend(fontsize=7)
        ax.grid(alpha=0.3)
    axes[1].set(xlabel="t [s]")
    save(fig, "delta_zhou_gauges.png")

# ---- 6. Single precision beside double ------------------------------------------
# WC-MPS as model<2, float> (--precision float) on the cases of section 5:
# the hydrostatic bed pressure, the Martin & Moyce front at a/40 and the Zhou
# gauges and P1 at l0 = 0.01 m, each with its difference from double (the
# rows of section 5) and the wall time per simulated second against double.
if "float" in only:
    side, base = "Single precision (float) beside double", "The three pressure schemes side by side"
    H, g_h = 0.5, RHO * G * 0.5
    doubles = metrics.get(base, {})

    def with_double(metric_float, metric_double, value, r, formula=""):
        row(side, metric_float, value, r, formula)
        if metric_double in doubles:
            row(side, metric_float + " - double", value - doubles[metric_double], r)

    walls = {}
    for hl0 in ((0.02,) if args.quick else (0.02, 0.01)):
        out, r = run("hydrostatic", "hydro_float_l0_%.3f" % hl0, "--dx", hl0, "--end-time", 0.3 if args.quick else 1.0,
                     "--precision", "float")
        p = mpsval.read_csv(os.path.join(out, "probes.csv"))
        sel = p["t_s"] >= (0.1 if args.quick else 0.5)
        with_double("float hydrostatic bed-pressure mean / rho g H - 1, l0 = %g m" % hl0,
                    "wc-mps hydrostatic bed-pressure mean / rho g H - 1, l0 = %g m" % hl0,
                    p["p_bed_Pa"][sel].mean() / g_h - 1, r, "t in [0.5, 1] s")
        with_double("float hydrostatic bed-pressure std / rho g H, l0 = %g m" % hl0,
                    "wc-mps hydrostatic bed-pressure std / rho g H, l0 = %g m" % hl0,
                    p["p_bed_Pa"][sel].std() / g_h, r, "t in [0.5, 1] s")
    a = 0.05715
    mm_l0 = a / 10 if args.quick else a / 40
    out, r = run("martin_moyce", "mm_float_l0_%.5f" % mm_l0, "--n2", 2, "--dx", mm_l0, "--end-time",
                 0.1 if args.quick else 0.3, "--precision", "float")
    ez, eh = mpsval.martin_moyce_errors(mpsval.read_csv(os.path.join(out, "probes.csv")), 2)
    tag = round(a / mm_l0)
    with_double("float Martin & Moyce Z error, l0 = a/%d" % tag, "wc-mps Martin & Moyce Z error, l0 = a/%d" % tag, ez, r)
    with_double("float Martin & Moyce H error, l0 = a/%d" % tag, "wc-mps Martin & Moyce H error, l0 = a/%d" % tag, eh, r)
    zl0, zend = (0.03, 1.4) if args.quick else (0.01, 1.5)
    out, r = run("zhou", "zhou_float_l0_%.3f" % zl0, "--dx", zl0, "--end-time", zend, "--precision", "float")
    before = set(metrics.get(side, {}))
    zhou_rows(side, "float", out, r)
    for metric in [m for m in metrics[side] if m not in before]:
        twin = "wc-mps" + metric[len("float"):]
        if twin in doubles:
            row(side, metric + " - double", metrics[side][metric] - doubles[twin], r)
    zname = "zhou_l0_%.3f_c0_default" % zl0
    if zname in run_seconds:
        dz = json.load(open(os.path.join(args.out, "runs", zname, "run.json")))
        row(side, "wall time per simulated second, float / double, Zhou", (wall_time(r) / r["simulated_time_s"]) /
            (wall_time(dz) / dz["simulated_time_s"]), r, "same l0, same machine (shared)")

# ---- 7. 3D: the SPHERIC Test 2 dam break against a box (Kleefsman et al. 2005) ----
# Water heights H1-H4 (RMS error over the simulated part of t in [0, 6] s) and
# the box pressures: P1's onset (first reading > 1 kPa; measured 0.396 s),
# first peak (largest reading in t in [0.3, 0.6] s; measured 11.2 kPa at
# 0.415 s), P1-P4 means over t in [0.45, 0.6] s and [0.6, 1.0] s (means of
# the piecewise-linear signal, mpsval.window_mean: the record is sampled
# unevenly), P5-P8 onset and means over t in [2, 3] s; the surge's arrival at H3 and H2 (also in 2D, the same
# column without the box); the reservoir's level H4 and the returning wave
# against 1D shallow water. The solver's probes read every 1 ms (the data's
# interval).
if "kleefsman" in only:
    side = "3D dam break against a box (Kleefsman et al. 2005, SPHERIC Test 2)"
    ref_h, ref_p = mpsval.data("kleefsman_2005_heights.csv"), mpsval.data("kleefsman_2005_pressures.csv")

    def first_time(t, hit):
        # The first sample time at which `hit` holds (nan if it never does).
        return float(t[np.argmax(hit)]) if hit.any() else float("nan")

    def onset(t, p, level=1000.0, after=0.0):
        # The first reading above `level` from `after` on (a pressure [Pa] by
        # default; also a height [m]).
        return first_time(t, (p > level) & (t >= after))

    def fall(t, h, drop=0.01):
        # First time the height reads `drop` below its start, the mean over
        # t <= 20 ms (the measured H4 swings by +-4 mm in that time).
        return first_time(t, h < h[t <= 0.02].mean() - drop)

    def peak(t, p, a, b, window=0.0):
        # The largest reading in [a, b] and its time; with a window [s], of
        # the centred moving average over it (the same filter on the
        # simulation and on the measurement).
        if window > 0:
            p = mpsval.time_average(t, p, window)
        sel = (t >= a) & (t <= b)
        k = np.argmax(p[sel])
        return float(p[sel][k]), float(t[sel][k])

    # Positions in the data's x (from the box end): the column's face, H4, H3
    # and H2, P1's face of the box; the tank is 3.22 m long.
    face, gauge_x, p1_x = 1.992, {4: 2.638, 3: 1.488, 2: 0.992}, 0.8245
    ref_arr = {k: first_time(ref_h["t_s"], ref_h["H%d_m" % k] > 0.01) for k in (3, 2)}
    ref_onset = onset(ref_p["t_s"], ref_p["P1_Pa"])
    # The reservoir's level, H4 (0.582 m from its back wall), against 1D
    # shallow water (frictionless, no box: analytic.shallow_water_tank) over
    # t in [0.8, 2.5] s: from when the draining column has become shallow
    # (0.2-0.3 m deep over 1.2 m; before, its vertical acceleration is not
    # hydrostatic) until the water returning from the far wall reaches H4
    # (measured at about 2.7 s). Nothing downstream of the gate reaches H4
    # before that, so the box does not matter there.
    # The wave returning from the far wall (x = 0): the first reading above
    # 0.2 m at H3 after 1.8 s and above 0.15 m at H4 after 2.5 s, against the
    # measurement and the same 1D shallow water, which reflects it (no box).
    res_a, res_b = 0.8, 2.5
    returns = {3: (1.8, 0.2), 4: (2.5, 0.15)}
    sw_t, sw_h, _ = analytic.shallow_water_tank(3.22, face, 3.22, 0.55, [gauge_x[3], gauge_x[4]], 3.5, cells=1000)
    sw = {3: sw_h[:, 0], 4: sw_h[:, 1]}
    res_sel = (ref_h["t_s"] >= res_a) & (ref_h["t_s"] <= res_b)

    def reservoir_error(t, h):
        # RMS and mean of h - measured over [res_a, res_b] (nan if t ends before).
        if t[-1] < res_b:
            return float("nan"), float("nan")
        d = np.interp(ref_h["t_s"][res_sel], t, h) - ref_h["H4_m"][res_sel]
        return float(np.sqrt(np.mean(d * d))), float(np.mean(d))

    sw_rms, sw_bias = reservoir_error(sw_t, sw[4])
    sw_ret = {k: onset(sw_t, sw[k], lev, a) for k, (a, lev) in returns.items()}
    for scheme, kl0 in [(s, d) for s in args.kleefsman_scheme.split(",")
                        for d in ([0.05] if args.quick else [float(v) for v in args.kleefsman_dx.split(",")])]:
        end = 0.6 if args.quick else args.kleefsman_end
        name = "kleefsman_l0_%.4f" % kl0 if scheme == "wc-mps" else "kleefsman_%s_l0_%.4f" % (scheme, kl0)
        # The experiment's tank is open at the top, 1 m high; the model's walls
        # are 1.5 m high, and spray that clears them would have left the
        # experiment's tank too (at l0 = 0.0125 m the first impact throws some
        # over): it leaves the run, counted in the report.
        out, r = run("kleefsman", name, "--dx", kl0, "--end-time", end, "--scheme", scheme, "--remove-spilled")
        p = mpsval.read_csv(os.path.join(out, "probes.csv"))
        t = p["t_s"]
        tag = "l0 = %g m" % kl0 + ("" if scheme == "wc-mps" else ", " + scheme)
        row(side, "fluid particles spilled over the 1.5 m walls (of %d), %s" % (r["particles"]["fluid"], tag),
            r["fluid_particles_spilled"], r)
        png = name[len("kleefsman_"):]
        fig, axes = plt.subplots(2, 2, figsize=(10, 6), sharex=True)
        for k, ax in zip(range(1, 5), axes.flat):
            name = "H%d_m" % k
            sel = (ref_h["t_s"] <= min(6.0, t[-1]))
            row(side, "H%d RMS error [m], t in [0, %.3g] s, %s" % (k, min(6.0, t[-1]), tag),
                mpsval.rms_error(t, p[name], ref_h["t_s"][sel], ref_h[name][sel]), r)
            ax.plot(ref_h["t_s"], ref_h[name], "k.", ms=2, label="Kleefsman et al. (2005)")
            ax.plot(t, p[name], "r-", lw=1, label="mps, " + tag)
            if k in sw:
                ax.plot(sw_t, sw[k], "b--", lw=1, label="1D shallow water, no box")
                ax.legend()
            ax.set_title(name[:-2])
            ax.set_ylabel("water height [m]")
        axes[1, 0].set_xlabel("t [s]")
        axes[1, 1].set_xlabel("t [s]")
        axes[0, 0].legend()
        save(fig, "kleefsman_heights_%s.png" % png)
        rms4, bias4 = reservoir_error(t, p["H4_m"])
        if not math.isnan(rms4):
            row(side, "H4 RMS error [m], t in [%g, %g] s, %s" % (res_a, res_b, tag), rms4, r,
                "mean error %+.3f m; 1D shallow water (frictionless, no box, 1 000 cells): RMS %.3f m, mean %+.3f m" % (
                    bias4, sw_rms, sw_bias))
        for k, (a, lev) in returns.items():
            if t[-1] >= a + 0.7:
                row(side, "H%d returning wave (first > %g m after %g s) [s], %s" % (k, lev, a, tag),
                    onset(t, p["H%d_m" % k], lev, a), r, "measured %.3f s; 1D shallow water, no box %.3f s" % (
                        onset(ref_h["t_s"], ref_h["H%d_m" % k], lev, a), sw_ret[k]))
        p1_onset = onset(t, p["P1_Pa"])
        row(side, "P1 onset (first > 1 kPa) [s], %s" % tag, p1_onset, r, "measured %.3f s" % ref_onset)
        # The same onset on a clock that starts with the column's fall: the
        # measured H4 falls 1 cm at 0.068 s, sooner than an instantaneous
        # release can (0.099 s from the t = 0+ potential flow, 0.104 s in 2D
        # runs converged in l0), so the data's t = 0 lies after the gate
        # began to open; this figure does not depend on where it lies.
        ref_fall, fall4 = fall(ref_h["t_s"], ref_h["H4_m"]), fall(t, p["H4_m"])
        row(side, "H4 first 1 cm fall [s], %s" % tag, fall4, r, "measured %.3f s" % ref_fall)
        row(side, "P1 onset after H4's first 1 cm fall [s], %s" % tag, p1_onset - fall4, r,
            "measured %.3f s" % (ref_onset - ref_fall))
        # The surge's arrival (first reading above 1 cm) at H3 and H2, 0.504 m
        # and 1.0 m past the column's face, and its travel from one to the
        # other and on to P1's onset (1.168 m past the face): the travel times
        # do not depend on where the data's t = 0 lies either.
        arr = {k: first_time(t, p["H%d_m" % k] > 0.01) for k in (3, 2)}
        for k in (3, 2):
            row(side, "H%d surge arrival (first > 1 cm) [s], %s" % (k, tag), arr[k], r,
                "%.3f m past the column's face; measured %.3f s" % (face - gauge_x[k], ref_arr[k]))
        row(side, "surge travel H3 -> H2 [s], %s" % tag, arr[2] - arr[3], r,
            "%.3f m; measured %.3f s" % (gauge_x[3] - gauge_x[2], ref_arr[2] - ref_arr[3]))
        row(side, "H2 arrival -> P1 onset [s], %s" % tag, p1_onset - arr[2], r,
            "%.3f m; measured %.3f s" % (gauge_x[2] - p1_x, ref_onset - ref_arr[2]))
        if ((t >= 0.3) & (t <= 0.6)).any():
            value, at = peak(t, p["P1_Pa"], 0.3, 0.6)
            row(side, "P1 first peak [Pa], %s" % tag, value, r,
                "at t = %.3f s; measured 11.2 kPa at 0.415 s; sampled every %.3g ms" % (
                    at, 1e3 * float(np.median(np.diff(t)))))
            # Averaged over 1 ms (the record's interval around its peaks) and
            # over 5 ms, the same filter on both.
            for ms in (1, 5):
                value, at = peak(t, p["P1_Pa"], 0.3, 0.6, 1e-3 * ms)
                row(side, "P1 first peak of the %d ms moving average [Pa], %s" % (ms, tag), value, r,
                    "at t = %.3f s; measured %.0f Pa at %.3f s, averaged alike" % (
                        (at,) + peak(ref_p["t_s"], ref_p["P1_Pa"], 0.3, 0.6, 1e-3 * ms)))
        for k in range(1, 5):
            name = "P%d_Pa" % k
            # Just after the impact, before the flow over the box has settled
            # (the record's P1-P4 are 5-6.3 kPa there, the window
            # [0.6, 1] s 3.1-3.7 kPa): what a run to 0.6 s can say.
            if t[-1] >= 0.6:
                row(side, "P%d mean over t in [0.45, 0.6] s [Pa], %s" % (k, tag), mpsval.window_mean(t, p[name], 0.45, 0.6),
                    r, "measured %.0f Pa" % mpsval.window_mean(ref_p["t_s"], ref_p[name], 0.45, 0.6))
            if t[-1] >= 1.0:
                row(side, "P%d mean over t in [0.6, 1] s [Pa], %s" % (k, tag), mpsval.window_mean(t, p[name], 0.6, 1.0), r,
                    "measured %.0f Pa" % mpsval.window_mean(ref_p["t_s"], ref_p[name], 0.6, 1.0))
        for k in range(5, 9):
            name = "P%d_Pa" % k
            if t[-1] >= 3.0:
                row(side, "P%d onset (first > 1 kPa after 1 s) [s], %s" % (k, tag), onset(t, p[name], after=1.0), r,
                    "measured %.3f s" % onset(ref_p["t_s"], ref_p[name], after=1.0))
                row(side, "P%d mean over t in [2, 3] s [Pa], %s" % (k, tag), mpsval.window_mean(t, p[name], 2.0, 3.0), r,
                    "measured %.0f Pa" % mpsval.window_mean(ref_p["t_s"], ref_p[name], 2.0, 3.0))
        fig, axes = plt.subplots(4, 2, figsize=(10, 9), sharex=True)
        for k in range(1, 9):
            ax = axes[(k - 1) % 4, (k - 1) // 4]
            name = "P%d_Pa" % k
            ax.plot(ref_p["t_s"], ref_p[name] / 1e3, "k-", lw=0.6, label="Kleefsman et al. (2005)")
            ax.plot(t, p[name] / 1e3, "r-", lw=0.6, label="mps, " + tag)
            ax.set_title(name[:-3])
            ax.set_ylabel("p [kPa]")
            ax.set_xlim(0, min(6.0, max(t[-1], 1.0)))
        axes[0, 0].legend()
        save(fig, "kleefsman_pressures_%s.png" % png)
        row(side, "particles (fluid), steps, %s" % tag, r["particles"]["fluid"], r, "%d steps" % r["steps"])
    # The same column in 2D (dam_break: the tank's length, the column, no box),
    # gauges 0.504 m and 1.0 m past the column's face where H3 and H2 stand: the
    # surge's arrival without the third dimension, at a finer l0 than 3D allows.
    for scheme in args.kleefsman_scheme.split(","):
        l2 = 0.05 if args.quick else 0.0125
        # dam_break's x runs from the column's wall: x = 3.22 m - the data's x.
        out, r = run("dam_break", "kleefsman_2d_%s_l0_%.4f" % (scheme, l2), "--dx", l2, "--end-time", 0.5,
                     "--scheme", scheme, "--tank-length", 3.22, "--column-length", round(3.22 - face, 4),
                     "--column-height", 0.55, "--gauge", round(3.22 - gauge_x[3], 4),
                     "--gauge", round(3.22 - gauge_x[2], 4), "--probe-every", 0.001)
        p = mpsval.read_csv(os.path.join(out, "probes.csv"))
        for col, k in (("gauge1_m", 3), ("gauge2_m", 2)):
            row(side, "2D, same column: surge arrival %.3f m past the face [s], l0 = %g m, %s" % (
                face - gauge_x[k], l2, scheme), first_time(p["t_s"], p[col] > 0.01), r,
                "measured (H%d) %.3f s" % (k, ref_arr[k]))

# ---- report ------------------------------------------------------------------
total = time.time() - t_start
json.dump(metrics, open(os.path.join(args.out, "metrics.json"), "w"), indent=1)
with open(os.path.join(args.out, "report.md"), "w") as f:
    f.write("# mps validation report\n\n%s run: %d simulations, %.0f s of solver wall time in all (sum of "
            "run.json wall_time_total_s, from t = 0 over restarts); this invocation took %.0f s%s. Threads: %s.\n\n" % (
                "quick" if args.quick else "full", len(run_seconds), sum(run_seconds.values()), total,
                " (runs reused)" if args.reuse else "", args.threads or "all"))
    for case, rows in tables.items():
        f.write("## %s\n\n| metric | value | l0 [m] | particles | wall time [s] | formula |\n|---|---|---|---|---|---|\n" % case)
        for metric, value, l0, n, wall, formula in rows:
            f.write("| %s | %.4g | %.5g | %d | %.1f | %s |\n" % (metric, value, l0, n, wall, formula))
        f.write("\n")
    if snapshots:
        f.write("## Snapshots\n\nParticles coloured by pressure [Pa] (walls grey). The paper shows such views "
                "(its Fig. 5 and 11) without giving their times; these times show the release, the impact and the "
                "reflection.\n\n")
        for png, caption in snapshots:
            f.write("![%s](%s)\n\n%s\n\n" % (caption, png, caption))
    f.write("Plots: " + ", ".join(sorted(n for n in os.listdir(args.out) if n.endswith(".png"))) + "\n")
print("report: %s (%.0f s)" % (os.path.join(args.out, "report.md"), total))
