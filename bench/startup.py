#!/usr/bin/python3
"""What a process start of afsmc costs (paid by every CI step): `afsmc --help` timed over N runs, next to a
trivial process (/bin/true) on the same machine, so that the difference is afsmc's own (dynamic loading of
its libraries, static initialisation, the command-line set-up).

  /usr/bin/python3 bench/startup.py [--afsmc build/bin/afsmc] [--runs 20]
"""
import argparse
import os
import resource
import statistics
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))


def measure(cmd, runs):
    walls, cpus = [], []
    for _ in range(runs):
        before = resource.getrusage(resource.RUSAGE_CHILDREN)
        start = time.perf_counter()
        done = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        walls.append(time.perf_counter() - start)
        after = resource.getrusage(resource.RUSAGE_CHILDREN)
        cpus.append((after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime))
        if done.returncode != 0:
            sys.exit(f"startup: {' '.join(cmd)} failed ({done.returncode})")
    return statistics.median(walls), statistics.median(cpus), min(walls)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--afsmc", default=os.path.join(HERE, "..", "build", "bin", "afsmc"))
    ap.add_argument("--runs", type=int, default=20)
    a = ap.parse_args()
    print(f"machine: {os.cpu_count()} cores, load average {os.getloadavg()[0]:.2f}; {a.runs} runs each")
    print(f"{'':24} {'median wall':>12} {'min wall':>10} {'median CPU':>11}")
    for name, cmd in (("/bin/true", ["/bin/true"]), ("afsmc --help", [a.afsmc, "--help"])):
        wall, cpu, best = measure(cmd, a.runs)
        print(f"{name:24} {1e3 * wall:10.1f}ms {1e3 * best:8.1f}ms {1e3 * cpu:9.1f}ms")
    return 0


if __name__ == "__main__":
    sys.exit(main())
