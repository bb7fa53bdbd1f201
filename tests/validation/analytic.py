"""Shallow-water dam-break solutions on a horizontal frictionless bed, dam at
x = 0, reservoir depth h0 for x < 0 (data/validation/README.md).
Ritter (1892), dry bed; Stoker (1957), wet bed with downstream depth h1."""
import math

import numpy as np

G = 9.81


def ritter(x, t, h0):
    """Depth h [m] and velocity u [m/s] at positions x [m] (array) and time t > 0 [s]."""
    c0 = math.sqrt(G * h0)
    x = np.asarray(x, dtype=float)
    h = np.where(x <= -c0 * t, h0, np.where(x > 2 * c0 * t, 0.0, (2 * c0 - x / t) ** 2 / (9 * G)))
    u = np.where(x <= -c0 * t, 0.0, np.where(x > 2 * c0 * t, 0.0, 2.0 / 3.0 * (c0 + x / t)))
    return h, u


def stoker(h0, h1):
    """(h_m, u_m, S): plateau depth [m], plateau velocity [m/s], bore speed [m/s]."""
    c0, c1 = math.sqrt(G * h0), math.sqrt(G * h1)

    def residual(S):
        cm2 = c1 * c1 / 2 * (math.sqrt(1 + 8 * S * S / (c1 * c1)) - 1)
        um_bore = S - c1 * c1 / (4 * S) * (1 + math.sqrt(1 + 8 * S * S / (c1 * c1)))
        return um_bore - 2 * (c0 - math.sqrt(cm2))

    lo, hi = c1 * 1.0001, 2 * c0 + c1
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if residual(lo) * residual(mid) <= 0:
            hi = mid
        else:
            lo = mid
    S = 0.5 * (lo + hi)
    cm2 = c1 * c1 / 2 * (math.sqrt(1 + 8 * S * S / (c1 * c1)) - 1)
    return cm2 / G, 2 * (c0 - math.sqrt(cm2)), S
