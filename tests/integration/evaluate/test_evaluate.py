#!/usr/bin/python3
"""scripts/evaluate end to end: the quick subset of one family writes RESULTS.md, plots and per-run
records, and every number it reports is the one in that run's metrics.json / timeseries.json.

usage: test_evaluate.py SOURCE_DIR BUILD_DIR [FAMILY]
"""

import glob
import json
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile

failures = []


def check(cond, what):
    print(("ok   " if cond else "FAIL ") + what, flush=True)
    if not cond:
        failures.append(what)


def main(source, build, family="thesis"):
    tmp = tempfile.mkdtemp(prefix="picket-evaluate-")
    try:
        out = os.path.join(tmp, "RESULTS.md")
        figs = os.path.join(tmp, "figures")
        runs = os.path.join(tmp, "runs")
        env = dict(os.environ, PICKET_BUILD_DIR=build)
        p = subprocess.run([os.path.join(source, "scripts", "evaluate"), "--quick", "--families", family,
                            "--policies", "thesis", "--runs", runs, "--out", out, "--figures", figs],
                           env=env, capture_output=True, text=True, timeout=900)
        print(p.stdout[-3000:], p.stderr[-3000:], sep="\n")
        check(p.returncode == 0, f"scripts/evaluate exits 0 (got {p.returncode})")
        check(re.search(r"\[\s*2/2\]", p.stdout) is not None, "progress lines count the runs (2/2)")
        check(os.path.isfile(out), "RESULTS.md written")
        text = open(out).read() if os.path.isfile(out) else ""
        records_file = os.path.join(figs, "results_runs.json")
        check(os.path.isfile(records_file), "per-run records written beside the plots")
        records = {f"{r['policy']}/{r['family']}/s{r['seed']}{'-kill' if r['kill'] else ''}": r
                   for r in (json.load(open(records_file)) if os.path.isfile(records_file) else [])}
        check(set(records) == {f"thesis/{family}/s1", f"thesis/{family}/s1-kill"},
              f"one plain and one kill run recorded ({sorted(records)})")
        for key, rec in records.items():
            m = json.load(open(os.path.join(runs, key, "metrics.json")))
            check(rec["collisions"] == m["collisions"]["total"], f"{key}: collisions {rec['collisions']} from metrics.json")
            cov = m["coverage"]
            # issue 10's monitor writes coverage.means.followed; the older one coverage.followed.mean
            followed = cov["means"]["followed"] if "means" in cov else cov["followed"]
            followed = followed["mean"] if isinstance(followed, dict) else followed
            check(math.isclose(rec["followed"], followed), f"{key}: followed {rec['followed']:.3f} from metrics.json")
            check(rec["frames"] == m["frames"] and rec["frames"] > 0, f"{key}: {rec['frames']} frames from metrics.json")
            check(m["sim_time_s"]["last_s"] > 0.9 * rec["duration_s"], f"{key}: the run covered its duration")
            for k, path in (("contact_s", ("collisions", "contact_s")), ("wedged_robots", ("stuck", "wedged_robots")),
                            ("all_followed", ("coverage", "all_followed"))):
                d = m
                for part in path:
                    d = d.get(part) if isinstance(d, dict) else None
                check((rec[k] is None) == (d is None), f"{key}: {k} is n/a exactly when metrics.json has no {'.'.join(path)}")
            row = (f"| thesis | {family} | 1{' (kill)' if rec['kill'] else ''} | {rec['collisions']} | "
                   f"{rec['followed']:.2f} |")
            check(row in text, f"{key}: its row in RESULTS.md shows the metrics.json values ({row})")
        kill = records.get(f"thesis/{family}/s1-kill", {})
        t = kill.get("takeover") or {}
        check(t.get("status") in ("taken over", "not taken over", "no robot was following at the kill time"),
              f"the kill run reports a takeover outcome ({t.get('status')})")
        if kill.get("killed"):
            victim = kill["killed"]["robot"]
            ts = json.load(open(os.path.join(runs, f"thesis/{family}/s1-kill", "timeseries.json")))
            last = max(ts["robots"][str(victim)]["follow"]["t_s"])
            others = max(max(r["follow"]["t_s"]) for rid, r in ts["robots"].items() if rid != str(victim))
            check(last < others - 5.0, f"the killed robot {victim} stopped claiming ({last:.1f} s) before the others "
                                       f"({others:.1f} s)")
        check("median over seeds" in text and "| family | thesis |" in text, "per-family tables in RESULTS.md")
        check("n/a" not in text or "does not write" in text or "gave no such number" in text, "every n/a is explained")
        pngs = glob.glob(os.path.join(figs, "results_*.png"))
        check(len(pngs) >= 3, f"plots written ({len(pngs)})")
        for png in pngs:
            check(os.path.basename(png) in text, f"{os.path.basename(png)} linked from RESULTS.md")
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    print(f"{len(failures)} failure(s)")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(*sys.argv[1:]))
