"""picket nemesis: seeded random faults on a fleet in network namespaces; after each one, heal, wait
until the fleet answers again, and check the invariants on the truth record; a log (nemesis.jsonl) and a
verdict table (nemesis.md) in the run folder"""

import json
import os
import random
import signal
import sys
import time
import types

from . import faults, fleet, invariants
from .health import record_covering, wait_healthy
from .runs import LIVE, UserError, current_run, live_records, load_procs, log_event, newest, state_of

# the fault list: name -> weight (sim restarts are rarer: each restarts the world)
FAULTS = {"loss": 3, "partition": 3, "partition_oneway": 2, "bandwidth": 1, "robot_kill": 2, "robot_pause": 2,
          "sim_pause": 1, "sim_restart": 1}


def pick(rng, names, weights):
    return rng.choices(names, weights=weights, k=1)[0]


def faults_log(run):
    with open(os.path.join(run, "faults.jsonl")) as f:
        return [json.loads(ln) for ln in f if ln.strip()]


def one_fault(run, procs, rng, n, out):
    """injects one seeded fault, holds it, heals it; returns the row for the verdict table"""
    meta = procs["meta"]
    robots = fleet.live_robot_ids(procs)
    kind = pick(rng, list(FAULTS), list(FAULTS.values()))
    hold_s = rng.uniform(2.0, 4.0)
    one = [rng.choice(robots)]
    targets = one
    checks = []
    if kind == "loss":
        everyone = rng.random() < 0.3
        targets = robots if everyone else one
        pc = rng.choice([10, 20, 30, 50])
        d = rng.choice(["in", "out", "both"])
        faults.loss(run, procs, targets, pc, d)
        label = f"loss {pc} % {d}"
    elif kind in ("partition", "partition_oneway"):
        k = min(len(robots), rng.choice([1, 1, 2]))
        targets = sorted(rng.sample(robots, k))
        d = None if kind == "partition" else rng.choice(["in", "out"])
        faults.partition(run, procs, targets, d)
        label = f"partition {d or 'both ways'}"
    elif kind == "bandwidth":
        rate = rng.choice(["1mbit", "4mbit"])
        faults.bandwidth(run, procs, one, rate, "both")
        label = f"bandwidth {rate}"
    elif kind == "robot_kill":
        faults.process_fault(run, procs, "robot", "kill", one[0])
        label = "robot kill -9, restarted with the same id"
    elif kind == "robot_pause":
        faults.process_fault(run, procs, "robot", "pause", one[0])
        label = "robot SIGSTOP / SIGCONT"
    elif kind == "sim_pause":
        targets = ["sim"]
        faults.process_fault(run, procs, "sim", "pause")
        label = "sim SIGSTOP / SIGCONT"
    else:
        targets = ["sim"]
        label = "sim restart (the world restarts)"
    inject = log_event(run, {"fault": "nemesis", "action": "inject", "n": n, "kind": kind, "targets": targets})
    print(f"nemesis {n}: {label} on {targets} for {hold_s:.1f} s", file=out, flush=True)
    if kind != "sim_restart":
        time.sleep(hold_s)
    heal = log_event(run, {"fault": "nemesis", "action": "heal", "n": n, "kind": kind, "targets": targets})
    why = None
    if kind in ("loss", "partition", "partition_oneway", "bandwidth"):
        faults.heal_network(run, procs)
    elif kind == "robot_kill":
        _, why = fleet.restart_robot(run, procs, one[0])
    elif kind == "robot_pause":
        faults.process_fault(run, procs, "robot", "resume", one[0])
    elif kind == "sim_pause":
        faults.process_fault(run, procs, "sim", "resume")
    else:
        _, _, why = fleet.restart_sim(run, procs, f"nemesis fault {n}")
    restart = next((e for e in reversed(faults_log(run)) if e["fault"] == "sim_restart"), None)
    # settle: every robot answers again (or say why not)
    sim = newest(procs, "sim")
    live = [r for r in live_records(procs) if r["kind"] in ("robot", "sim")]
    settle = why or wait_healthy(run, sim, live, fleet.live_robot_ids(procs), 20.0)
    # the checks need their whole window recorded: 2 s after the heal (5 s after a robot's restart; after a
    # new sim's start), as the recorder wrote it, however far it trails the sim
    since = restart if kind == "sim_restart" and restart is not None else heal
    need_s = (5.0 if kind == "robot_kill" else invariants.ANSWER_WITHIN_S) + 0.5
    record = record_covering(run, since, need_s)
    wd = meta.get("watchdog_s") or 0.5
    # no brain (killed, paused), no link (partitioned both ways or one way: 'out', the sim's watchdog stops
    # the body; 'in', the robot hears no frames and stops itself): no drive beyond speed x watchdog
    if kind in ("partition", "partition_oneway", "robot_kill", "robot_pause"):
        for rid in targets:
            checks.append(invariants.check_no_drive(record, inject, heal, rid, wd))
    if kind in ("partition", "partition_oneway"):
        for rid in targets:
            checks.append(invariants.check_cut(record, inject, heal, rid))
            checks.append(invariants.check_answers_after(record, heal, rid))
    if kind == "robot_kill" and meta.get("policy") == "picket":
        v = invariants.check_followed_again(record, inject["truth_offset"], one[0])
        if v["ok"] is False and v.get("bound_s") and invariants.covered_s(record, inject) < v["bound_s"] + 0.5:
            # not claimed again yet, and the record does not reach the bound (25 s when searched for):
            # wait until it does, as the recorder writes it, before calling it a failure
            record = record_covering(run, inject, v["bound_s"] + 0.5, timeout_s=v["bound_s"] + 30.0)
            v = invariants.check_followed_again(record, inject["truth_offset"], one[0])
        checks.append(v)
    if kind == "sim_restart" and restart is not None:
        for rid in fleet.live_robot_ids(procs):
            checks.append(invariants.check_drives_after_restart(record, restart, rid))
    if kind in ("sim_pause", "robot_pause", "robot_kill", "loss", "bandwidth"):
        # a restarted robot is a new process (start-up and discovery): 5 s; everything else 2 s
        within = 5.0 if kind == "robot_kill" else invariants.ANSWER_WITHIN_S
        for rid in (targets if targets != ["sim"] else fleet.live_robot_ids(procs)):
            checks.append(invariants.check_answers_after(record, heal, rid, within_s=within))
    checks.append({"check": "fleet healthy after heal", "robot": "all", "ok": settle is None,
                   "detail": settle or "every robot answering"})
    first = invariants.window(record, inject)
    t = first[0]["t"] if first else None
    return {"n": n, "t": t, "fault": label, "targets": targets, "hold_s": round(hold_s, 2), "checks": checks}


def add_parser(sub):
    p = sub.add_parser("nemesis", help="seeded random faults on a fleet in namespaces, invariants, verdicts")
    p.add_argument("--seed", type=int, required=True)
    p.add_argument("--minutes", type=float, required=True)
    p.add_argument("--scenario", default="open_field")
    p.add_argument("--robots", type=int, default=3)
    p.add_argument("--policy", default=os.environ.get("PICKET_POLICY", "picket"))
    p.add_argument("--config")
    p.add_argument("--gap", type=float, default=2.0, help="seconds between a heal and the next fault")


def cmd_nemesis(args):
    from .commands import cmd_down, cmd_up

    if not (0 < args.minutes <= 600):
        raise UserError(f"--minutes {args.minutes}: expected (0, 600]")
    run = current_run(required=False)
    started = False
    if not (run and any(state_of(p) in LIVE for p in load_procs(run)["processes"])):
        up = types.SimpleNamespace(scenario=args.scenario, robots=args.robots, clock="realtime", rtf=None,
                                   netns=True, policy=args.policy, config=args.config, duration=0.0,
                                   no_video=True)
        cmd_up(up)
        started = True
        run = current_run()
    procs = load_procs(run)
    if not procs["meta"].get("net"):
        raise UserError("the running fleet is not in network namespaces; 'picket down', then nemesis starts one")
    rng = random.Random(args.seed)
    rows = []
    end = time.time() + args.minutes * 60
    n = 0
    interrupted = False
    try:
        while time.time() < end:
            n += 1
            rows.append(one_fault(run, procs, rng, n, sys.stdout))
            with open(os.path.join(run, "nemesis.jsonl"), "a") as f:
                f.write(json.dumps(rows[-1]) + "\n")
            bad = [c for c in rows[-1]["checks"] if c["ok"] is False]
            print(f"nemesis {n}: " + ("ok" if not bad else "FAIL " + "; ".join(f"{c['check']} robot {c['robot']}: "
                                                                            f"{c['detail']}" for c in bad)),
                  flush=True)
            time.sleep(args.gap)
    except KeyboardInterrupt:
        interrupted = True
    finally:
        try:
            faults.heal_network(run, procs)
        except UserError:
            pass
    checks = [c for r in rows for c in r["checks"]]
    failed = sum(1 for c in checks if c["ok"] is False)
    passed = sum(1 for c in checks if c["ok"])
    table = invariants.verdict_table(rows)
    with open(os.path.join(run, "nemesis.md"), "w") as f:
        f.write(f"# Nemesis: seed {args.seed}, {args.minutes:g} min, {n} faults\n\n"
                f"{passed} checks passed, {failed} failed, {len(checks) - passed - failed} not applicable.\n\n"
                f"{invariants.bounds_text(rows)}\n{table}")
    print(f"nemesis: seed {args.seed}: {n} faults, {passed} checks passed, {failed} failed; "
          f"{os.path.join(run, 'nemesis.md')}")
    print(f"nemesis: {invariants.bounds_text(rows).strip()}")
    if started:
        cmd_down(types.SimpleNamespace(force=False))
    return 1 if failed or interrupted else 0
