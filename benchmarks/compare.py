#!/usr/bin/env python3
"""Time to solution and accuracy: `downhole run` (Rust) against scipy solve_ivp (Python).

Runs the same 30 s default scenario (alpha 90 deg, 60 rpm, 100 kN) with
  - the downhole CLI, RK4 at dt = 1e-4 (the project's reference path) and at a coarser dt,
  - the downhole CLI with `--integrator adaptive --rtol R` and `--integrator bdf --rtol R`
    if this build has them,
  - benchmarks/scipy_reference.py with LSODA at rtol 1e-6 (the baseline of issue 4) and
    a few other scipy settings,
each `--repeat` times, round-robin over the methods (median reported), and measures every run's error against a tight
reference solution (scipy DOP853 at rtol 1e-12, computed once), so that speed can be read
at equal accuracy. All CSVs have rows at t = k * 1e-3 s.

Timing: wall time of the whole CLI process (time.perf_counter around subprocess.run,
including process start and writing the CSV); also the same run without CSV rows
(`--every` beyond the duration: summary only) and the CLI's own integration time (its
`steps_per_second`, which excludes the CSV). For scipy two figures: solve_ivp alone
(measured inside the script; this favours scipy) and the whole Python process (interpreter
start, numpy/scipy import, solve, observables, CSV). Ratios use solve_ivp alone.

Usage: python3 benchmarks/compare.py [--repeat 3] [--duration 30] [--no-build] [--json out.json]
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import time

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, HERE)
import scipy_reference as ref  # noqa: E402

CLI = os.path.join(ROOT, "target", "release", "downhole")
PY = os.path.join(HERE, "scipy_reference.py")
ROW_DT = 1e-3  # row spacing of every CSV


def run_cli(out, duration, dt=1e-4, extra=()):
    every = int(round(ROW_DT / dt))
    cmd = [CLI, "run", "--duration", str(duration), "--every", str(every), "--out", out,
           "--summary", "--set", f"dt={dt:g}", *extra]
    t0 = time.perf_counter()
    p = subprocess.run(cmd, capture_output=True, text=True)
    wall = time.perf_counter() - t0
    if p.returncode != 0:
        raise SystemExit(f"{' '.join(cmd)} failed ({p.returncode}): {p.stderr}")
    return wall, json.loads(p.stdout), cmd


def run_py(out, duration, method, rtol, atol_scale=1.0):
    cmd = [sys.executable, PY, "--duration", str(duration), "--method", method, "--rtol",
           f"{rtol:g}", "--atol-scale", f"{atol_scale:g}", "--every", "10", "--out", out, "--json"]
    t0 = time.perf_counter()
    p = subprocess.run(cmd, capture_output=True, text=True)
    wall = time.perf_counter() - t0
    if p.returncode != 0:
        raise SystemExit(f"{' '.join(cmd)} failed ({p.returncode}): {p.stderr}")
    return wall, json.loads(p.stdout), cmd


def errors(cols, truth, t_early=2.0):
    n = min(len(cols["t"]), len(truth["t"]))
    assert np.allclose(cols["t"][:n], truth["t"][:n], atol=1e-9)
    early = truth["t"][:n] <= t_early + 1e-12
    e = {}
    for k in ("x", "y", "phi_dot", "theta_dot"):
        d = np.abs(cols[k][:n] - truth[k][:n])
        e[k] = float(d.max())
        e[k + "_2s"] = float(d[early].max())
    return e


def cli_integrators():
    p = subprocess.run([CLI, "run", "--help"], capture_output=True, text=True)
    if "--integrator" not in p.stdout:
        return ()
    return ("adaptive", "bdf") if "bdf" in p.stdout else ("adaptive",)


def run_cli_no_rows(out, duration, dt=1e-4, extra=()):
    """Whole-process wall time of the same run with no CSV rows (summary only)."""
    cmd = [CLI, "run", "--duration", str(duration), "--every", "1000000000", "--out", out, "--summary", "--set", f"dt={dt:g}", *extra]
    t0 = time.perf_counter()
    p = subprocess.run(cmd, capture_output=True, text=True)
    wall = time.perf_counter() - t0
    if p.returncode != 0:
        raise SystemExit(f"{' '.join(cmd)} failed ({p.returncode}): {p.stderr}")
    return wall


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--duration", type=float, default=30.0)
    ap.add_argument("--no-build", action="store_true")
    ap.add_argument("--quick", action="store_true", help="only RK4 dt 1e-4, adaptive, LSODA 1e-6")
    ap.add_argument("--workdir", default="/tmp/downhole-bench")
    ap.add_argument("--json", help="write all results to this JSON file")
    a = ap.parse_args()
    os.makedirs(a.workdir, exist_ok=True)

    if not a.no_build:
        subprocess.run(["cargo", "build", "--release", "-q", "-p", "downhole-cli"], cwd=ROOT, check=True)
    load = os.getloadavg()
    print(f"uptime load average: {load[0]:.2f} {load[1]:.2f} {load[2]:.2f}; cores: {os.cpu_count()}")

    # Tight reference (not timed for the table).
    truth_csv = os.path.join(a.workdir, "truth_dop853_1e-12.csv")
    print("computing the tight reference (scipy DOP853, rtol 1e-12, atol 1e-5 x default) ...")
    run_py(truth_csv, a.duration, "DOP853", 1e-12, 1e-5)
    truth = ref.read_csv(truth_csv)

    cases = [("downhole rk4 dt=1e-4", "cli", dict(dt=1e-4))]
    if not a.quick:
        cases.append(("downhole rk4 dt=5e-4", "cli", dict(dt=5e-4)))
    integrators = cli_integrators()
    if "adaptive" in integrators:
        for r in ((1e-6,) if a.quick else (1e-6, 1e-8)):
            cases.append((f"downhole adaptive rtol={r:g}", "cli",
                          dict(dt=1e-4, extra=("--integrator", "adaptive", "--rtol", f"{r:g}"))))
    else:
        print("this downhole build has no --integrator option: RK4 only")
    if "bdf" in integrators:
        for r in ((1e-7,) if a.quick else (1e-6, 1e-7, 1e-8, 1e-9)):
            cases.append((f"downhole bdf rtol={r:g}", "cli",
                          dict(dt=1e-4, extra=("--integrator", "bdf", "--rtol", f"{r:g}"))))
    cases.append(("scipy LSODA rtol=1e-6", "py", dict(method="LSODA", rtol=1e-6)))
    if not a.quick:
        cases += [
            ("scipy LSODA rtol=1e-8", "py", dict(method="LSODA", rtol=1e-8, atol_scale=1e-2)),
            ("scipy LSODA rtol=1e-9", "py", dict(method="LSODA", rtol=1e-9, atol_scale=1e-3)),
            ("scipy RK45 rtol=1e-6", "py", dict(method="RK45", rtol=1e-6)),
            ("scipy DOP853 rtol=1e-6", "py", dict(method="DOP853", rtol=1e-6)),
            ("scipy BDF rtol=1e-8", "py", dict(method="BDF", rtol=1e-8, atol_scale=1e-2)),
        ]

    # Round-robin over the cases (repeat-major), so that a change in machine load hits every
    # method alike instead of biasing whichever block ran during it.
    runs = {name: {"walls": [], "solves": [], "norows": [], "integ": [], "summ": None, "cmd": None}
            for name, _, _ in cases}
    outs = {name: os.path.join(a.workdir, name.replace(" ", "_").replace("=", "") + ".csv")
            for name, _, _ in cases}
    for rep in range(a.repeat):
        for name, kind, kw in cases:
            rr = runs[name]
            if kind == "cli":
                w, rr["summ"], rr["cmd"] = run_cli(outs[name], a.duration, **kw)
                rr["norows"].append(run_cli_no_rows(os.path.join(a.workdir, "no_rows.csv"), a.duration, **kw))
                sps = rr["summ"].get("steps_per_second")
                if sps:
                    rr["integ"].append(rr["summ"]["steps"] / sps)
            else:
                w, rr["summ"], rr["cmd"] = run_py(outs[name], a.duration, **kw)
                rr["solves"].append(rr["summ"]["wall_time_s"])
            rr["walls"].append(w)
        print(f"  round {rep + 1}/{a.repeat} done, load average {os.getloadavg()[0]:.2f}")

    results = []
    for name, kind, kw in cases:
        rr = runs[name]
        walls, solves, summ, cmd = rr["walls"], rr["solves"], rr["summ"], rr["cmd"]
        cols = ref.read_csv(outs[name])
        r = {"name": name, "cmd": " ".join(os.path.relpath(c, ROOT) if c.startswith(ROOT) else c for c in cmd),
             "process_wall_s": statistics.median(walls), "process_walls": walls}
        if kind == "cli":
            r["time_s"] = r["process_wall_s"]
            r["steps_per_second"] = summ.get("steps_per_second")
            steps = summ.get("steps")
            r["rhs_evals"] = summ.get("rhs_evaluations") or (4 * steps if "rk4" in name and steps else None)
            r["steps"] = steps
            r["no_rows_s"] = statistics.median(rr["norows"])
            r["integration_s"] = statistics.median(rr["integ"]) if rr["integ"] else None
        else:
            r["time_s"] = statistics.median(solves)
            r["solve_walls"] = solves
            r["rhs_evals"] = summ["nfev"]
        r["errors"] = errors(cols, truth)
        r["metrics"] = ref.metrics(cols)
        results.append(r)
        extra_t = (f"; no rows {r['no_rows_s']:.4f} s, integration {r['integration_s']:.4f} s"
                   if kind == "cli" else f"; whole process {r['process_wall_s']:.3f} s")
        print(f"  {name:28s} {r['time_s']:.4f} s  (runs: {', '.join(f'{w:.4f}' for w in (solves or walls))}){extra_t}")

    base = next(r for r in results if r["name"] == "scipy LSODA rtol=1e-6")["time_s"]
    tm = ref.metrics(truth)
    print()
    end_load = os.getloadavg()
    print(f"scenario: default (alpha 90, 60 rpm, 100 kN), {a.duration:g} s simulated, rows every 1 ms; "
          f"median of {a.repeat} (round-robin); load average {load[0]:.2f} at start, {end_load[0]:.2f} at end")
    hdr = (f"{'method':28s} {'time s':>7s} {'proc s':>7s} {'rhs evals':>10s} {'LSODA/x':>8s} "
           f"{'steps/s':>9s} {'|dy|max':>8s} {'|dphid|':>8s} {'|dphid|2s':>9s} "
           f"{'contact':>7s} {'fan deg':>7s} {'roll':>6s} {'bitstk':>6s}")
    print(hdr)
    print("-" * len(hdr))
    for r in results:
        e, m = r["errors"], r["metrics"]
        sps = f"{r['steps_per_second'] / 1e6:.2f}M" if r.get("steps_per_second") else "-"
        ev = str(r["rhs_evals"]) if r["rhs_evals"] else "-"
        print(f"{r['name']:28s} {r['time_s']:7.3f} {r['process_wall_s']:7.3f} {ev:>10s} "
              f"{base / r['time_s']:8.2f} {sps:>9s} {e['y']:8.1e} {e['phi_dot']:8.1e} {e['phi_dot_2s']:9.1e} "
              f"{m['contact_fraction']:7.3f} {m['fan_span_deg']:7.2f} {m['roll_fraction']:6.3f} "
              f"{m['bit_stick_fraction']:6.3f}")
    print(f"{'reference DOP853 1e-12':28s} {'':7s} {'':7s} {'':10s} {'':8s} {'':9s} {'':8s} {'':8s} {'':9s} "
          f"{tm['contact_fraction']:7.3f} {tm['fan_span_deg']:7.2f} {tm['roll_fraction']:6.3f} "
          f"{tm['bit_stick_fraction']:6.3f}")
    print("time s: CLI = whole process; scipy = solve_ivp alone. proc s: whole process for both.")
    print("errors: max over all rows vs the tight reference (y in m, phi_dot in rad/s).")
    if a.json:
        with open(a.json, "w") as f:
            json.dump({"load_average": load, "load_average_end": end_load, "repeat": a.repeat, "results": results,
                       "reference_metrics": tm}, f, indent=2)


if __name__ == "__main__":
    main()
