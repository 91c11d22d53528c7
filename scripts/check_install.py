#!/usr/bin/python3
"""make test's workspace checks, as JUnit cases under catkin_ws/build/test_results/workspace:

- lint: Debian's `catkin_lint -W1` on the workspace reports no problem;
- clean: what make test wrote into the checkout is ignored by git (no untracked file under
  catkin_ws/ or results/), so `git status` after a run shows only the developer's changes;
- install: from catkin_ws/install alone (install/setup.bash, not devel/), rospack finds the
  packages there and `roslaunch vision_pick_place bench_task.launch count:=1` (the full
  system of pick_place.launch plus the benchmark's judge) places a cube on its own master.

Usage: check_install.py [--skip-install]   (run after `catkin_make install`)
"""
import argparse
import csv
import os
import subprocess
import sys
import tempfile
import time
from xml.sax.saxutils import escape, quoteattr

ROOT = os.path.dirname(os.path.dirname(os.path.realpath(__file__)))
WS = os.path.join(ROOT, "catkin_ws")
PORT = 11591


def lint():
    p = subprocess.run(["catkin_lint", "-W1", os.path.join(WS, "src")], capture_output=True, text=True)
    out = p.stdout + p.stderr
    ok = p.returncode == 0 and "found 0 problems" in out
    return ok, "" if ok else out


def untracked_outputs():
    """Files under catkin_ws/ and results/ that git neither tracks nor ignores."""
    p = subprocess.run(["git", "-C", ROOT, "ls-files", "--others", "--exclude-standard", "--", "catkin_ws", "results"],
                       capture_output=True, text=True)
    if p.returncode != 0:
        return None
    return [line for line in p.stdout.splitlines() if line.strip()]


def install_env():
    """The environment of a shell that sourced install/setup.bash only."""
    setup = os.path.join(WS, "install", "setup.bash")
    if not os.path.exists(setup):
        return None, "no %s: run catkin_make install first" % setup
    clean = {k: v for k, v in os.environ.items() if not k.startswith(("ROS_", "CMAKE_PREFIX", "PYTHONPATH", "LD_LIBRARY", "PKG_CONFIG"))}
    clean["PATH"] = "/usr/bin:/bin"
    out = subprocess.run(["bash", "-c", "source %s && env -0" % setup], env=clean, capture_output=True, text=True)
    env = dict(kv.split("=", 1) for kv in out.stdout.split("\0") if "=" in kv)
    return env, ""


def install():
    env, why = install_env()
    if env is None:
        return False, why
    found = subprocess.run(["rospack", "find", "vision_pick_place"], env=env, capture_output=True, text=True)
    where = found.stdout.strip()
    if not where.startswith(os.path.join(WS, "install")):
        return False, "rospack finds vision_pick_place at %r, not in the install space (%s)" % (where, found.stderr)
    env.update(ROS_MASTER_URI="http://127.0.0.1:%d" % PORT, ROS_IP="127.0.0.1", ROS_HOME=tempfile.mkdtemp())
    out_csv = os.path.join(tempfile.mkdtemp(), "install_trial.csv")
    log_path = out_csv[:-4] + ".log"
    cmd = ["roslaunch", "-p", str(PORT), "vision_pick_place", "bench_task.launch", "out_csv:=" + out_csv,
           "seed:=7", "first:=0", "stride:=1", "count:=1"]
    t0 = time.time()
    with open(log_path, "w") as log:
        try:
            rc = subprocess.run(cmd, env=env, stdout=log, stderr=subprocess.STDOUT, timeout=900).returncode
        except subprocess.TimeoutExpired:
            rc = "timeout"
    tail = open(log_path).read()[-3000:]
    if not os.path.exists(out_csv):
        return False, "roslaunch from the install space (exit %s) wrote no trial; log tail:\n%s" % (rc, tail)
    rows = list(csv.DictReader(open(out_csv)))
    if len(rows) != 1 or rows[0]["success"] != "1":
        return False, "the trial from the install space did not place its cube: %s" % rows
    print("install: a cube placed from the install space (%.0f s wall, %s mm off)" % (time.time() - t0, rows[0]["place_err_mm"]))
    return True, ""


def write_junit(path, cases):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        f.write('<?xml version="1.0" encoding="UTF-8"?>\n<testsuite name="workspace" tests="%d">\n' % len(cases))
        for name, ok, text in cases:
            f.write('  <testcase classname="workspace" name=%s>' % quoteattr(name))
            if not ok:
                f.write("<failure message=%s>%s</failure>" % (quoteattr(name + " failed"), escape(text)))
            f.write("</testcase>\n")
        f.write("</testsuite>\n")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--skip-install", action="store_true")
    a = ap.parse_args()
    cases = []
    ok, text = lint()
    print("lint: catkin_lint -W1 %s" % ("clean" if ok else "reports problems:\n" + text))
    cases.append(("catkin_lint_W1_reports_no_problem", ok, text))
    left = untracked_outputs()
    if left is None:
        print("clean: not a git checkout, nothing to compare against")
    else:
        text = "" if not left else "untracked after make test (write them under an ignored folder): " + ", ".join(left)
        print("clean: " + (text or "make test left no untracked file under catkin_ws/ or results/"))
        cases.append(("make_test_leaves_no_untracked_file_in_the_checkout", not left, text))
    if not a.skip_install:
        ok, text = install()
        if not ok:
            print("install: " + text)
        cases.append(("a_cube_is_placed_from_the_install_space", ok, text))
    write_junit(os.path.join(WS, "build", "test_results", "workspace", "workspace.xml"), cases)
    return 0 if all(c[1] for c in cases) else 1


if __name__ == "__main__":
    sys.exit(main())
