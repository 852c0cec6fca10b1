#!/usr/bin/python3
"""A peer baseline: the closed loop of `afsmc simulate` written the way a Python user would write it.

Same plant (lagrangian model), fuzzy lambda tuner (eq. 4, Figure 2), sliding mode law (eq. 3, derived or
printed), sat/tanh/sign switching, zero-order hold at the sample time, scenario and Monte Carlo
perturbations, read from the same TOML study file (configs/default.toml, overlaid by --config). The plant is
integrated by scipy.integrate.solve_ivp once per sample interval (the torque jumps at each sample).

  python3 bench/scipy_baseline.py [--config F] [--scenario constant] [--csv out.csv]
  python3 bench/scipy_baseline.py --check build/bin/afsmc   # agreement with `afsmc simulate` in q (1e-6)
  python3 bench/scipy_baseline.py --monte-carlo 64 [--jobs N]

Only what the comparison needs is implemented; anything else in the study (the printed model, the CTC
controller, trajectories other than constant, disturbances other than none/noise, torque limits) is
refused with exit code 2 rather than simulated differently. The Monte Carlo campaign draws its
perturbations with numpy (same distributions as simulation/monte_carlo.cpp, not the same numbers): it is
there to be timed, not compared run by run.
"""
import argparse
import csv
import math
import multiprocessing
import os
import subprocess
import sys
import tempfile
import time
import tomllib

import numpy as np
from scipy.integrate import solve_ivp

HERE = os.path.dirname(os.path.abspath(__file__))
DEFAULT_TOML = os.path.join(HERE, "..", "configs", "default.toml")
SETS = {"S": 0, "MS": 1, "M": 2, "ML": 3, "L": 4}
CENTRES = np.array([-1.0, -0.5, 0.0, 0.5, 1.0])


def refuse(what):
    print(f"scipy_baseline: not implemented here: {what}", file=sys.stderr)
    sys.exit(2)


def merge(base, over):
    """Keys of `over` replace those of `base`, tables recursively (how afsmc fills omitted keys)."""
    out = dict(base)
    for k, v in over.items():
        out[k] = merge(base[k], v) if isinstance(v, dict) and isinstance(base.get(k), dict) else v
    return out


def load_study(path):
    with open(DEFAULT_TOML, "rb") as f:
        study = tomllib.load(f)
    if path:
        with open(path, "rb") as f:
            user = tomllib.load(f)
        if "scenarios" in user:  # a file with [[scenarios]] replaces the list; entries start from "constant"
            constant = study["scenarios"][0]
            user["scenarios"] = [merge(constant, s) for s in user["scenarios"]]
        study = merge(study, user)
    return study


class Loop:
    """The closed loop of one scenario; `plant` parameters may differ from the controller's nominal ones."""

    def __init__(self, study, scenario, plant=None, q0=None, noise=None):
        p = plant or study["plant"]
        c = study["controller"]
        n = c["nominal"]
        if p["variant"] != "lagrangian" or n["variant"] != "lagrangian":
            refuse("plant or nominal variant other than lagrangian")
        if c["kind"] not in ("afsmc", "smc"):
            refuse(f"controller.kind = {c['kind']}")
        if any(math.isfinite(x) for x in study["plant"]["torque_limit"]):
            refuse("finite plant.torque_limit")
        if scenario["trajectory"]["kind"] != "constant":
            refuse(f"trajectory kind {scenario['trajectory']['kind']}")
        if scenario["disturbance"]["kind"] != "none" and noise is None:
            refuse(f"disturbance kind {scenario['disturbance']['kind']}")
        self.p, self.n, self.c = p, n, c
        self.target = np.array(scenario["trajectory"]["target"], dtype=float)
        self.q0 = np.array(q0 if q0 is not None else scenario["q0"], dtype=float)
        self.qd0 = np.array(scenario["qd0"], dtype=float)
        self.duration = float(scenario["duration"])
        self.ts = float(study["integrator"]["sample_time"])
        sw = c["switching"]
        self.sw_kind, self.K, self.phi = sw["kind"], np.array(sw["K"], float), np.array(sw["phi"], float)
        fz = c["fuzzy"]
        self.fuzzy = fz
        self.rule_out = np.array([[fz["output"][SETS[r]] for r in row] for row in fz["rules"]], dtype=float)
        self.noise = noise  # (amplitudes, omegas, phases), each 3 x components, or None

    # The lagrangian model (model/lagrangian_model.hpp) with viscous + smoothed Coulomb friction.
    @staticmethod
    def mass(p, q):
        r = q[2] + p["c3"]
        return np.diag([p["Iz"] + p["m3"] * r * r, p["m2"] + p["m3"], p["m3"]])

    @staticmethod
    def bias(p, q, qd):
        """h + F + G: velocity terms C(q, q̇)q̇, friction, gravity."""
        r = q[2] + p["c3"]
        m3 = p["m3"]
        h = np.array([m3 * r * qd[2] * qd[0] + m3 * r * qd[0] * qd[2], 0.0, -m3 * r * qd[0] * qd[0]])
        F = np.array(p["viscous"]) * qd + np.array(p["coulomb"]) * np.tanh(qd / p["coulomb_smoothing"])
        G = np.array([0.0, (p["m2"] + p["m3"]) * p["g"], 0.0])
        return h + F + G

    def memberships(self, x):
        x = np.clip(x, -1.0, 1.0)
        if self.fuzzy["membership"] == "triangular":
            return np.maximum(1.0 - np.abs(x - CENTRES) / 0.5, 0.0)
        w = self.fuzzy["gaussian_width"]
        return np.exp(-((x - CENTRES) ** 2) / (2.0 * w * w))

    def lam(self, e, ed):
        if self.c["kind"] == "smc":
            return np.array(self.c["lambda"], float)
        out = np.empty(3)
        for i in range(3):
            me = self.memberships(e[i] / self.fuzzy["e_universe"][i])
            md = self.memberships(ed[i] / self.fuzzy["ed_universe"][i])
            w = np.outer(me, md)
            out[i] = (w * self.rule_out).sum() / w.sum()  # eq. (4)
        return out

    def switching(self, s):
        if self.sw_kind == "sat":
            return self.K * np.clip(s / self.phi, -1.0, 1.0)
        if self.sw_kind == "tanh":
            return self.K * np.tanh(s / self.phi)
        return self.K * np.sign(s)

    def control(self, q, qd):
        e, ed = self.target - q, -qd  # constant target: q̇d = q̈d = 0
        lam = self.lam(e, ed)
        s = ed + lam * e
        offset = lam * ed if self.c["law"] == "derived" else -lam * ed
        return self.mass(self.n, q) @ offset + self.bias(self.n, q, qd) + self.switching(s)  # eq. (3)

    def disturbance(self, t):
        if self.noise is None:
            return np.zeros(3)
        a, w, ph = self.noise
        return (a * np.sin(w * t + ph)).sum(axis=1)

    def rhs(self, t, y, tau):
        q, qd = y[:3], y[3:]
        qdd = np.linalg.solve(self.mass(self.p, q), tau - self.disturbance(t) - self.bias(self.p, q, qd))  # eq. (1)
        return np.concatenate([qd, qdd])

    def simulate(self, rtol=1e-10, atol=1e-12):
        """Samples t_k = k Ts: the controller on the measured state, its torque held over the interval."""
        n = max(1, math.ceil(self.duration / self.ts - 1e-9))
        y = np.concatenate([self.q0, self.qd0])
        times, states = [0.0], [y.copy()]
        for k in range(n):
            t0 = k * self.ts
            t1 = self.duration if k + 1 == n else (k + 1) * self.ts
            tau = self.control(y[:3], y[3:])
            sol = solve_ivp(self.rhs, (t0, t1), y, method="DOP853", rtol=rtol, atol=atol, args=(tau,))
            if not sol.success:
                raise RuntimeError(f"solve_ivp failed at t = {t0}: {sol.message}")
            y = sol.y[:, -1]
            times.append(t1)
            states.append(y.copy())
        return np.array(times), np.array(states)


def scenario_of(study, name):
    for s in study["scenarios"]:
        if s["name"] == name:
            return s
    print(f"scipy_baseline: no scenario named {name}", file=sys.stderr)
    sys.exit(2)


def monte_carlo_loop(study, i):
    """Run i of the campaign: q0 spread, plant masses and inertia x (1 ± deviation), a noise disturbance."""
    mc = study["monte_carlo"]
    sc = scenario_of(study, mc["scenario"])
    rng = np.random.default_rng([mc["seed"], i])
    q0 = np.array(sc["q0"]) + rng.uniform(-1, 1, 3) * np.array(mc["q0_spread"])
    plant = dict(study["plant"])
    for k in ("m1", "m2", "m3", "Iz"):
        plant[k] = plant[k] * (1.0 + rng.uniform(-1, 1) * mc["parameter_deviation"])
    noise = None
    if mc["random_disturbance"]:
        d = sc["disturbance"]
        comp = d["components"]
        a = rng.uniform(0, 1, (3, comp))
        a *= (np.abs(np.array(d["amplitude"])) / a.sum(axis=1))[:, None]
        noise = (a, 2 * math.pi * rng.uniform(0, d["bandwidth"], (3, comp)), rng.uniform(0, 2 * math.pi, (3, comp)))
    return Loop(study, sc, plant=plant, q0=q0, noise=noise)


def mc_run(args):
    study, i = args
    _, y = monte_carlo_loop(study, i).simulate()
    return y[-1, :3]


def check(afsmc, config, scenario, times, states, tol):
    """Runs `afsmc simulate` on the same study and compares q at every sample."""
    with tempfile.TemporaryDirectory() as d:
        out = os.path.join(d, "run.csv")
        cmd = [afsmc, "simulate", "--scenario", scenario, "--csv", out] + (["--config", config] if config else [])
        subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
        with open(out) as f:
            rows = list(csv.DictReader(f))
    if len(rows) != len(times):
        print(f"check: FAIL: afsmc gave {len(rows)} samples, scipy {len(times)}")
        return False
    worst, at = 0.0, 0.0
    for row, t, y in zip(rows, times, states):
        for j in range(3):
            d = abs(float(row[f"q{j + 1}"]) - y[j])
            if d > worst:
                worst, at = d, t
    ok = worst <= tol
    print(f"check: {'PASS' if ok else 'FAIL'}: max |q_afsmc - q_scipy| = {worst:.3g} at t = {at:g} s "
          f"over {len(rows)} samples (tolerance {tol:g})")
    return ok


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--config", default="", help="study TOML (default: configs/default.toml)")
    ap.add_argument("--scenario", default="constant")
    ap.add_argument("--csv", default="", help="write t, q1..q3, qd1..qd3 here")
    ap.add_argument("--check", metavar="AFSMC", default="", help="compare q with `AFSMC simulate` (exit 1 if off)")
    ap.add_argument("--tolerance", type=float, default=1e-6)
    ap.add_argument("--monte-carlo", type=int, default=0, metavar="N", help="run N perturbed runs instead")
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1, help="processes for --monte-carlo")
    a = ap.parse_args()
    study = load_study(a.config)

    if a.monte_carlo > 0:
        start = time.perf_counter()
        with multiprocessing.Pool(a.jobs) as pool:
            ends = pool.map(mc_run, [(study, i) for i in range(a.monte_carlo)])
        wall = time.perf_counter() - start
        mean_err = np.mean([np.abs(np.array(scenario_of(study, study["monte_carlo"]["scenario"])["trajectory"]
                                            ["target"]) - e).max() for e in ends])
        print(f"monte-carlo: {a.monte_carlo} runs in {wall:.3f} s wall on {a.jobs} processes; "
              f"mean final max|e| = {mean_err:.3g}")
        return 0

    loop = Loop(study, scenario_of(study, a.scenario))
    start = time.process_time()
    times, states = loop.simulate()
    cpu = time.process_time() - start
    print(f"simulate: {a.scenario}: {len(times)} samples, {cpu:.3f} s CPU, final q = {states[-1, :3]}")
    if a.csv:
        with open(a.csv, "w", newline="") as f:
            w = csv.writer(f)
            w.writerow(["t", "q1", "q2", "q3", "qd1", "qd2", "qd3"])
            for t, y in zip(times, states):
                w.writerow([repr(t)] + [repr(v) for v in y])
    if a.check:
        return 0 if check(a.check, a.config, a.scenario, times, states, a.tolerance) else 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
