#!/usr/bin/python3
"""rostest (slurm.test): make bench-task's cluster backend through a real Slurm. A private
single-node cluster (scripts/slurm_local.sh: munged, slurmctld, slurmd on localhost) runs
4 shards of a trial each as a job array (two run at once on 2 cores, two wait their turn);
each shard is a full cell on its own ROS master. The merged summary holds all 4 trials from 4
shards, and a shard that fails is reported."""
import csv
import json
import os
import subprocess
import tempfile
import unittest

import rosunit

ROOT = os.path.dirname(os.path.dirname(os.path.realpath(__file__)))
BENCH = os.path.join(ROOT, "scripts", "bench_task.py")
SLURM = os.path.join(ROOT, "scripts", "slurm_local.sh")


class SlurmBackend(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.dir = tempfile.mkdtemp(prefix="vpp_slurm_")
        cls.conf = subprocess.check_output([SLURM, "start", os.path.join(cls.dir, "cluster")], text=True).strip()
        cls.env = dict(os.environ, SLURM_CONF=cls.conf)

    @classmethod
    def tearDownClass(cls):
        subprocess.call([SLURM, "stop", os.path.join(cls.dir, "cluster")])

    def bench(self, out, *extra):
        return subprocess.run(["/usr/bin/python3", BENCH, "--backend", "slurm", "--seed", "11", "--out", out]
                              + list(extra), env=self.env, capture_output=True, text=True, timeout=1200)

    def test_four_shards_of_a_trial_each_merge_into_one_summary(self):
        out = os.path.join(self.dir, "run")
        r = self.bench(out, "--trials", "4", "--shards", "4")
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
        summary = json.load(open(os.path.join(out, "summary.json")))
        self.assertEqual(summary["backend"], "slurm")
        self.assertEqual(summary["shards"], 4)
        self.assertEqual(summary["trials"], 4)
        rows = list(csv.DictReader(open(os.path.join(out, "trials.csv"))))
        self.assertEqual(sorted(int(r["trial"]) for r in rows), list(range(4)))
        for k in range(4):
            log = open(os.path.join(out, "shard%d.slurm.log" % k)).read()
            self.assertIn("shard %d of 4: 1 trials" % k, log)
        # Every trial judged (placed or not) by the ground truth, none a false success.
        self.assertEqual(summary["false_successes"], 0)
        self.assertGreaterEqual(summary["successes"], 3, summary["failures"])
        low, high = summary["success_ci95"]
        self.assertLessEqual(low, summary["success_rate"])
        self.assertGreaterEqual(high, summary["success_rate"])

    def test_a_failed_shard_is_reported(self):
        out = os.path.join(self.dir, "broken")
        os.makedirs(out)
        # A shard's CSV path that cannot be written: that shard's cell fails, the rest run.
        os.makedirs(os.path.join(out, "cell1.csv"))
        r = self.bench(out, "--trials", "2", "--shards", "2")
        self.assertNotEqual(r.returncode, 0, r.stdout + r.stderr)
        self.assertIn("shard 1 ran 0 of its 1 trials", r.stderr)
        summary = json.load(open(os.path.join(out, "summary.json")))
        self.assertEqual(summary["trials"], 1)


if __name__ == "__main__":
    rosunit.unitrun("vision_pick_place", "slurm_backend", SlurmBackend)
