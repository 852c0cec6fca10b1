#!/usr/bin/python3
"""Times `afsmc simulate` against bench/scipy_baseline.py on the same machine, in one run, and prints ratios.

  /usr/bin/python3 bench/compare_scipy.py [--afsmc build/bin/afsmc] [--config F] [--runs 64] [--repeat 5]

Both sides are timed as a user runs them, process start-up included (for Python: the interpreter and the
numpy/scipy imports): one simulated constant scenario, then a Monte Carlo campaign of --runs runs on all
cores (afsmc's threads, the baseline's processes). CPU time (user + system of the child processes, from
getrusage) is the figure to compare on a loaded machine; wall time is printed beside it. First checks that
the two agree in q to 1e-6 on the single run; a disagreement ends the comparison with exit code 1.
"""
import argparse
import os
import resource
import statistics
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
BASELINE = os.path.join(HERE, "scipy_baseline.py")
PYTHON = "/usr/bin/python3"  # Debian's, where python3-scipy lives (not a pyenv shim on PATH)


def timed(cmd):
    """(wall, cpu) seconds of one run of cmd; its output is discarded, a failure ends the comparison."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.perf_counter()
    done = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    wall = time.perf_counter() - start
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    if done.returncode != 0:
        sys.exit(f"compare_scipy: {' '.join(cmd)} failed ({done.returncode}): {done.stderr.strip()}")
    return wall, (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)


def median_of(cmd, repeat):
    runs = [timed(cmd) for _ in range(repeat)]
    return statistics.median(w for w, _ in runs), statistics.median(c for _, c in runs)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--afsmc", default=os.path.join(HERE, "..", "build", "bin", "afsmc"))
    ap.add_argument("--config", default="")
    ap.add_argument("--runs", type=int, default=64, help="Monte Carlo runs on each side")
    ap.add_argument("--repeat", type=int, default=5, help="repetitions of the afsmc timings (median)")
    a = ap.parse_args()
    cfg = ["--config", a.config] if a.config else []
    jobs = str(os.cpu_count() or 1)

    check = subprocess.run([PYTHON, BASELINE, "--check", a.afsmc] + cfg, capture_output=True, text=True)
    print(check.stdout.strip().splitlines()[-1] if check.stdout.strip() else check.stderr.strip())
    if check.returncode != 0:
        return 1

    ours_one = median_of([a.afsmc, "simulate", "--scenario", "constant"] + cfg, a.repeat)
    peer_one = timed([PYTHON, BASELINE, "--scenario", "constant"] + cfg)
    ours_mc = median_of([a.afsmc, "simulate", "--scenario", "constant", "--monte-carlo", str(a.runs)] + cfg, a.repeat)
    peer_mc = timed([PYTHON, BASELINE, "--monte-carlo", str(a.runs), "--jobs", jobs] + cfg)

    print(f"machine: {os.cpu_count()} cores, load average {os.getloadavg()[0]:.2f}; afsmc medians of {a.repeat}")
    print(f"{'':34} {'afsmc wall':>11} {'scipy wall':>11} {'ratio':>7} {'afsmc CPU':>11} {'scipy CPU':>11} {'ratio':>7}")
    for name, ours, peer, n in (("one constant run (start-up incl.)", ours_one, peer_one, 1),
                                (f"Monte Carlo, {a.runs} runs", ours_mc, peer_mc, a.runs)):
        print(f"{name:34} {ours[0]:10.3f}s {peer[0]:10.3f}s {peer[0] / ours[0]:6.0f}x "
              f"{ours[1]:10.3f}s {peer[1]:10.3f}s {peer[1] / ours[1]:6.0f}x")
    print(f"per simulated run in the campaign: afsmc {1e3 * ours_mc[1] / a.runs:.2f} ms CPU, "
          f"scipy {1e3 * peer_mc[1] / a.runs:.0f} ms CPU: {peer_mc[1] / ours_mc[1]:.0f}x")
    return 0


if __name__ == "__main__":
    sys.exit(main())
