"""faults on a running fleet: network faults between its namespaces (nft on the hub's bridge, tc tbf),
process faults by signal, sensor faults by the sim (its --fault-file); each one logged with its wall and
sim time in faults.jsonl"""

import json
import os
import signal
import subprocess
import time

from . import fleet, netns
from .health import log_size, sim_time_now, wait_healthy
from .runs import (LIVE, ROOT, BIN, UserError, current_run, failure_reason, live_records, load_procs, log_event,
                   newest, send, state_of)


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


def fault_id(run):
    try:
        with open(os.path.join(run, "faults.jsonl")) as f:
            return sum(1 for _ in f)
    except OSError:
        return 0


def share_rules(match, pc, seed):
    """rules dropping `pc` % of the UDP datagrams `match` selects, whole datagrams: the bridge sees IP
    fragments (a 64 KB camera frame is ~45 of them), so the fragments of one datagram share one verdict,
    a hash of its source, IP id and output port; an unfragmented datagram (IP id 0 under DF) is drawn
    at random"""
    return [f"{match} ip id 0 meta l4proto udp numgen random mod 100 < {pc} drop",
            f"{match} ip id != 0 meta l4proto udp jhash ip saddr . ip id . meta oif mod 100 seed {seed:#x} < {pc} drop"]


def loss(run, procs, robots, percent, direction):
    """drops `percent` % of the datagrams robots receive (in), send (out), or both; each copy of a multicast
    datagram on its own (as each receiver would lose it)"""
    net = need_net(procs)
    pc = check_percent(percent)
    fid = fault_id(run)
    group = netns.ports(net, [f"r{r}" for r in robots])
    seed = int.from_bytes(os.urandom(4), "little")
    rules = []
    if direction in ("in", "both"):
        rules += share_rules(f"oifname {group}", pc, seed)
    if direction == "out":
        rules += share_rules(f"iifname {group}", pc, seed)
    if direction == "both":
        # what the group sends to the others (what it sends to itself is dropped once, on its way in)
        rules += share_rules(f"iifname {group} oifname != {group}", pc, seed ^ 0x9E3779B9)
    netns.bridge_rules(net, rules, f"fault-{fid}")
    rec = {"id": fid, "t": sim_time_now(run), "fault": "loss", "action": "inject", "robots": robots,
           "percent": pc, "direction": direction}
    log_event(run, rec)
    return rec


def partition(run, procs, robots, oneway=None):
    """cuts robots off from every other host: symmetric, or one way ('in': they hear nothing from outside;
    'out': nobody outside hears them); the group still hears itself"""
    net = need_net(procs)
    fid = fault_id(run)
    group = netns.ports(net, [f"r{r}" for r in robots])
    rules = []
    if oneway in (None, "in"):
        rules.append(f"oifname {group} iifname != {group} drop")
    if oneway in (None, "out"):
        rules.append(f"iifname {group} oifname != {group} drop")
    netns.bridge_rules(net, rules, f"fault-{fid}")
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
    """removes the rules of fault `fid` (every network fault when None), on every host at once. The record's
    wall time is taken before the first rule goes (a window 'until the heal' ends before any host hears
    again); healed_wall after the last one went, and heal_s between them"""
    net = procs["meta"].get("net")
    if not net:
        return None
    t0 = time.time()
    t_sim = sim_time_now(run)
    try:
        size = os.path.getsize(os.path.join(run, "truth.jsonl"))
    except OSError:
        size = 0
    if fid is None:
        netns.flush_rules(net, tbf_hosts(run))
    else:
        netns.remove_rules(net, f"fault-{fid}")
    t1 = time.time()
    return log_event(run, {"t": t_sim, "wall": round(t0, 3), "truth_offset": size, "fault": "network",
                           "action": "heal", "of": fid, "healed_wall": round(t1, 3), "heal_s": round(t1 - t0, 3)})


def tbf_hosts(run):
    """the hosts a bandwidth fault limited since the last heal of every network fault"""
    hosts = set()
    for e in _faults_log(run):
        if e.get("fault") == "network" and e.get("action") == "heal" and e.get("of") is None:
            hosts = set()
        elif e.get("fault") == "bandwidth" and e.get("action") == "inject":
            hosts.update(f"r{r}" for r in e.get("robots", []))
    return sorted(hosts)


def _faults_log(run):
    try:
        with open(os.path.join(run, "faults.jsonl")) as f:
            return [json.loads(ln) for ln in f if ln.strip()]
    except (OSError, ValueError):
        return []


SENSOR_FILE = "sensor_faults.txt"  # the sim's --fault-file: 'latency_ms SPEC' / 'drop_pct SPEC' lines
SENSOR_KEYS = {"latency": ("latency_ms", 10000.0, "ms"), "drop": ("drop_pct", 100.0, "%")}
SENSOR_APPLY_S = 5.0  # the sim re-reads the file once per report period (1 s); a loaded machine lags


def sensor_state(run):
    """the sensor faults the fault file asks for: {"latency_ms": {"all"|id: v}, "drop_pct": {...}}"""
    state = {"latency_ms": {}, "drop_pct": {}}
    try:
        with open(os.path.join(run, SENSOR_FILE)) as f:
            lines = f.read().splitlines()
    except OSError:
        return state
    for ln in lines:
        words = ln.split("#", 1)[0].split()
        if len(words) != 2 or words[0] not in state:
            continue
        for item in words[1].split(","):
            who, _, v = item.rpartition(":")
            state[words[0]][who or "all"] = float(v)
    return state


def sensor_text(state):
    out = ["# written by picket fault latency / drop-frames; the sim re-reads it when it changes"]
    for key in ("latency_ms", "drop_pct"):
        items = [(w, v) for w, v in state[key].items() if v > 0]
        # 'all' first: a robot's own value then overrides it
        items.sort(key=lambda wv: (wv[0] != "all", int(wv[0]) if wv[0] != "all" else 0))
        if items:
            out.append(f"{key} " + ",".join(f"{w}:{v:g}" for w, v in items))
    return "\n".join(out) + "\n"


def sensor_none(state):
    return not any(v > 0 for d in state.values() for v in d.values())


def write_sensor_faults(run, procs, state):
    """writes the fault file and waits until the sim says it applies it (its log: 'sensor faults now: ...');
    returns what the sim says, or raises with why not"""
    sim = newest(procs, "sim")
    if sim is None or state_of(sim) not in LIVE:
        raise UserError("the fleet's simulator is not running (sensor faults are injected by the sim)", 1)
    if "--fault-file" not in sim["argv"]:
        raise UserError("this fleet's simulator was started without --fault-file (a fleet from an older "
                        "picket): 'picket down', then 'picket up' again", 1)
    if state_of(sim) == "stopped":
        raise UserError("the fleet's simulator is paused; 'picket fault sim resume' first", 1)
    before = sensor_state(run)
    path = os.path.join(run, SENSOR_FILE)
    off = log_size(sim["log"])
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        f.write(sensor_text(state))
    os.replace(tmp, path)
    if sensor_text(before) == sensor_text(state):
        return "unchanged"
    deadline = time.time() + SENSOR_APPLY_S
    while time.time() < deadline:
        try:
            with open(sim["log"], errors="replace") as f:
                f.seek(off)
                for ln in f:
                    if "sensor faults now: " in ln:
                        return ln.split("sensor faults now: ", 1)[1].strip()
                    if "fault file not applied: " in ln:
                        raise UserError(f"the simulator refused the fault file: "
                                        f"{ln.split('fault file not applied: ', 1)[1].strip()}", 1)
        except OSError:
            pass
        if state_of(sim) not in LIVE:
            raise UserError(f"the simulator exited: {failure_reason(sim)}", 1)
        time.sleep(0.1)
    raise UserError(f"the simulator did not apply the sensor faults within {SENSOR_APPLY_S:g} s "
                    f"(its log: {failure_reason(sim)})", 1)


def sensor_fault(run, procs, kind, value, robots, all_robots):
    """sensor latency (ms) or frame drops (percent) the sim injects for robots (or every robot); 0 removes
    it; logged in faults.jsonl once the sim applies it"""
    key, top, unit = SENSOR_KEYS[kind]
    if not (value == value and 0 <= value <= top):
        raise UserError(f"{kind} {value}: expected {unit} in [0, {top:g}] (0 removes it)")
    known = fleet.live_robot_ids(procs)
    if all_robots or not robots:
        who = ["all"]
    else:
        bad = [r for r in robots if r not in known]
        if bad:
            raise UserError(f"robots {bad}: this fleet's running robots are {known}")
        who = [str(r) for r in robots]
    state = sensor_state(run)
    if who == ["all"]:
        state[key] = {"all": value}  # every robot: per-robot values of this kind go
    else:
        for w in who:
            state[key][w] = value
    fid = fault_id(run)
    now = write_sensor_faults(run, procs, state)
    rec = {"id": fid, "t": sim_time_now(run), "fault": f"sensor_{kind}", "action": "inject" if value else "heal",
           "robots": "all" if who == ["all"] else robots, key: value, "sim_says": now}
    log_event(run, rec)
    return rec


def heal_sensors(run, procs):
    """no injected latency or frame drops any more (when the sim runs and has any)"""
    state = sensor_state(run)
    if sensor_none(state):
        return None
    sim = newest(procs, "sim")
    if sim is None or state_of(sim) != "running":
        # a dead or paused sim: the empty file applies when it runs again
        with open(os.path.join(run, SENSOR_FILE), "w") as f:
            f.write(sensor_text({"latency_ms": {}, "drop_pct": {}}))
        return "sensor faults removed (applied when the sim runs again)"
    now = write_sensor_faults(run, procs, {"latency_ms": {}, "drop_pct": {}})
    log_event(run, {"t": sim_time_now(run), "fault": "sensor", "action": "heal", "sim_says": now})
    return f"sensor faults removed (sim: {now})"


DISK_FILL = "disk_full.fill"  # the file that fills the run folder's filesystem
DISK_MAX_MB = 512  # larger filesystems are refused: that could be the machine's own disk


def disk_full(run, procs):
    """fills the filesystem of the run folder (a small one: a tmpfs of a few MB the caller mounted for
    PICKET_RUNS_DIR) with DISK_FILL until it refuses a byte: every later write of the fleet's processes
    fails (ENOSPC) until `heal_disk`. Logged before the fill (nothing can be logged after it)."""
    st = os.statvfs(run)
    total_mb = st.f_blocks * st.f_frsize / 1e6
    if total_mb > DISK_MAX_MB:
        raise UserError(f"the run folder's filesystem holds {total_mb:.0f} MB: disk-full fills it, so it is refused "
                        f"above {DISK_MAX_MB} MB (it could be the machine's own disk); put PICKET_RUNS_DIR on a "
                        f"small tmpfs (mount -t tmpfs -o size=16m tmpfs DIR)", 1)
    path = os.path.join(run, DISK_FILL)
    if os.path.exists(path):
        raise UserError(f"the disk is full already ({path}); 'picket fault heal' first", 1)
    fid = fault_id(run)
    rec = log_event(run, {"id": fid, "t": sim_time_now(run), "fault": "disk_full", "action": "inject",
                          "free_bytes": st.f_bavail * st.f_frsize, "fs_bytes": st.f_blocks * st.f_frsize})
    filled = 0
    fd = os.open(path, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o600)
    try:
        for chunk in (1 << 20, 1 << 16, 1 << 12, 1):  # large chunks, then down to the last byte
            block = b"\0" * chunk
            while True:
                try:
                    n = os.write(fd, block)
                except OSError:
                    break
                filled += n
                if n < chunk:
                    break
    finally:
        os.close(fd)
    free = os.statvfs(run).f_bavail * os.statvfs(run).f_frsize
    rec = dict(rec, filled_bytes=filled, free_after=free)
    return rec


def heal_disk(run):
    """removes the disk-full filler (first thing of a heal: nothing else could write before); logs the heal
    with how long the disk was full. None when the disk was not filled."""
    path = os.path.join(run, DISK_FILL)
    try:
        size = os.path.getsize(path)
        os.remove(path)
    except FileNotFoundError:
        return None
    fill = next((e for e in reversed(_faults_log(run)) if e.get("fault") == "disk_full"), None)
    full_s = time.time() - fill["wall"] if fill else None
    return log_event(run, {"t": sim_time_now(run), "fault": "disk", "action": "heal", "freed_bytes": size,
                           "full_s": round(full_s, 3) if full_s is not None else None})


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
    done = []
    disk = heal_disk(run)  # first: nothing (not even this heal's log) can be written on a full disk
    if disk:
        done.append(f"disk space freed ({disk['freed_bytes']} bytes, full for {disk['full_s']:.1f} s)")
    if heal_network(run, procs) is not None:
        done.insert(0, "every network fault removed")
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
    sensors = heal_sensors(run, procs)
    if sensors:
        done.append(sensors)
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
    q = fs.add_parser("latency", help="the sim sends robots' sensor frames this late (wall ms; 0 removes it)")
    q.add_argument("--ms", type=float, required=True)
    q.add_argument("--robot", type=int, action="append", default=[], help="a robot id (default: every robot)")
    q.add_argument("--all", action="store_true", help="every robot (the default)")
    q = fs.add_parser("drop-frames", help="the sim withholds a share of robots' sensor frames (0 removes it)")
    q.add_argument("--pct", type=float, required=True)
    q.add_argument("--robot", type=int, action="append", default=[], help="a robot id (default: every robot)")
    q.add_argument("--all", action="store_true", help="every robot (the default)")
    for target in ("robot", "sim", "monitor"):
        q = fs.add_parser(target, help=f"a process fault of the {target}")
        acts = {"robot": ["kill", "pause", "resume", "restart"], "sim": ["kill", "pause", "resume", "restart"],
                "monitor": ["kill"]}[target]
        q.add_argument("action", choices=acts)
        if target == "robot":
            q.add_argument("id", type=int)
    q = fs.add_parser("disk-full", help="fill the run folder's filesystem (a small tmpfs: refused above "
                      f"{DISK_MAX_MB} MB) until heal")
    q.add_argument("--for", dest="for_s", type=float, help="free it after this many seconds (default: until healed)")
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
    elif args.fault in ("latency", "drop-frames"):
        kind = "latency" if args.fault == "latency" else "drop"
        value = args.ms if kind == "latency" else args.pct
        rec = sensor_fault(run, procs, kind, value, args.robot, args.all)
        who = "every robot" if rec["robots"] == "all" else f"robots {rec['robots']}"
        what = f"sensor latency {value:g} ms" if kind == "latency" else f"{value:g} % of sensor frames dropped"
        print(f"picket fault {rec['id']}: {what} on {who}; the sim applies: {rec['sim_says']}")
    elif args.fault == "bandwidth":
        robots = robot_hosts(procs, args.robot, args.all)
        rec = bandwidth(run, procs, robots, args.rate, args.direction)
        print(f"picket fault {rec['id']}: bandwidth {args.rate} ({args.direction}) on robots {robots}")
    elif args.fault in ("robot", "sim", "monitor"):
        rec = process_fault(run, procs, args.fault, args.action, getattr(args, "id", None))
        print(f"picket fault {rec['id']}: {rec['fault']}" + (" (healthy again)" if args.action == "restart" else ""))
    elif args.fault == "disk-full":
        if args.for_s is not None and not (0 < args.for_s <= 3600):
            raise UserError(f"--for {args.for_s}: expected seconds in (0, 3600]")
        rec = disk_full(run, procs)
        print(f"picket fault {rec['id']}: the run folder's filesystem is full ({rec['filled_bytes']} bytes written "
              f"to {DISK_FILL}, {rec['free_after']} bytes free)", flush=True)
        if args.for_s:
            time.sleep(args.for_s)
            heal = heal_disk(run)
            print(f"picket fault {rec['id']}: disk space freed after {heal['full_s']:.1f} s")
    elif args.fault == "heal":
        done = heal_all(run, procs)
        net = "" if procs["meta"].get("net") else " (no network faults: the fleet runs without --netns)"
        print("picket fault heal: " + ("; ".join(done) if done else "nothing to heal") + net)
    return 0
