#!/usr/bin/env python3
"""picket nemesis --seed 7 --minutes 5 on a fleet in namespaces: every invariant holds, a verdict table,
no namespace or process left. PICKET_NEMESIS_MINUTES shortens it (CI time only; the default is 5)."""

import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "integration", "fleet"))
sys.path.insert(0, HERE)
from cli_harness import Cli  # noqa: E402
from test_fault_cli import namespaces_refused  # noqa: E402


def main():
    why = namespaces_refused()
    if why:
        print(f"SKIP: {why}")
        return 77
    minutes = os.environ.get("PICKET_NEMESIS_MINUTES", "5")
    cli = Cli("nemesis")
    before = set(subprocess.run(["ip", "netns", "list"], capture_output=True, text=True).stdout.split())
    try:
        rc, out = cli("nemesis", "--seed", "7", "--minutes", minutes, "--scenario", "open_field", "--robots", "3",
                      timeout=float(minutes) * 60 + 240)
        runs = cli.run_folders()
        table = open(os.path.join(runs[-1], "nemesis.md")).read() if runs else ""
        print(table)
        ok = rc == 0 and "| PASS |" in table and "**FAIL**" not in table
    finally:
        cli.cleanup()
    after = set(subprocess.run(["ip", "netns", "list"], capture_output=True, text=True).stdout.split())
    left = sorted(n for n in after - before if n.startswith("pk"))
    if left:
        print(f"FAIL: namespaces left: {left}")
        return 1
    print("PASS" if ok else "FAIL")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
