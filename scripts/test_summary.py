#!/usr/bin/python3
"""Sums catkin's test result XML (gtest and rostest) into one closing line.

Usage: test_summary.py RESULTS_DIR
Prints every failing test case, the slowest result files (seconds, from their XML), then
exactly one line 'N passed, N failed' and exits
non-zero on any failure or error, or when no test ran at all.
"""
import glob
import os
import sys
import xml.etree.ElementTree as ET


def main():
    root = sys.argv[1] if len(sys.argv) > 1 else "catkin_ws/build/test_results"
    passed = failed = skipped = 0
    seconds = {}
    files = sorted(glob.glob(os.path.join(root, "**", "*.xml"), recursive=True))
    for path in files:
        try:
            tree = ET.parse(path)
        except ET.ParseError as e:
            print("unreadable result file %s: %s" % (path, e))
            failed += 1
            continue
        seconds[os.path.relpath(path, root)] = sum(float(c.get("time") or 0) for c in tree.iter("testcase"))
        for case in tree.iter("testcase"):
            name = "%s.%s" % (case.get("classname", "?"), case.get("name", "?"))
            if case.find("failure") is not None or case.find("error") is not None:
                failed += 1
                print("FAILED %s (%s)" % (name, os.path.relpath(path, root)))
                for node in list(case.iter("failure")) + list(case.iter("error")):
                    text = (node.get("message") or "") + "\n" + (node.text or "")
                    for line in [l for l in text.splitlines() if l.strip()][:15]:
                        print("    " + line[:300])
            elif case.find("skipped") is not None or case.get("status") == "notrun":
                skipped += 1
                print("SKIPPED %s" % name)
            else:
                passed += 1
    # A rostest's rosunit-*.xml repeats the cases of its rostest-*.xml: timed once.
    seconds = {k: v for k, v in seconds.items() if not os.path.basename(k).startswith("rosunit-")}
    slowest = sorted(seconds.items(), key=lambda kv: -kv[1])[:8]
    if slowest:
        print("slowest: " + ", ".join("%s %.0f s" % (os.path.basename(k), v) for k, v in slowest) +
              " (all %.0f s)" % sum(seconds.values()))
    line = "%d passed, %d failed" % (passed, failed)
    if skipped:
        line += ", %d skipped" % skipped
    print(line)
    if passed + failed == 0:
        print("no test ran (no results under %s)" % root, file=sys.stderr)
        return 1
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
