#!/usr/bin/env python3
"""picket: the fleet command line.

  picket up [--scenario S] [--robots N] [--clock realtime|lockstep] [--policy P] [--duration S]
  picket status | add [--id N] [--pose x,y,yaw] | kill ID [--signal KILL|TERM|STOP] | pause ID
  picket resume ID | logs ID | down | demo [--fast] | fault

Every process (sim, robots, monitor) runs on its own, with its own log, in a run folder
runs/<time>-<scenario>/; the folder's procs.json is how later commands find them, even after this
script itself was killed. Every DDS participant uses the project's loopback config.
"""

import argparse
import datetime
import json
import os
import shutil
import signal
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BUILD = os.environ.get("PICKET_BUILD_DIR", os.path.join(ROOT, "build"))
BIN = os.path.join(BUILD, "bin")
RUNS = os.environ.get("PICKET_RUNS_DIR", os.path.join(ROOT, "runs"))
DDS_CONFIG = os.path.join(ROOT, "idl", "cyclonedds-loopback.xml")
BINARIES = ("picket-sim", "picket-robot", "picket-monitor")


class UserError(Exception):
    """a mistake the user can fix: printed without a traceback, exit status 2"""


# ---------------------------------------------------------------- run folder and process records

def current_run(required=True):
    """the run folder of the fleet last started (runs/current), or the one PICKET_RUN names"""
    run = os.environ.get("PICKET_RUN")
    if run:
        run = os.path.abspath(run)
    else:
        link = os.path.join(RUNS, "current")
        run = os.path.realpath(link) if os.path.islink(link) else None
    if required and (run is None or not os.path.isdir(run)):
        raise UserError("no fleet is running here (no runs/current); start one with: picket up")
    return run


def load_procs(run):
    path = os.path.join(run, "procs.json")
    if not os.path.exists(path):
        return {"processes": []}
    with open(path) as f:
        return json.load(f)


def save_procs(run, procs):
    tmp = os.path.join(run, "procs.json.tmp")
    with open(tmp, "w") as f:
        json.dump(procs, f, indent=2)
    os.replace(tmp, os.path.join(run, "procs.json"))


def proc_state(pid, binary):
    """running | stopped | zombie | dead; a pid reused by another program counts as dead"""
    try:
        with open(f"/proc/{pid}/stat") as f:
            stat = f.read()
        with open(f"/proc/{pid}/cmdline", "rb") as f:
            cmdline = f.read().split(b"\0")[0].decode(errors="replace")
    except OSError:
        return "dead"
    if os.path.basename(cmdline) != binary:
        return "dead"
    state = stat[stat.rindex(")") + 2]
    return {"T": "stopped", "t": "stopped", "Z": "zombie", "X": "dead"}.get(state, "running")


def fleet_env(run_meta):
    env = dict(os.environ)
    env["CYCLONEDDS_URI"] = "file://" + DDS_CONFIG
    env["PICKET_DDS_TAG"] = run_meta["dds_tag"]
    return env


def start_process(run, procs, name, argv, kind, robot_id=None):
    log_dir = os.path.join(run, "logs")
    os.makedirs(log_dir, exist_ok=True)
    log_path = os.path.join(log_dir, name + ".log")
    log = open(log_path, "ab")
    p = subprocess.Popen(argv, stdout=log, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL,
                         env=fleet_env(procs["meta"]), start_new_session=True, cwd=run)
    log.close()
    procs["processes"].append({"name": name, "kind": kind, "id": robot_id, "pid": p.pid,
                               "binary": os.path.basename(argv[0]), "argv": argv, "log": log_path,
                               "started": time.time()})
    save_procs(run, procs)
    return p.pid


def need_binaries():
    missing = [b for b in BINARIES if not os.path.exists(os.path.join(BIN, b))]
    if missing:
        print(f"picket: {', '.join(missing)} not built yet; running scripts/setup", flush=True)
        subprocess.run([os.path.join(ROOT, "scripts", "setup")], check=True)


def find_scenario(name):
    for cand in (name, os.path.join(ROOT, "scenarios", name), os.path.join(ROOT, "scenarios", name + ".yaml")):
        if os.path.isfile(cand):
            return os.path.abspath(cand)
    raise UserError(f"scenario '{name}' not found (looked for it as a path and in scenarios/)")


def scenario_robot_ids(path):
    """robot ids the scenario names (a light read: the sim validates the file for real)"""
    try:
        import yaml  # python3-yaml
    except ImportError:
        return [1, 2, 3, 4]
    with open(path) as f:
        doc = yaml.safe_load(f) or {}
    return [int(r["id"]) for r in doc.get("robots", []) if isinstance(r, dict) and "id" in r]


def live_robots(procs):
    return [p for p in procs["processes"]
            if p["kind"] == "robot" and proc_state(p["pid"], p["binary"]) in ("running", "stopped")]


def robot_record(procs, robot_id):
    """the newest process record of a robot id"""
    recs = [p for p in procs["processes"] if p["kind"] == "robot" and p["id"] == robot_id]
    if not recs:
        ids = sorted({p["id"] for p in procs["processes"] if p["kind"] == "robot"})
        raise UserError(f"no robot with id {robot_id} in this fleet (robots: {ids})")
    return recs[-1]


def robot_argv(procs, robot_id, pose=None):
    meta = procs["meta"]
    argv = [os.path.join(BIN, "picket-robot"), "--id", str(robot_id), "--policy", meta["policy"]]
    if pose:
        argv += ["--pose", pose]
    return argv


# ---------------------------------------------------------------- commands

def cmd_up(args):
    need_binaries()
    scenario = find_scenario(args.scenario)
    name = os.path.splitext(os.path.basename(scenario))[0]
    link = os.path.join(RUNS, "current")
    old = current_run(required=False)
    if old and any(proc_state(p["pid"], p["binary"]) in ("running", "stopped")
                   for p in load_procs(old)["processes"]):
        raise UserError(f"a fleet is already up in {old}; 'picket down' first (or set PICKET_RUNS_DIR)")
    stamp = datetime.datetime.now().strftime("%Y%m%d-%H%M%S")
    run = os.path.join(RUNS, f"{stamp}-{name}")
    if os.path.exists(os.path.join(run, "procs.json")):
        raise UserError(f"run folder {run} already holds a fleet")
    os.makedirs(run, exist_ok=True)
    ids = scenario_robot_ids(scenario)
    if args.robots is not None:
        if args.robots < 0:
            raise UserError("--robots must be >= 0")
        ids = (ids + [i for i in range(1, 1000) if i not in ids])[:args.robots]
    procs = {"meta": {"scenario": scenario, "clock": args.clock, "policy": args.policy, "run": run,
                      # a fleet's own discovery tag keeps it apart from other fleets; PICKET_DDS_TAG
                      # (set by a caller that wants to listen in, e.g. a test) overrides it
                      "dds_tag": os.environ.get("PICKET_DDS_TAG") or f"picket-{stamp}-{os.getpid()}",
                      "duration": args.duration,
                      "robots": ids}, "processes": []}
    save_procs(run, procs)
    if os.path.islink(link) or os.path.exists(link):
        os.remove(link)
    os.makedirs(RUNS, exist_ok=True)
    os.symlink(run, link)
    sim = [os.path.join(BIN, "picket-sim"), "--scenario", scenario, "--clock", args.clock,
           "--duration", str(args.duration)]
    # the monitor's report starts at frame 0 (in lockstep, so do the robots); a caller listening in too
    # (a test checking the report) says so with PICKET_TRUTH_LISTENERS, so the sim waits for it as well
    listeners = int(os.environ.get("PICKET_TRUTH_LISTENERS", "0") or 0)
    sim += ["--wait-truth-readers", str(1 + listeners)]
    if args.clock == "lockstep":
        sim += ["--wait-robots", str(len(ids))]
    if args.rtf:
        sim += ["--rtf", str(args.rtf)]
    start_process(run, procs, "sim", sim, "sim")
    start_process(run, procs, "monitor", [os.path.join(BIN, "picket-monitor"), "--scenario", scenario,
                                          "--out", run] + ([] if args.no_video else ["--video"]), "monitor")
    for i in ids:
        start_process(run, procs, f"robot-{i}", robot_argv(procs, i), "robot", i)
    print(f"picket: fleet up in {run}: sim, monitor and {len(ids)} robots {ids} ({args.clock} clock)")
    return 0


def read_status(run):
    path = os.path.join(run, "status.json")
    try:
        with open(path) as f:
            return json.load(f)
    except (OSError, ValueError):
        return {}


def cmd_status(args):
    run = current_run()
    procs = load_procs(run)
    status = read_status(run)
    robots = {int(k): v for k, v in status.get("robots", {}).items()}
    age = time.time() - status["written_unix"] if "written_unix" in status else None
    print(f"run {run}  scenario {os.path.basename(procs['meta']['scenario'])}  clock {procs['meta']['clock']}")
    if status:
        print(f"sim time {status.get('sim_time_s', 0):.1f} s  rtf {status.get('rtf', 0):.2f}  "
              f"coverage {status.get('coverage', 0):.2f}  (monitor status {age:.1f} s old)")
    print(f"{'name':<10} {'id':>3} {'pid':>7} {'process':<8} {'body':<8} {'follows':<8} {'answered':>8} "
          f"{'last frame age':>14}")
    # one row per name: the newest process of each (a restarted robot replaces its old record)
    newest = {}
    for p in procs["processes"]:
        newest.pop(p["name"], None)
        newest[p["name"]] = p
    sims = [p for p in procs["processes"] if p["kind"] == "sim"]
    sim_alive = bool(sims) and proc_state(sims[-1]["pid"], sims[-1]["binary"]) in ("running", "stopped")
    for p in newest.values():
        st = proc_state(p["pid"], p["binary"])
        r = robots.get(p["id"], {}) if p["kind"] == "robot" else {}
        body = ("online" if r.get("online") else "offline") if r else "-"
        if r and not sim_alive:
            body = "sim gone"  # the last status the monitor wrote is history now
        follows = r.get("target") or "-"
        answered = str(r.get("frames_answered", "-")) if r else "-"
        lfa = f"{r['last_frame_age_s']:.2f} s" if r.get("last_frame_age_s") is not None else "-"
        print(f"{p['name']:<10} {p['id'] if p['id'] is not None else '-':>3} {p['pid']:>7} {st:<8} {body:<8} "
              f"{follows:<8} {answered:>8} {lfa:>14}")
    return 0


def cmd_add(args):
    run = current_run()
    procs = load_procs(run)
    sim = [p for p in procs["processes"] if p["kind"] == "sim"]
    if not sim or proc_state(sim[-1]["pid"], sim[-1]["binary"]) != "running":
        raise UserError("the fleet's simulator is not running; 'picket up' first")
    if args.pose:
        try:
            vals = [float(v) for v in args.pose.split(",")]
        except ValueError:
            vals = []
        if len(vals) != 3:
            raise UserError(f"--pose '{args.pose}': expected x,y,yaw_deg (three numbers)")
    live_ids = {p["id"] for p in live_robots(procs)}
    if args.id is None:
        used = {p["id"] for p in procs["processes"] if p["kind"] == "robot"}
        args.id = next(i for i in range(1, 10000) if i not in used)
    elif args.id in live_ids:
        raise UserError(f"robot {args.id} is already running (pid "
                        f"{robot_record(procs, args.id)['pid']}); pick another --id")
    pid = start_process(run, procs, f"robot-{args.id}", robot_argv(procs, args.id, args.pose), "robot", args.id)
    print(f"picket: robot {args.id} started (pid {pid})")
    return 0


SIGNALS = {"KILL": signal.SIGKILL, "TERM": signal.SIGTERM, "STOP": signal.SIGSTOP, "INT": signal.SIGINT}


def signal_robot(args, sig, verb):
    run = current_run()
    procs = load_procs(run)
    rec = robot_record(procs, args.id)
    st = proc_state(rec["pid"], rec["binary"])
    if st == "dead":
        raise UserError(f"robot {args.id} (pid {rec['pid']}) is not running")
    os.kill(rec["pid"], sig)
    print(f"picket: robot {args.id} (pid {rec['pid']}) {verb}")
    return 0


def cmd_kill(args):
    name = args.signal.upper().removeprefix("SIG")
    if name not in SIGNALS:
        raise UserError(f"--signal '{args.signal}': expected one of {', '.join(SIGNALS)}")
    return signal_robot(args, SIGNALS[name], f"sent SIG{name}")


def cmd_pause(args):
    return signal_robot(args, signal.SIGSTOP, "paused (SIGSTOP)")


def cmd_resume(args):
    run = current_run()
    procs = load_procs(run)
    rec = robot_record(procs, args.id)
    st = proc_state(rec["pid"], rec["binary"])
    if st == "stopped":
        os.kill(rec["pid"], signal.SIGCONT)
        print(f"picket: robot {args.id} (pid {rec['pid']}) resumed (SIGCONT)")
    elif st == "running":
        print(f"picket: robot {args.id} is already running")
    else:
        pid = start_process(run, procs, f"robot-{args.id}", rec["argv"], "robot", args.id)
        print(f"picket: robot {args.id} restarted (pid {pid}); it takes its body over")
    return 0


def cmd_logs(args):
    run = current_run()
    procs = load_procs(run)
    if args.id in ("sim", "monitor"):
        recs = [p for p in procs["processes"] if p["kind"] == args.id]
        rec = recs[-1]
    else:
        try:
            rid = int(args.id)
        except ValueError:
            raise UserError(f"'{args.id}': expected a robot id, 'sim' or 'monitor'")
        rec = robot_record(procs, rid)
    with open(rec["log"], errors="replace") as f:
        lines = f.readlines()
    sys.stdout.writelines(lines[-args.lines:])
    return 0


def stop_all(run, procs, grace_s=5.0):
    """TERM every process (robots first, so they command zero while the sim still runs), then KILL"""
    order = sorted(procs["processes"], key=lambda p: {"robot": 0, "monitor": 1, "sim": 2}[p["kind"]])
    alive = [p for p in order if proc_state(p["pid"], p["binary"]) != "dead"]
    for kind in ("robot", "sim", "monitor"):
        group = [p for p in alive if p["kind"] == kind]
        for p in group:
            try:
                if proc_state(p["pid"], p["binary"]) == "stopped":
                    os.kill(p["pid"], signal.SIGCONT)
                os.kill(p["pid"], signal.SIGTERM)
            except ProcessLookupError:
                pass
        deadline = time.time() + grace_s
        while time.time() < deadline and any(proc_state(p["pid"], p["binary"]) in ("running", "stopped")
                                             for p in group):
            time.sleep(0.05)
    for p in alive:
        if proc_state(p["pid"], p["binary"]) != "dead":
            try:
                os.kill(p["pid"], signal.SIGKILL)
            except ProcessLookupError:
                pass
    return len(alive)


def cmd_down(args):
    run = current_run()
    procs = load_procs(run)
    n = stop_all(run, procs)
    left = [p for p in procs["processes"] if proc_state(p["pid"], p["binary"]) not in ("dead", "zombie")]
    if left:
        print(f"picket: could not stop {[p['name'] for p in left]}", file=sys.stderr)
        return 1
    print(f"picket: fleet in {run} is down ({n} processes stopped)")
    return 0


def cmd_demo(args):
    need_binaries()
    args.scenario = args.scenario or "thesis"
    args.clock = "lockstep" if args.fast else "realtime"
    args.robots = None
    args.rtf = None
    cmd_up(args)
    run = current_run()
    procs = load_procs(run)
    sim = [p for p in procs["processes"] if p["kind"] == "sim"][-1]
    mon = [p for p in procs["processes"] if p["kind"] == "monitor"][-1]
    start = time.time()
    last = 0.0
    try:
        while proc_state(sim["pid"], sim["binary"]) == "running":
            time.sleep(0.5)
            if time.time() - last >= 5.0:
                last = time.time()
                st = read_status(run)
                if st:
                    print(f"  sim {st.get('sim_time_s', 0):6.1f} / {args.duration:.0f} s   rtf "
                          f"{st.get('rtf', 0):5.2f}   coverage {st.get('coverage', 0):.2f}   "
                          f"robots online {sum(1 for r in st.get('robots', {}).values() if r.get('online'))}",
                          flush=True)
        # the monitor writes its report once the sim has stopped
        deadline = time.time() + 600
        while proc_state(mon["pid"], mon["binary"]) == "running" and time.time() < deadline:
            time.sleep(0.5)
    except KeyboardInterrupt:
        print("picket: interrupted; stopping the fleet")
    finally:
        stop_all(run, procs)
    report = os.path.join(run, "report.md")
    metrics_path = os.path.join(run, "metrics.json")
    if not os.path.exists(metrics_path):
        print(f"picket: the monitor wrote no metrics; see {os.path.join(run, 'logs')}", file=sys.stderr)
        return 1
    with open(metrics_path) as f:
        m = json.load(f)
    print(f"\npicket demo: {time.time() - start:.0f} s wall")
    print(f"  collisions {m.get('collisions', {}).get('total', '?')}   coverage "
          f"{m.get('coverage', {}).get('mean', float('nan')):.2f}   rtf {m.get('rtf', float('nan')):.2f}   "
          f"latency p50 {m.get('latency_ms', {}).get('p50', float('nan')):.2f} ms p99 "
          f"{m.get('latency_ms', {}).get('p99', float('nan')):.2f} ms   target choice agrees "
          f"{m.get('selection_agreement', {}).get('fraction', float('nan')):.2f}")
    print(f"  report: {report}")
    return 0


def cmd_fault(args):
    """network fault injection between the project's own namespaces (needs root)"""
    need_binaries()
    rc = subprocess.run(["bash", os.path.join(ROOT, "scripts", "fault_netns"), BIN]).returncode
    if rc == 77:
        raise UserError("fault tests need root (network namespaces and nft); nothing was run")
    return rc


def main(argv):
    ap = argparse.ArgumentParser(prog="picket", description=__doc__.split("\n")[0])
    sub = ap.add_subparsers(dest="command", required=True)

    def add_up_args(p, demo=False):
        p.add_argument("--scenario", default=None if demo else "thesis", help="scenario name or path")
        if not demo:
            p.add_argument("--robots", type=int, help="number of robots (default: the scenario's)")
            p.add_argument("--clock", choices=["realtime", "lockstep"], default="realtime")
            p.add_argument("--rtf", type=float, help="realtime clock: run this many times faster")
        p.add_argument("--policy", default="thesis", help="decision policy of every robot")
        p.add_argument("--duration", type=float, default=90.0, help="sim seconds to run (0 = forever)")
        p.add_argument("--no-video", action="store_true", help="skip the top-down video")

    add_up_args(sub.add_parser("up", help="start a fleet and return"))
    sub.add_parser("status", help="every process of the fleet")
    p = sub.add_parser("add", help="a new robot joins the running fleet")
    p.add_argument("--id", type=int)
    p.add_argument("--pose", help="x,y,yaw_deg")
    for name, h in (("kill", "signal a robot"), ("pause", "SIGSTOP a robot"), ("resume", "continue a robot")):
        p = sub.add_parser(name, help=h)
        p.add_argument("id", type=int)
        if name == "kill":
            p.add_argument("--signal", default="TERM", help="KILL, TERM, STOP or INT")
    p = sub.add_parser("logs", help="the log of a robot id, 'sim' or 'monitor'")
    p.add_argument("id")
    p.add_argument("-n", "--lines", type=int, default=40)
    sub.add_parser("down", help="stop everything the fleet started")
    sub.add_parser("fault", help="loss, partition and healing between two network namespaces (root)")
    p = sub.add_parser("demo", help="the thesis scenario, 4 robots, 2 intruders, a report")
    add_up_args(p, demo=True)
    p.add_argument("--fast", action="store_true", help="lockstep, as fast as the machine allows")

    args = ap.parse_args(argv)
    handler = {"up": cmd_up, "status": cmd_status, "add": cmd_add, "kill": cmd_kill, "pause": cmd_pause,
               "resume": cmd_resume, "logs": cmd_logs, "down": cmd_down, "demo": cmd_demo,
               "fault": cmd_fault}[args.command]
    try:
        return handler(args)
    except UserError as e:
        print(f"picket {args.command}: {e}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
