#!/usr/bin/env python3
"""30 % loss on every robot link (both ways, whole datagrams) against the same scenario without loss, each
a fleet in network namespaces run for PICKET_LOSS_SIM_S (default 60) s of sim time with its monitor's
report: no collision the lossless run did not have, and coverage `followed` at least 80 % of the
lossless run's. Exit 77 where the kernel refuses a namespace (naming what it refused)."""

import json
import os
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "integration", "fleet"))
sys.path.insert(0, HERE)
from cli_harness import Cli  # noqa: E402
from test_fault_cli import namespaces_refused  # noqa: E402
from picket_fleet.runs import proc_state  # noqa: E402

SCENARIO = os.environ.get("PICKET_LOSS_SCENARIO", "thesis")
SIM_S = float(os.environ.get("PICKET_LOSS_SIM_S", "60"))
LOSS_PCT = 30
FOLLOWED_SHARE = 0.8


def one_run(cli, loss):
    """metrics.json of one fleet run to its --duration, with `loss` % on every robot link from the start"""
    rc, out = cli("up", "--netns", "--scenario", SCENARIO, "--duration", SIM_S, "--no-video", timeout=240)
    if rc != 0:
        raise RuntimeError(f"up failed: {out}")
    run = cli.current()
    if loss:
        rc, out = cli("fault", "loss", LOSS_PCT, "--all", "--direction", "both")
        if rc != 0:
            raise RuntimeError(f"fault loss failed: {out}")
    sim = next(p for p in cli.procs()["processes"] if p["kind"] == "sim")
    deadline = time.time() + SIM_S * 3 + 60
    while proc_state(sim["pid"], sim["binary"]) != "dead" and time.time() < deadline:
        time.sleep(1)
    rc, out = cli("down", timeout=240)
    if rc != 0:
        raise RuntimeError(f"down failed: {out}")
    with open(os.path.join(run, "metrics.json")) as f:
        m = json.load(f)
    if m.get("partial"):
        raise RuntimeError(f"the monitor's report of {run} is partial")
    return m


def summary(m):
    col = m["collisions"]
    return {"followed": m["coverage"]["means"]["followed"], "collisions": col["total"],
            "kinds": {k: col[k] for k in ("robot_wall", "robot_obstacle", "robot_robot", "robot_intruder", "other")},
            "sim_s": m["sim_time_s"]["last_s"], "frames": m["frames"]}


def main():
    why = namespaces_refused()
    if why:
        print(f"SKIP: {why}")
        return 77
    cli = Cli("losscov")
    try:
        clean = summary(one_run(cli, 0))
        lossy = summary(one_run(cli, LOSS_PCT))
    finally:
        cli.cleanup()
    print(f"lossless: {clean}")
    print(f"{LOSS_PCT} % loss: {lossy}")
    ok = True
    if lossy["collisions"] > clean["collisions"]:
        print(f"FAIL: {lossy['collisions']} collisions under loss against {clean['collisions']} without")
        ok = False
    need = FOLLOWED_SHARE * clean["followed"]
    if lossy["followed"] < need:
        print(f"FAIL: followed {lossy['followed']:.3f} under loss < {FOLLOWED_SHARE:g} x {clean['followed']:.3f}")
        ok = False
    print(f"followed {lossy['followed']:.3f} under {LOSS_PCT} % loss, {clean['followed']:.3f} without "
          f"({lossy['followed'] / clean['followed']:.2f} of it; at least {FOLLOWED_SHARE:g}); collisions "
          f"{lossy['collisions']} / {clean['collisions']}")
    print("PASS" if ok else "FAIL")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
