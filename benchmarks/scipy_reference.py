#!/usr/bin/env python3
"""Independent Python reference of the Downhole model, integrated with scipy's solve_ivp.

Written from /work/shared/MODEL.md (sections 1-5), not translated from the Rust code, so
that it can serve as an independent check of the equations in crates/downhole-model.

The right-hand side is a plain Python function using the math module (no vectorisation,
no numba): that is what a researcher would write today, and it is what the time-to-solution
comparison in benchmarks/README.md measures.

Usage:
    python3 benchmarks/scipy_reference.py --duration 30 --alpha 90 --rpm 60 --wob 100 \
        [--method LSODA|RK45|DOP853] [--rtol 1e-6] [--every 10] [--set name=value ...] \
        [--out py.csv] [--compare run.csv] [--json]

Tolerances: rtol is the user's (default 1e-6). atol is per component (see ATOL below), set
well under the scale on which each component matters to the physics:
    x, y        1e-8 m     (wall penetration is ~0.5-3 mm; k_wall * 1e-8 m = 0.2 N of ~10 kN)
    phi, theta  1e-6 rad   (these grow to ~190 rad, so rtol dominates after the first second)
    vx, vy      1e-6 m/s   (1000x below v_reg = 1e-3 m/s, the friction regularisation)
    phi_dot,
    theta_dot   1e-5 rad/s (1000x below w_reg = 0.01 rad/s, the bit friction regularisation)
    xi          1e-6 rad
"""

from __future__ import annotations

import argparse
import csv
import json
import math
import sys
import time

import numpy as np
from scipy.integrate import solve_ivp

G = 9.81

DEFAULTS = {
    "alpha_deg": 90.0,
    "wob_kn": 100.0,
    "rpm": 60.0,
    "hole_d": 0.2159,
    "collar_od": 0.1651,
    "collar_id": 0.0714,
    "span": 12.0,
    "youngs": 210e9,
    "rho_steel": 7850.0,
    "rho_mud": 1200.0,
    "drag_cd": 1.0,
    "zeta_lat": 0.05,
    "fluid_swirl": 0.0,
    "ecc": 0.003,
    "k_wall": 2e7,
    "zeta_wall": 0.2,
    "mu_s": 0.5,
    "mu_k": 0.3,
    "v_stribeck": 0.05,
    "v_reg": 1e-3,
    "j_bha": 200.0,
    "k_tors": 317.0,
    "c_tors": 5.0,
    "c_visc": 60.0,
    "j_td": 1000.0,
    "kp": 5000.0,
    "ki": 1000.0,
    "bit_r": 0.108,
    "mu_sb": 0.8,
    "mu_cb": 0.5,
    "gamma_b": 0.9,
    "w_reg": 0.01,
    "dt": 1e-4,
}

STATE = ["x", "y", "phi", "theta", "vx", "vy", "phi_dot", "theta_dot", "xi"]
ATOL = [1e-8, 1e-8, 1e-6, 1e-6, 1e-6, 1e-6, 1e-5, 1e-5, 1e-6]


def derived(p: dict) -> dict:
    """MODEL.md section 2, derived quantities."""
    Rh = p["hole_d"] / 2
    R = p["collar_od"] / 2
    ri = p["collar_id"] / 2
    L = p["span"]
    d = {}
    d["R"] = R
    d["delta"] = Rh - R
    A = math.pi * (R * R - ri * ri)
    EI = p["youngs"] * math.pi / 4 * (R**4 - ri**4)
    m = p["rho_steel"] * A * L / 2
    k0 = math.pi**4 * EI / (2 * L**3)
    P_cr = math.pi**2 * EI / L**2
    wob = p["wob_kn"] * 1e3
    d["wob"] = wob
    d["P_cr"] = P_cr
    d["k_eff"] = k0 * max(0.05, 1 - wob / P_cr)
    C_m = (Rh * Rh + R * R) / (Rh * Rh - R * R)
    m_f = p["rho_mud"] * math.pi * R * R * (L / 2) * C_m
    m_i = p["rho_mud"] * math.pi * ri * ri * (L / 2)
    M_l = m + m_f + m_i
    d["m"] = m
    d["k0"] = k0
    d["M_l"] = M_l
    d["W_s"] = (4 / math.pi) * m * G * (1 - p["rho_mud"] / p["rho_steel"])
    d["c_l"] = 2 * p["zeta_lat"] * math.sqrt(k0 * M_l)
    d["c_h"] = (2 / (3 * math.pi)) * p["rho_mud"] * p["drag_cd"] * 2 * R * L
    d["c_w"] = 2 * p["zeta_wall"] * math.sqrt(p["k_wall"] * M_l)
    d["me"] = m * p["ecc"]
    d["J_phi"] = p["j_bha"] + m * p["ecc"] ** 2
    d["Omega"] = p["rpm"] * 2 * math.pi / 60
    d["sin_alpha"] = math.sin(math.radians(p["alpha_deg"]))
    return d


def make_model(p: dict):
    """Return (rhs, observables) closures over the parameters."""
    d = derived(p)
    delta, R = d["delta"], d["R"]
    M_l, me, J_phi = d["M_l"], d["me"], d["J_phi"]
    k_eff, W_s, sa = d["k_eff"], d["W_s"], d["sin_alpha"]
    c_l, c_h, c_w = d["c_l"], d["c_h"], d["c_w"]
    Omega, wob = d["Omega"], d["wob"]
    k_wall = p["k_wall"]
    mu_s, mu_k, v_s, v_reg = p["mu_s"], p["mu_k"], p["v_stribeck"], p["v_reg"]
    swirl = p["fluid_swirl"]
    k_t, c_t, c_phi = p["k_tors"], p["c_tors"], p["c_visc"]
    ecc = p["ecc"]
    j_td, kp, ki = p["j_td"], p["kp"], p["ki"]
    bit_r, mu_sb, mu_cb, gam, w_reg = p["bit_r"], p["mu_sb"], p["mu_cb"], p["gamma_b"], p["w_reg"]
    # Schur complement of the lateral block, constant in phi: J_phi - (m e)^2 / M_l.
    J_red = J_phi - me * me / M_l
    exp, tanh, sqrt, sin, cos = math.exp, math.tanh, math.sqrt, math.sin, math.cos

    def forces(s):
        x, y, phi, theta, vx, vy, pd, td, xi = s
        r = sqrt(x * x + y * y)
        dpen = r - delta
        Fwx = Fwy = Tw = Fn = vslip = 0.0
        if dpen > 0.0:
            nx, ny = x / r, y / r
            Fn = k_wall * dpen + c_w * (nx * vx + ny * vy)
            vslip = -ny * vx + nx * vy + R * pd
            if Fn > 0.0:
                mu = (mu_k + (mu_s - mu_k) * exp(-abs(vslip) / v_s)) * tanh(vslip / v_reg)
                Ft = mu * Fn
                # F_wall = -F_n n - mu F_n t, t = (-ny, nx)
                Fwx = -Fn * nx + Ft * ny
                Fwy = -Fn * ny - Ft * nx
                Tw = -R * Ft
            else:
                Fn = 0.0
        else:
            vslip = 0.0
        mub = (mu_cb + (mu_sb - mu_cb) * exp(-gam * abs(pd))) * tanh(pd / w_reg)
        Tbit = wob * bit_r * mub
        Tmot = kp * (Omega - td) + ki * xi
        Tstr = k_t * (theta - phi) + c_t * (td - pd)
        return Fwx, Fwy, Tw, Fn, vslip, Tbit, Tmot, Tstr

    def rhs(t, s):
        x, y, phi, theta, vx, vy, pd, td, xi = s
        Fwx, Fwy, Tw, Fn, vslip, Tbit, Tmot, Tstr = forces(s)
        vn = sqrt(vx * vx + vy * vy)
        Ffx = -c_l * vx - c_h * vn * vx - swirl * c_l * pd * y
        Ffy = -c_l * vy - c_h * vn * vy + swirl * c_l * pd * x
        sp, cp = sin(phi), cos(phi)
        fx = me * pd * pd * cp - k_eff * x + Fwx + Ffx
        fy = me * pd * pd * sp - k_eff * y - W_s * sa + Fwy + Ffy
        fphi = Tstr - c_phi * pd - W_s * ecc * sa * cp + Tw - Tbit
        ftheta = Tmot - Tstr
        # Closed-form solve of the 3x3 block:
        #   M_l ax - me sp aphi = fx ;  M_l ay + me cp aphi = fy ;
        #   -me sp ax + me cp ay + J_phi aphi = fphi
        # => aphi (J_phi - me^2/M_l) = fphi + me (sp fx - cp fy) / M_l
        aphi = (fphi + me * (sp * fx - cp * fy) / M_l) / J_red
        ax = (fx + me * sp * aphi) / M_l
        ay = (fy - me * cp * aphi) / M_l
        return [vx, vy, pd, td, ax, ay, aphi, ftheta / j_td, Omega - td]

    def observables(s):
        Fwx, Fwy, Tw, Fn, vslip, Tbit, Tmot, Tstr = forces(s)
        return Fn, vslip, Tstr, Tbit, Tw, Tmot

    return rhs, observables, d


# ------------------------------------------------------------------------------- metrics


def wrap_deg(a):
    """Wrap degrees into (-180, 180]."""
    w = np.mod(a + 180.0, 360.0) - 180.0
    return np.where(w == -180.0, 180.0, w)


def metrics(cols: dict) -> dict:
    """MODEL.md section 5 metrics over the second half of the run (t >= t_end / 2)."""
    t = cols["t"]
    half = t >= t[-1] / 2 - 1e-12
    x, y = cols["x"][half], cols["y"][half]
    Fn = cols["normal_force"][half]
    vs = cols["slip_velocity"][half]
    pd = cols["phi_dot"][half]
    contact = Fn > 0
    beta = wrap_deg(np.degrees(np.arctan2(y, x)) + 90.0)
    out = {"samples": int(half.sum())}
    out["contact_fraction"] = float(contact.mean())
    if contact.any():
        out["roll_fraction"] = float((np.abs(vs[contact]) < 5e-3).mean())
        b = beta[contact]
        out["fan_span_deg"] = float(np.percentile(b, 98) - np.percentile(b, 2))
        out["fan_center_deg"] = float(np.median(b))
    else:
        out["roll_fraction"] = out["fan_span_deg"] = out["fan_center_deg"] = float("nan")
    out["bit_stick_fraction"] = float((pd < 0.1).mean())
    mean = pd.mean()
    out["ssi"] = float((pd.max() - pd.min()) / (2 * mean)) if mean != 0 else float("nan")
    out["mean_phi_dot"] = float(mean)
    out["mean_abs_wall_torque"] = float(np.abs(cols["wall_torque"][half]).mean())
    return out


COLUMNS = STATE + ["normal_force", "slip_velocity", "string_torque", "bit_torque",
                   "wall_torque", "motor_torque"]


def read_csv(path: str) -> dict:
    data = np.genfromtxt(path, delimiter=",", names=True)
    return {name: np.asarray(data[name], dtype=float) for name in data.dtype.names}


def compare(py: dict, ref: dict, t_early: float = 2.0) -> dict:
    """Max / RMS differences of x, y, phi_dot, theta_dot on common row times."""
    n = min(len(py["t"]), len(ref["t"]))
    if not np.allclose(py["t"][:n], ref["t"][:n], atol=1e-9):
        raise SystemExit("row times of the two CSVs differ; use the same --every")
    out = {}
    for label, mask in (("full", np.ones(n, bool)), (f"first_{t_early:g}s", ref["t"][:n] <= t_early + 1e-12)):
        o = {}
        for k in ("x", "y", "phi_dot", "theta_dot"):
            diff = py[k][:n][mask] - ref[k][:n][mask]
            o[k] = {
                "max_abs": float(np.max(np.abs(diff))),
                "rms": float(np.sqrt(np.mean(diff * diff))),
                "ref_range": float(np.ptp(ref[k][:n][mask])),
            }
        out[label] = o
    return out


# ------------------------------------------------------------------------------- main


def parse_args(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--duration", type=float, default=30.0)
    ap.add_argument("--alpha", type=float)
    ap.add_argument("--rpm", type=float)
    ap.add_argument("--wob", type=float)
    ap.add_argument("--set", action="append", default=[], metavar="NAME=VALUE")
    ap.add_argument("--method", default="LSODA", choices=["LSODA", "RK45", "DOP853", "Radau", "BDF"])
    ap.add_argument("--rtol", type=float, default=1e-6)
    ap.add_argument("--atol-scale", type=float, default=1.0,
                    help="multiply the per-component atol vector by this factor")
    ap.add_argument("--every", type=int, default=10,
                    help="output rows at t = k * every * dt, like the CLI (default 10)")
    ap.add_argument("--out", help="write the time series as CSV (same columns as the CLI)")
    ap.add_argument("--compare", metavar="RUN.csv", help="CSV from `downhole run` to compare with")
    ap.add_argument("--count-calls", action="store_true",
                    help="also count rhs calls with a wrapper (adds a little overhead)")
    ap.add_argument("--json", action="store_true", help="print a JSON summary instead of text")
    return ap.parse_args(argv)


def main(argv=None):
    a = parse_args(argv)
    p = dict(DEFAULTS)
    for item in a.set:
        name, _, value = item.partition("=")
        if name not in p:
            raise SystemExit(f"unknown parameter '{name}'")
        p[name] = float(value)
    if a.alpha is not None:
        p["alpha_deg"] = a.alpha
    if a.rpm is not None:
        p["rpm"] = a.rpm
    if a.wob is not None:
        p["wob_kn"] = a.wob

    rhs, observables, d = make_model(p)
    h = a.every * p["dt"]
    nrows = int(round(a.duration / h)) + 1
    t_eval = np.arange(nrows) * h
    t_eval[-1] = min(t_eval[-1], a.duration)
    atol = [v * a.atol_scale for v in ATOL]

    calls = [0]

    def counted(t, s):
        calls[0] += 1
        return rhs(t, s)

    t0 = time.perf_counter()
    sol = solve_ivp(counted if a.count_calls else rhs, (0.0, a.duration), [0.0] * 9, method=a.method, t_eval=t_eval,
                    rtol=a.rtol, atol=atol)
    wall = time.perf_counter() - t0
    if not sol.success:
        print(f"solve_ivp failed: {sol.message}", file=sys.stderr)
        return 3

    Y = sol.y
    cols = {"t": sol.t}
    for i, k in enumerate(STATE):
        cols[k] = Y[i]
    obs = np.array([observables(Y[:, j]) for j in range(Y.shape[1])]).T
    for i, k in enumerate(COLUMNS[9:]):
        cols[k] = obs[i]
    wall_total = time.perf_counter() - t0

    if a.out:
        with open(a.out, "w", newline="") as f:
            w = csv.writer(f)
            w.writerow(["t"] + COLUMNS)
            for j in range(len(sol.t)):
                w.writerow([repr(float(cols[k][j])) for k in ["t"] + COLUMNS])

    summary = {
        "method": a.method,
        "rtol": a.rtol,
        "atol": atol,
        "duration_s": a.duration,
        "wall_time_s": wall,
        "wall_time_with_observables_s": wall_total,
        "nfev": int(sol.nfev),
        "rhs_calls_counted": calls[0] if a.count_calls else None,
        "njev": int(sol.njev),
        "nlu": int(sol.nlu),
        "metrics": metrics(cols),
    }
    if a.compare:
        ref = read_csv(a.compare)
        summary["compare"] = compare(cols, ref)
        summary["compare_metrics_ref"] = metrics(ref)

    if a.json:
        print(json.dumps(summary, indent=2))
        return 0
    print(f"method {a.method}  rtol {a.rtol:g}  duration {a.duration:g} s")
    print(f"wall time (solve_ivp)       {wall:.3f} s")
    print(f"rhs evaluations (nfev)      {sol.nfev}   (njev {sol.njev}, nlu {sol.nlu})")
    if a.count_calls:
        print(f"rhs calls counted           {calls[0]}")
    m = summary["metrics"]
    print("metrics (second half):      " + ", ".join(f"{k} {v:.4g}" for k, v in m.items()))
    if a.compare:
        print(f"compare with {a.compare}:")
        for label, o in summary["compare"].items():
            for k, v in o.items():
                print(f"  {label:>9} {k:>9}: max |diff| {v['max_abs']:.3e}  rms {v['rms']:.3e}"
                      f"  (ref range {v['ref_range']:.3e})")
        mr = summary["compare_metrics_ref"]
        print("  metrics of the reference:  " + ", ".join(f"{k} {v:.4g}" for k, v in mr.items()))
    return 0


if __name__ == "__main__":
    sys.exit(main())
