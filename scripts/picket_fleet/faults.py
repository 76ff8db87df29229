"""faults on a running fleet: network faults between its namespaces (nft on the receiving side's input
hook, tc tbf), process faults by signal; each one logged with its wall and sim time in faults.jsonl"""

import os
import signal
import subprocess
import time

from . import fleet, netns
from .health import sim_time_now, wait_healthy
from .runs import LIVE, ROOT, BIN, UserError, current_run, live_records, load_procs, log_event, newest, send, state_of


def need_net(procs):
    net = procs["meta"].get("net")
    if not net:
        raise UserError("network faults need a fleet in network namespaces: 'picket up --netns' (as root)")
    return net


def robot_hosts(procs, robots, all_robots):
    net = need_net(procs)
    known = sorted(int(h[1:]) for h in net["hosts"] if h.startswith("r"))
    if all_robots:
        return known
    bad = [r for r in robots if r not in known]
    if not robots or bad:
        raise UserError(f"robots {bad or '(none named)'}: this fleet's robots are {known}")
    return robots


def check_percent(p):
    if not (0 < p <= 100):
        raise UserError(f"loss {p}: expected a percentage in (0, 100]")
    return int(round(p))


def addr(net, host):
    return net["hosts"][host]["addr"]


def addr_set(net, hosts):
    return "{ " + ", ".join(addr(net, h) for h in hosts) + " }"


def fault_id(run):
    try:
        with open(os.path.join(run, "faults.jsonl")) as f:
            return sum(1 for _ in f)
    except OSError:
        return 0


def loss(run, procs, robots, percent, direction):
    """drops `percent` % of the datagrams a robot receives (in), sends (out: dropped on arrival), or both"""
    net = need_net(procs)
    pc = check_percent(percent)
    fid = fault_id(run)
    tag = f"fault-{fid}"
    hosts = [f"r{r}" for r in robots]
    rules = {h: [] for h in net["hosts"]}
    for h in hosts:
        if direction in ("in", "both"):
            rules[h].append(f"meta l4proto udp numgen random mod 100 < {pc} drop")
    if direction in ("out", "both"):
        for other in net["hosts"]:
            srcs = [h for h in hosts if h != other]
            # a robot's own datagrams dropped where they arrive: at every other host (and with 'both',
            # not twice at a robot of the group that already drops everything it receives)
            if srcs and not (direction == "both" and other in hosts):
                rules[other].append(f"ip saddr {addr_set(net, srcs)} meta l4proto udp numgen random mod 100 < {pc} drop")
    netns.nft_rules(net, rules, tag)
    rec = {"id": fid, "t": sim_time_now(run), "fault": "loss", "action": "inject", "robots": robots,
           "percent": pc, "direction": direction}
    log_event(run, rec)
    return rec


def partition(run, procs, robots, oneway=None):
    """cuts robots off from every other host: symmetric, or one way ('in': they hear nothing from outside;
    'out': nobody outside hears them); the group still hears itself"""
    net = need_net(procs)
    fid = fault_id(run)
    tag = f"fault-{fid}"
    group = [f"r{r}" for r in robots]
    outside = [h for h in net["hosts"] if h not in group]
    rules = {h: [] for h in net["hosts"]}
    if oneway in (None, "in"):
        for h in group:
            rules[h].append(f"ip saddr != {addr_set(net, group)} drop")
    if oneway in (None, "out"):
        for h in outside:
            rules[h].append(f"ip saddr {addr_set(net, group)} drop")
    netns.nft_rules(net, rules, tag)
    rec = {"id": fid, "t": sim_time_now(run), "fault": "partition", "action": "inject", "robots": robots,
           "direction": oneway or "both"}
    log_event(run, rec)
    return rec


def bandwidth(run, procs, robots, rate, direction):
    net = need_net(procs)
    fid = fault_id(run)
    for r in robots:
        netns.tbf(net, f"r{r}", rate, direction)
    rec = {"id": fid, "t": sim_time_now(run), "fault": "bandwidth", "action": "inject", "robots": robots,
           "rate": rate, "direction": direction}
    log_event(run, rec)
    return rec


def heal_network(run, procs, fid=None):
    """removes the rules of fault `fid` (every network fault when None)"""
    net = procs["meta"].get("net")
    if not net:
        return
    if fid is None:
        netns.flush_rules(net)
    else:
        for h in net["hosts"].values():
            p = subprocess.run(["ip", "netns", "exec", h["ns"], "nft", "-a", "list", "chain", "inet", netns.TABLE,
                                "input"], capture_output=True, text=True)
            for ln in p.stdout.splitlines():
                if f'comment "fault-{fid}"' in ln and "# handle" in ln:
                    handle = ln.rsplit("# handle", 1)[1].strip()
                    subprocess.run(["ip", "netns", "exec", h["ns"], "nft", "delete", "rule", "inet", netns.TABLE,
                                    "input", "handle", handle], capture_output=True)
    log_event(run, {"t": sim_time_now(run), "fault": "network", "action": "heal", "of": fid})


def process_fault(run, procs, target, action, robot_id=None):
    """kill | pause | resume | restart of a robot, the sim or the monitor; returns the log record"""
    if target == "robot":
        rec = newest(procs, "robot", robot_id)
        if rec is None:
            raise UserError(f"no robot with id {robot_id} in this fleet")
    else:
        rec = newest(procs, target)
    fid = fault_id(run)
    entry = {"id": fid, "t": sim_time_now(run), "fault": f"{target}_{action}", "action": "inject"}
    if robot_id is not None:
        entry["robots"] = [robot_id]
    why = None
    if action == "kill":
        if state_of(rec) not in LIVE:
            raise UserError(f"{rec['name']} is not running")
        send(rec, signal.SIGKILL)
    elif action == "pause":
        if state_of(rec) != "running":
            raise UserError(f"{rec['name']} is not running")
        send(rec, signal.SIGSTOP)
    elif action == "resume":
        entry["action"] = "heal"
        send(rec, signal.SIGCONT)
    elif action == "restart":
        entry["action"] = "heal"
        log_event(run, entry)
        if target == "robot":
            new, why = fleet.restart_robot(run, procs, robot_id)
        elif target == "sim":
            new, _, why = fleet.restart_sim(run, procs, "fault sim restart")
        else:
            raise UserError("the monitor is not restarted (a new one would overwrite the report)")
        if why:
            raise UserError(f"{rec['name']} restarted but not healthy: {why}", 1)
        return entry
    log_event(run, entry)
    return entry


def heal_all(run, procs):
    """removes every fault: network rules off, paused processes continued, killed robots and a killed sim
    started again (a killed monitor stays dead: a new one would overwrite its report)"""
    heal_network(run, procs)
    done = []
    for rec in live_records(procs):
        if state_of(rec) == "stopped":
            send(rec, signal.SIGCONT)
            done.append(f"{rec['name']} continued")
    sim = newest(procs, "sim")
    if sim is not None and state_of(sim) not in LIVE:
        new, _, why = fleet.restart_sim(run, procs, "heal: the sim was dead")
        done.append(f"sim restarted (pid {new['pid']})" + (f", not healthy: {why}" if why else ""))
    for rid in sorted({p["id"] for p in procs["processes"] if p["kind"] == "robot"}):
        rec = newest(procs, "robot", rid)
        if state_of(rec) not in LIVE and not rec.get("removed"):
            new, why = fleet.restart_robot(run, procs, rid)
            done.append(f"robot {rid} restarted" + (f", not healthy: {why}" if why else ""))
    log_event(run, {"t": sim_time_now(run), "fault": "all", "action": "heal", "done": done})
    return done


def add_parser(sub):
    p = sub.add_parser("fault", help="inject or heal a fault on the running fleet (network faults: --netns)")
    fs = p.add_subparsers(dest="fault", required=True)
    q = fs.add_parser("loss", help="drop a percentage of datagrams on robots' links")
    q.add_argument("percent", type=float)
    q.add_argument("--robot", type=int, action="append", default=[])
    q.add_argument("--all", action="store_true", help="every robot's link")
    q.add_argument("--direction", choices=["in", "out", "both"], default="both")
    q = fs.add_parser("partition", help="cut robots off from every other host")
    q.add_argument("--robots", required=True, help="ids, comma-separated (a group stays connected inside)")
    q.add_argument("--oneway", choices=["in", "out"], help="in: they hear nothing; out: nobody hears them")
    q.add_argument("--for", dest="for_s", type=float, help="heal after this many seconds (default: until healed)")
    q = fs.add_parser("bandwidth", help="tc tbf on robots' links")
    q.add_argument("rate", help="e.g. 1mbit")
    q.add_argument("--robot", type=int, action="append", default=[])
    q.add_argument("--all", action="store_true")
    q.add_argument("--direction", choices=["in", "out", "both"], default="both")
    for target in ("robot", "sim", "monitor"):
        q = fs.add_parser(target, help=f"a process fault of the {target}")
        acts = {"robot": ["kill", "pause", "resume", "restart"], "sim": ["kill", "pause", "resume", "restart"],
                "monitor": ["kill"]}[target]
        q.add_argument("action", choices=acts)
        if target == "robot":
            q.add_argument("id", type=int)
    fs.add_parser("heal", help="remove every fault")
    fs.add_parser("selftest", help="scripts/fault_netns: loss, partition, heal between two namespaces (root)")


def cmd_fault(args):
    if args.fault == "selftest":
        rc = subprocess.run(["bash", os.path.join(ROOT, "scripts", "fault_netns"), BIN]).returncode
        if rc == 77:
            raise UserError("the fault self-test needs root (network namespaces and nft); nothing was run")
        return rc
    run = current_run()
    procs = load_procs(run)
    if not live_records(procs):
        raise UserError(f"nothing is running: the fleet in {run} is down", 1)
    if args.fault == "loss":
        robots = robot_hosts(procs, args.robot, args.all)
        rec = loss(run, procs, robots, args.percent, args.direction)
        print(f"picket fault {rec['id']}: {rec['percent']} % loss ({args.direction}) on robots {robots}")
    elif args.fault == "partition":
        try:
            ids = [int(v) for v in args.robots.split(",")]
        except ValueError:
            raise UserError(f"--robots '{args.robots}': expected ids like 1,2")
        robots = robot_hosts(procs, ids, False)
        if args.for_s is not None and not (0 < args.for_s <= 3600):
            raise UserError(f"--for {args.for_s}: expected seconds in (0, 3600]")
        rec = partition(run, procs, robots, args.oneway)
        print(f"picket fault {rec['id']}: robots {robots} partitioned ({rec['direction']})", flush=True)
        if args.for_s:
            time.sleep(args.for_s)
            heal_network(run, procs, rec["id"])
            print(f"picket fault {rec['id']}: healed after {args.for_s:g} s")
    elif args.fault == "bandwidth":
        robots = robot_hosts(procs, args.robot, args.all)
        rec = bandwidth(run, procs, robots, args.rate, args.direction)
        print(f"picket fault {rec['id']}: bandwidth {args.rate} ({args.direction}) on robots {robots}")
    elif args.fault in ("robot", "sim", "monitor"):
        rec = process_fault(run, procs, args.fault, args.action, getattr(args, "id", None))
        print(f"picket fault {rec['id']}: {rec['fault']}" + (" (healthy again)" if args.action == "restart" else ""))
    elif args.fault == "heal":
        done = heal_all(run, procs)
        print("picket fault heal: every network fault removed" + (f"; {'; '.join(done)}" if done else ""))
    return 0
