#!/usr/bin/python3
"""make fuzz: builds the libFuzzer targets of test/fuzz with clang and runs each for a
bounded time, writing one JUnit result per target where make test's summary reads it.

Usage: run_fuzz.py [--seconds S] [--build DIR] [--results DIR] [--jobs K]
  --seconds  fuzzing time per target (default 30)
  --jobs     build jobs, and targets fuzzed at once (default 2)
  --build    build directory (default catkin_ws/build_fuzz); each target's corpus grows in
             DIR/corpus/<target> and is reused by the next run on this machine
  --results  where fuzz.xml goes (default catkin_ws/build/test_results/fuzz)
  --seed     libFuzzer's random seed (default 1: on a fresh corpus, as in CI, a run tries
             the same inputs in the same order, as far as its time takes it; 0 = a new seed
             each run, for exploring: make fuzz FUZZ_SEED=0 FUZZ_SECONDS=600)
Inputs that once failed live in test/fuzz/seeds/<target>/ and are run first every time.
A target fails on a crash, a sanitizer report, a broken invariant (the targets abort), a
timeout of one input (10 s) or when it ran no input; the crashing input is kept in
DIR/artifacts/ and named in the failure with the first lines of the report.
"""
import argparse
import concurrent.futures
import os
import re
import subprocess
import sys
import time
from xml.sax.saxutils import escape

ROOT = os.path.dirname(os.path.dirname(os.path.realpath(__file__)))
TARGETS = ["fuzz_perception", "fuzz_trajectory"]


def build(build_dir, jobs):
    cfg = ["cmake", "-S", os.path.join(ROOT, "test", "fuzz"), "-B", build_dir, "-DCMAKE_CXX_COMPILER=clang++"]
    for cmd in (cfg, ["make", "-C", build_dir, "-j%d" % jobs] + TARGETS):
        p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        if p.returncode != 0:
            return p.stdout[-3000:]
    return None


def run_target(name, build_dir, seconds, seed):
    corpus = os.path.join(build_dir, "corpus", name)
    artifacts = os.path.join(build_dir, "artifacts") + os.sep
    os.makedirs(corpus, exist_ok=True)
    os.makedirs(artifacts, exist_ok=True)
    # test/fuzz/seeds/<target>: the inputs that once failed, read first every run.
    seeds = os.path.join(ROOT, "test", "fuzz", "seeds", name)
    cmd = [os.path.join(build_dir, name), corpus] + ([seeds] if os.path.isdir(seeds) else []) + [
           "-max_total_time=%d" % seconds, "-seed=%d" % seed, "-timeout=10",
           "-rss_limit_mb=2048", "-print_final_stats=1", "-artifact_prefix=" + artifacts]
    start = time.time()
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    wall = time.time() - start
    out = p.stdout
    runs = re.search(r"stat::number_of_executed_units:\s*(\d+)", out)
    runs = int(runs.group(1)) if runs else 0
    rate = re.search(r"stat::average_exec_per_sec:\s*(\d+)", out)
    cov = re.findall(r"cov: (\d+)", out)
    stats = "%d inputs in %.0f s (%s/s), coverage %s edges, corpus %d inputs" % (
        runs, wall, rate.group(1) if rate else "?", cov[-1] if cov else "?", len(os.listdir(corpus)))
    failure = None
    if p.returncode != 0:
        crash = re.findall(r"Test unit written to (\S+)", out)
        report = [l for l in out.splitlines() if re.search(r"invariant|ERROR|SUMMARY|runtime error|==\d+==", l)]
        failure = "exit %d%s: %s" % (p.returncode, " input kept at " + crash[-1] if crash else "",
                                      " | ".join(report[:6]))
    elif runs == 0:
        failure = "ran no input"
    return stats, failure, wall, out


def write_junit(path, cases):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    failures = sum(1 for c in cases if c[2])
    with open(path, "w") as f:
        f.write('<?xml version="1.0" encoding="UTF-8"?>\n')
        f.write('<testsuite name="fuzz" tests="%d" failures="%d">\n' % (len(cases), failures))
        for name, wall, failure, stats in cases:
            f.write('  <testcase classname="fuzz" name="%s" time="%.1f">\n' % (name, wall))
            if failure:
                f.write('    <failure message="%s"/>\n' % escape(failure, {'"': "&quot;"}))
            f.write("    <system-out>%s</system-out>\n  </testcase>\n" % escape(stats))
        f.write("</testsuite>\n")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--seconds", type=int, default=30)
    ap.add_argument("--build", default=os.path.join(ROOT, "catkin_ws", "build_fuzz"))
    ap.add_argument("--results", default=os.path.join(ROOT, "catkin_ws", "build", "test_results", "fuzz"))
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--seed", type=int, default=1)
    a = ap.parse_args()
    if a.seconds < 1:
        print("run_fuzz: --seconds must be at least 1", file=sys.stderr)
        return 2
    xml = os.path.join(a.results, "fuzz.xml")
    error = build(a.build, a.jobs)
    if error:
        print(error)
        write_junit(xml, [(t, 0, "the fuzz targets did not build (clang++, see above)", "") for t in TARGETS])
        print("run_fuzz: build failed")
        return 1
    cases = []
    # One target a core: each libFuzzer run is a single process.
    with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, a.jobs)) as pool:
        runs = [pool.submit(run_target, t, a.build, a.seconds, a.seed) for t in TARGETS]
    for t, run in zip(TARGETS, runs):
        stats, failure, wall, out = run.result()
        print("run_fuzz: %s: %s%s" % (t, stats, "; FAILED: " + failure if failure else ""))
        if failure:
            print("\n".join(out.splitlines()[-30:]))
        cases.append((t, wall, failure, stats))
    write_junit(xml, cases)
    return 1 if any(c[2] for c in cases) else 0


if __name__ == "__main__":
    sys.exit(main())
