"""What the benchmark scripts share: statistics (median, percentile, Wilson interval), the
PickPlace error codes by name, the cells' CSVs merged, and the summary written.

Each benchmark runs K cells (one ROS master each on loopback; bench_task.run_cells), each
writing <out>/cell<k>.csv; the merged rows go to one CSV and the summary to summary.json.
"""
import csv
import functools
import json
import math
import os
import statistics


def median(xs):
    return statistics.median(xs) if xs else None


def percentile(xs, q):
    """The nearest-rank q-quantile (0 <= q <= 1) of xs: the element at round(q (n - 1)) of
    the sorted values; None for no values."""
    if not xs:
        return None
    xs = sorted(xs)
    return xs[min(len(xs) - 1, int(round(q * (len(xs) - 1))))]


def wilson_interval(successes, n, z=1.959964):
    """Wilson score 95 % interval of a success rate (sound near 0 and 1, unlike p +- z se)."""
    if n == 0:
        return [0.0, 1.0]
    p = successes / n
    centre = (p + z * z / (2 * n)) / (1 + z * z / n)
    half = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / (1 + z * z / n)
    # The interval holds p, which rounding can leave just outside (4 of 4: an upper 1 - 1e-16).
    return [min(p, max(0.0, centre - half)), max(p, min(1.0, centre + half))]


@functools.lru_cache(maxsize=1)
def _error_code_names():
    """PickPlaceResult's constants by value, read once from the generated message."""
    from vpp_msgs.msg import PickPlaceResult
    return {v: k.lower() for k, v in vars(PickPlaceResult).items() if k.isupper() and isinstance(v, int)}


def error_code_name(code):
    """The PickPlace result constant of an error_code column ('no_result': the benchmark got none)."""
    names = _error_code_names()
    c = int(code) if str(code).lstrip("-").isdigit() else -1
    return names.get(c, "no_result" if c < 0 else "unknown_%d" % c)


def count_codes(rows, key="error_code"):
    """How many rows ended with each error code, by its name, the most common first."""
    counts = {}
    for r in rows:
        name = error_code_name(r.get(key, -1))
        counts[name] = counts.get(name, 0) + 1
    return dict(sorted(counts.items(), key=lambda kv: -kv[1]))


def merge_cells(out, cells, key, merged_name):
    """The rows of <out>/cell<k>.csv for k in `cells`, sorted by the integer column `key`,
    written to <out>/<merged_name> when there are any."""
    rows = []
    for k in cells:
        path = os.path.join(out, "cell%d.csv" % k)
        if os.path.isfile(path):
            with open(path) as f:
                rows += list(csv.DictReader(f))
    rows.sort(key=lambda r: int(r[key]))
    if rows:
        with open(os.path.join(out, merged_name), "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
            w.writeheader()
            w.writerows(rows)
    return rows


def write_summary(out, summary):
    with open(os.path.join(out, "summary.json"), "w") as f:
        json.dump(summary, f, indent=2)
