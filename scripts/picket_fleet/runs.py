"""run folders, process records, starting and signalling processes, reading their logs"""

import json
import os
import re
import signal
import subprocess
import time

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
BUILD = os.environ.get("PICKET_BUILD_DIR", os.path.join(ROOT, "build"))
BIN = os.path.join(BUILD, "bin")
RUNS = os.environ.get("PICKET_RUNS_DIR", os.path.join(ROOT, "runs"))
DDS_CONFIG = os.path.join(ROOT, "idl", "cyclonedds-loopback.xml")
BINARIES = ("picket-sim", "picket-robot", "picket-monitor", "picket-probe")
LIVE = ("running", "stopped")


class UserError(Exception):
    """a mistake the user can fix, or a fleet that cannot start: one line, no traceback"""

    def __init__(self, message, status=2):
        super().__init__(message)
        self.status = status


def binary(name):
    return os.path.join(BIN, name)


def current_run(required=True):
    """the run folder of the fleet last started (runs/current), or the one PICKET_RUN names"""
    run = os.environ.get("PICKET_RUN")
    if run:
        run = os.path.abspath(run)
    else:
        link = os.path.join(RUNS, "current")
        run = os.path.realpath(link) if os.path.islink(link) else None
    if required and (run is None or not os.path.isdir(run)):
        raise UserError("no fleet is running here (no runs/current); start one with: picket up", 1)
    return run


def load_procs(run):
    path = os.path.join(run, "procs.json")
    if not os.path.exists(path):
        return {"meta": {}, "processes": []}
    with open(path) as f:
        return json.load(f)


def save_procs(run, procs):
    tmp = os.path.join(run, "procs.json.tmp")
    with open(tmp, "w") as f:
        json.dump(procs, f, indent=2)
    os.replace(tmp, os.path.join(run, "procs.json"))


def proc_state(pid, binary_name):
    """running | stopped | dead; a pid reused by another program counts as dead, and so does a zombie (it has
    exited; only its parent, often an init that does not reap, as in containers, still holds its entry)"""
    try:
        with open(f"/proc/{pid}/stat") as f:
            stat = f.read()
        with open(f"/proc/{pid}/cmdline", "rb") as f:
            cmdline = f.read().split(b"\0")[0].decode(errors="replace")
    except OSError:
        return "dead"
    state = stat[stat.rindex(")") + 2]
    if state in "ZX":
        return "dead"
    if os.path.basename(cmdline) != binary_name:
        return "dead"
    return "stopped" if state in "Tt" else "running"


def state_of(rec):
    return proc_state(rec["pid"], rec["binary"])


def newest(procs, kind, robot_id=None):
    """the newest record of a kind (and robot id), or None"""
    recs = [p for p in procs["processes"] if p["kind"] == kind and (robot_id is None or p["id"] == robot_id)]
    return recs[-1] if recs else None


def live_records(procs):
    """the newest record of each name whose process is still there"""
    last = {}
    for p in procs["processes"]:
        last[p["name"]] = p
    return [p for p in last.values() if state_of(p) in LIVE]


# processes that only read what many write (truth, every robot's telemetry, sensors for the bridge): their
# readers offer no multicast address (Cyclone's AllowMulticast spdp: multicast for discovery only), so
# writers send them unicast; multicast data would otherwise reach every process of the fleet, each robot
# taking in and dropping the truth and every teammate's telemetry
UNICAST_READER_KINDS = ("monitor", "recorder", "mcap", "ros2_bridge")


def fleet_env(meta, config_path=None, kind=None):
    env = dict(os.environ)
    env["CYCLONEDDS_URI"] = "file://" + (config_path or DDS_CONFIG)
    env["PICKET_DDS_TAG"] = meta["dds_tag"]
    if kind in UNICAST_READER_KINDS and "PICKET_DDS_MULTICAST" not in os.environ:
        env["PICKET_DDS_MULTICAST"] = "spdp"
    return env


def _at_nice(nice):
    """for Popen's preexec_fn (it runs in the child after setsid, before exec): the new session's
    autogroup and the process at `nice`, so every thread it starts inherits it. Without the right to
    (not root, no CAP_SYS_NICE) it stays at normal priority; start_process reports what it got."""
    def apply():
        try:
            os.setpriority(os.PRIO_PROCESS, 0, nice)
        except OSError:
            pass
        try:
            with open("/proc/self/autogroup", "w") as f:
                f.write(str(nice))
        except OSError:
            pass
    return apply


def priority_of(pid):
    """(nice, autogroup nice or None) of a process"""
    try:
        nice = os.getpriority(os.PRIO_PROCESS, pid)
    except OSError:
        return None, None
    try:
        with open(f"/proc/{pid}/autogroup") as f:
            group = int(f.read().split()[-1])
    except (OSError, ValueError, IndexError):
        group = None
    return nice, group


def start_process(run, procs, name, argv, kind, robot_id=None, netns=None, dds_config=None, nice=0):
    """starts one process of the fleet in its own session (and namespace), logging to logs/NAME.log.
    nice < 0 raises its scheduling priority where allowed: every process has a session, so an autogroup,
    of its own, and the kernel shares the cores between autogroups equally: with 64 busy robots the sim
    would get 1/66 of the machine, however much it needs (measured: rtf 0.02, the sim runnable but not
    running). The record's "nice" says what the process got."""
    log_dir = os.path.join(run, "logs")
    os.makedirs(log_dir, exist_ok=True)
    log_path = os.path.join(log_dir, name + ".log")
    log = open(log_path, "ab")
    # a restarted process appends to the log of the one before it: its own lines start here
    log_offset = log.seek(0, os.SEEK_END)
    full = (["ip", "netns", "exec", netns] if netns else []) + argv
    p = subprocess.Popen(full, stdout=log, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL,
                         env=fleet_env(procs["meta"], dds_config, kind), start_new_session=True, cwd=run,
                         preexec_fn=_at_nice(nice) if nice < 0 else None)
    log.close()
    bin_name = os.path.basename(argv[0])
    # wait until the pid is the program itself: `ip netns exec` execs it in place, and even a direct start
    # is not there yet when Popen returns: the kernel closes Popen's exec-error pipe (close-on-exec) before
    # it sets up the new program's arguments, so /proc/PID/cmdline reads empty for a moment and
    # proc_state says "dead" (on a loaded machine a health wait then reported a sim that had just
    # started as "exited"). p.poll() tells a program that really exited at once.
    deadline = time.time() + 5.0
    while time.time() < deadline and proc_state(p.pid, bin_name) == "dead" and p.poll() is None:
        time.sleep(0.01)
    got_nice, got_group = priority_of(p.pid) if nice < 0 else (0, None)
    rec = {"name": name, "kind": kind, "id": robot_id, "pid": p.pid, "binary": bin_name, "argv": argv,
           "nice": {"asked": nice, "process": got_nice, "autogroup": got_group},
           "log": log_path, "log_offset": log_offset, "netns": netns, "dds_config": dds_config, "started": time.time()}
    procs["processes"].append(rec)
    save_procs(run, procs)
    return rec


def send(rec, sig):
    """sends a signal to a live process; False if it was gone"""
    try:
        os.kill(rec["pid"], sig)
        return True
    except ProcessLookupError:
        return False


def wait_gone(recs, timeout_s):
    deadline = time.time() + timeout_s
    while time.time() < deadline and any(state_of(r) in LIVE for r in recs):
        time.sleep(0.05)
    return [r for r in recs if state_of(r) in LIVE]


def stop(recs, grace_s=3.0):
    """TERM (after CONT, a stopped process cannot act on TERM), then KILL after the grace time"""
    recs = [r for r in recs if state_of(r) in LIVE]
    for r in recs:
        send(r, signal.SIGCONT)
        send(r, signal.SIGTERM)
    for r in wait_gone(recs, grace_s):
        send(r, signal.SIGKILL)
    return wait_gone(recs, 2.0)


_PREFIX = re.compile(r"^\[[^\]]*\] \[[^\]]*\] \[(\w+)\] ")


def failure_reason(log, max_len=300):
    """the line of a log that says why the process failed: the last error line, else the last line.
    `log` is a process record (only the lines its own incarnation wrote, from its log_offset on: a restarted
    sim must not be blamed for its predecessor's last words) or a log path (the whole file)"""
    log_path, offset = (log["log"], log.get("log_offset", 0)) if isinstance(log, dict) else (log, 0)
    try:
        with open(log_path, "rb") as f:
            f.seek(offset)
            lines = [ln.rstrip("\n") for ln in f.read().decode(errors="replace").splitlines() if ln.strip()]
    except OSError:
        return "(no log)"
    if not lines:
        return "(its log is empty)"
    pick = None
    for ln in reversed(lines):
        m = _PREFIX.match(ln)
        if (m and m.group(1) in ("error", "critical")) or (not m and re.search(r"error|exception|abort", ln, re.I)):
            pick = ln
            break
    pick = pick or lines[-1]
    pick = _PREFIX.sub("", pick)
    return pick[:max_len]


def log_event(run, record):
    """appends one line to faults.jsonl (faults and fleet events with their wall and sim time); returns
    the record with both filled in"""
    record.setdefault("wall", round(time.time(), 3))
    # where the truth record stood: the frames after this byte offset came after the event
    try:
        record.setdefault("truth_offset", os.path.getsize(os.path.join(run, "truth.jsonl")))
    except OSError:
        record.setdefault("truth_offset", 0)
    with open(os.path.join(run, "faults.jsonl"), "a") as f:
        f.write(json.dumps(record) + "\n")
    return record
