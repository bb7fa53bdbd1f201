"""The Python module: geometry and parameters, a run with every(), NumPy
views of the particle fields, library errors as Python exceptions, Ctrl-C,
and the library's own frame and checkpoint writers."""
import math
import os
import signal

import numpy as np
import pytest

import mps

A = 0.05715  # Martin & Moyce column width [m]


def small_case(spacing=A / 8):
    dam = mps.DamBreak(tank_length=6 * A, tank_height=3 * A, column_length=A, column_height=2 * A)
    p = mps.Parameters()
    p.spacing = spacing
    return dam, p


def test_parameters_name_every_component_setting():
    p = mps.Parameters()
    keys = p.keys()
    for k in ("case.spacing_m", "eos.sound_speed_m_s", "free_surface.beta", "integrator.courant",
              "pressure.keep_negative_pressure", "neighbors.skin_over_l0"):
        assert k in keys
    assert p["free_surface.beta"] == pytest.approx(0.97)
    p["free_surface.beta"] = 0.95
    assert p.to_dict()["free_surface.beta"] == pytest.approx(0.95)
    with pytest.raises(KeyError):
        p["free_surface.no_such"]
    with pytest.raises(ValueError,
                       match="scheme 'delta' is not available; this module has: wc-mps, delta-wc-mps, implicit-mps"):
        mps.Parameters("delta")
    d = mps.Parameters("delta-wc-mps")
    assert d["pressure.delta"] == pytest.approx(1.5) and d["integrator.artificial_viscosity_alpha"] == pytest.approx(0.02)
    q = mps.Parameters("implicit-mps")
    assert q.scheme == "implicit-mps" and "pressure.relaxation" in q.keys()
    assert q["pressure.diffusion"] == pytest.approx(0.6) and q["integrator.shifting"] == pytest.approx(0.05)
    assert q["integrator.artificial_viscosity_alpha"] == pytest.approx(0.02)


def test_the_semi_implicit_scheme_from_python():
    dam, _ = small_case()
    p = mps.Parameters("implicit-mps")
    p.spacing = A / 8
    p["integrator.courant"] = 0.1
    p["eos.sound_speed_m_s"] = 20.0
    assert math.isnan(p["pressure.compressibility_1_Pa"])  # unset: the equation of state's, 1 / (rho0 c0^2)
    sim = mps.Solver(dam, p)
    assert sim.components["pressure"].startswith("semi-implicit MPS")
    sim.run_until(0.05)
    stats = sim.pressure_solver
    assert stats["mean_iterations_per_step"] > 1 and stats["last_relative_residual"] <= p["pressure.tolerance"]
    assert stats["compressibility_1_Pa"] == pytest.approx(1 / (1000.0 * 20.0**2), rel=1e-12)
    assert mps.surge_front(sim) > A * 1.1
    assert sim.steps < 200


def test_the_diffusive_scheme_from_python():
    dam, _ = small_case()
    p = mps.Parameters("delta-wc-mps")
    p.spacing = A / 8
    sim = mps.Solver(dam, p)
    assert sim.components["pressure"].startswith("diffusive WC-MPS")
    assert sim.components["boundary"].startswith("wall + dummy particles, pressure extrapolated")
    sim.run_until(0.05)
    assert mps.surge_front(sim) > A * 1.1


def test_run_with_every_and_numpy_views():
    dam, p = small_case()
    sim = mps.Solver(dam, p)
    assert sim.components["pressure"].startswith("WC-MPS")
    fronts = []
    sim.every(0.01, lambda s: fronts.append((s.time, mps.surge_front(s))))
    n_fluid = int((sim.kind == 0).sum())
    sim.run_until(0.05)
    assert len(fronts) == 6 and fronts[-1][1] > fronts[0][1] + A / 8
    x, u, pr, kind, ids = sim.positions, sim.velocities, sim.pressure, sim.kind, sim.id
    n = len(ids)
    assert x.shape == (n, 2) and u.shape == (n, 2) and pr.shape == (n,) and kind.dtype == np.uint8
    assert (kind == 0).sum() == n_fluid
    assert sorted(ids) == list(range(n))
    # Views of the solver's memory, read-only, not copies.
    assert not x.flags.writeable and x.base is not None
    assert np.shares_memory(x, sim.positions)
    assert np.isfinite(pr).all() and pr[kind == 0].max() > 0
    # The column has collapsed: fluid moved downstream, and the bed is under pressure.
    assert x[kind == 0, 0].max() > A * 1.3


def test_bad_parameters_raise_value_error_with_the_library_message():
    dam, p = small_case()
    p["free_surface.beta"] = 1.5
    with pytest.raises(ValueError, match=r"free-surface threshold \(beta\) = 1.5 is outside the allowed range \(0, 1\]"):
        mps.Solver(dam, p)
    dam2, p2 = small_case()
    dam2.column_length = 10.0
    with pytest.raises(ValueError, match="does not fit in the tank"):
        mps.Solver(dam2, p2)


def test_runtime_stop_raises_simulation_error():
    dam, p = small_case()
    p.gravity = [0.0, 4000.0]  # water thrown upwards out of the domain
    sim = mps.Solver(dam, p)
    with pytest.raises(mps.SimulationError, match="left the domain"):
        sim.run_until(0.5)


def test_ctrl_c_stops_the_run_cleanly():
    dam, p = small_case()
    sim = mps.Solver(dam, p)
    sim.every(0.01, lambda s: os.kill(os.getpid(), signal.SIGINT) if s.time > 0.015 else None)
    with pytest.raises(KeyboardInterrupt):
        sim.run_until(1.0)
    t = sim.time
    assert 0.015 < t < 0.05
    sim.run_until(t + 0.005)  # the state is complete: the run goes on
    assert sim.time >= t + 0.005 - 1e-12


def test_frames_and_checkpoints_through_the_library_writers(tmp_path):
    dam, p = small_case()
    a = mps.Solver(dam, p)
    a.run_until(0.02)
    a.write_frame(str(tmp_path), "frames")
    a.save_checkpoint(str(tmp_path / "c.mpsc"))
    a.run_until(0.04)
    a.write_frame(str(tmp_path), "frames")
    pvd = (tmp_path / "frames.pvd").read_text()
    assert "frames_000000.vtu" in pvd and "frames_000001.vtu" in pvd
    b = mps.Solver(dam, p)
    b.restore(str(tmp_path / "c.mpsc"))
    b.run_until(0.04)
    assert b.steps == a.steps
    assert np.array_equal(b.positions, a.positions)
    assert np.array_equal(b.pressure, a.pressure)
