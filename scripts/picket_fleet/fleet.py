"""starting the processes of a fleet (each in its namespace with --netns) and restarting them"""

import os
import signal
import sys
import time

from . import netns
from .health import last_frame, log_size, sim_time_now, wait_body_released, wait_healthy
from .runs import (BIN, LIVE, UserError, binary, failure_reason, live_records, log_event, newest, save_procs,
                   start_process, state_of, stop)

HEALTH_TIMEOUT_S = float(os.environ.get("PICKET_HEALTH_TIMEOUT", "45"))
# robots beyond this many join one after another's discovery (every participant meets every other): each
# adds this much to the wait for a fleet to answer (64 robots on 2 cores took longer than 45 s to answer)
HEALTH_BASE_ROBOTS = 16
HEALTH_PER_ROBOT_S = 1.0


def health_timeout(robots):
    """how long up (or a sim restart) waits for `robots` robots to answer"""
    return HEALTH_TIMEOUT_S + HEALTH_PER_ROBOT_S * max(0, robots - HEALTH_BASE_ROBOTS)


def host_of(procs, host):
    """(namespace, dds config) of a host when the fleet runs in namespaces, else (None, None)"""
    net = procs["meta"].get("net")
    if not net:
        return None, None
    h = net["hosts"].get(host)
    if h is None:
        raise UserError(f"no network namespace for {host}")
    return h["ns"], h["dds_config"]


def secure_module():
    """scripts/picket_secure.py (the fleet's DDS Security material), imported on first use"""
    here = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    if here not in sys.path:
        sys.path.insert(0, here)
    import picket_secure
    return picket_secure


def dds_config(run, procs, name, host):
    """(namespace, dds config) process `name` runs with: the host's namespace config with --netns, and on
    a secure fleet that process's own config (its identity and permissions; a robot without one yet, picket
    add, gets a new identity from the fleet's authority here). (None, None): the plain loopback config."""
    ns, cfg = host_of(procs, host)
    if not procs["meta"].get("secure"):
        return ns, cfg
    sec = secure_module()
    try:
        if name.startswith("robot-"):
            mine = sec.add_robot(run, int(name[len("robot-"):]))
        else:
            mine = sec.configs(run).get(name)
            if mine is None:
                raise UserError(f"secure fleet: no identity for '{name}' in {sec.security_dir(run)}")
        return ns, (sec.config_from(run, name, cfg) if cfg else mine)
    except sec.SecureError as e:
        raise UserError(f"secure fleet: {e}", 1) from None


def robot_argv(meta, robot_id, pose=None):
    argv = [binary("picket-robot"), "--id", str(robot_id), "--policy", meta["policy"]]
    if meta.get("config"):
        argv += ["--config", meta["config"]]
    if pose:
        argv += ["--pose", pose]
    return argv


def start_robot(run, procs, robot_id, argv=None, pose=None):
    net = procs["meta"].get("net")
    if net and f"r{robot_id}" not in net["hosts"]:
        netns.add_host(run, net, f"r{robot_id}")
        save_procs(run, procs)
    ns, cfg = dds_config(run, procs, f"robot-{robot_id}", f"r{robot_id}")
    return start_process(run, procs, f"robot-{robot_id}", argv or robot_argv(procs["meta"], robot_id, pose),
                         "robot", robot_id, ns, cfg)


# the sim is the world's clock: every robot waits for its frames, so it runs ahead of them on a busy host.
# Each process is an autogroup of its own and CFS weighs the groups: at -10 (weight 9548 against 1024 per
# robot) the sim got 9548 / (9548 + 64 x 1024) = 13 % of the machine with 64 busy robots, a quarter of a
# core, and ran at 0.46x (measured: its main thread runnable in 20 of 20 samples); at -20 (88761) it gets
# up to 57 % of 2 cores with 64 robots, 40 % with 128, more than it uses
SIM_NICE = -20
RECORDER_NICE = -10  # the truth record: what every health check and invariant reads


def _priority_note(rec, what):
    """one line when a process could not get the priority it asked for"""
    n = rec.get("nice", {})
    if n.get("asked", 0) < 0 and n.get("process") != n.get("asked"):
        print(f"picket: {what} runs at normal priority (raising it needs root or CAP_SYS_NICE); a fleet of many "
              f"robots on few cores may hold it back from real time", file=sys.stderr, flush=True)
    return rec


def start_sim(run, procs):
    ns, cfg = dds_config(run, procs, "sim", "sim")
    return _priority_note(start_process(run, procs, "sim", procs["meta"]["sim_argv"], "sim", None, ns, cfg,
                                        nice=SIM_NICE), "the simulator")


def start_recorder(run, procs):
    """the fleet's truth record (truth.jsonl), beside the sim so no fault cuts it off"""
    ns, cfg = dds_config(run, procs, "recorder", "sim")
    return start_process(run, procs, "recorder", [binary("picket-probe"), "truth", "--seconds", "0", "--out",
                                                   os.path.join(run, "truth.jsonl")], "recorder", None, ns, cfg,
                         nice=RECORDER_NICE)


def start_mcap_recorder(run, procs, ros2=False):
    """picket-record: every picket topic into runs/<run>/run.mcap (docs/RECORDING.md); the next free name
    (run-2.mcap, ...) when a recording is there already. Runs with the truth recorder's DDS identity.
    ros2: also the ROS-typed channels (images, ranges, odometry, tf; picket-record --ros2)"""
    meta = procs["meta"]
    n = 1
    name = "run.mcap"
    while os.path.exists(os.path.join(run, name)):
        n += 1
        name = f"run-{n}.mcap"
    ns, cfg = dds_config(run, procs, "recorder", "sim")
    argv = [binary("picket-record"), "--out", os.path.join(run, name), "--robots", ",".join(map(str, meta["robots"])),
            "--meta", f"scenario={meta['scenario_name']},clock={meta['clock']},policy={meta['policy']}",
            # its text goes into the file: picket-monitor --replay needs no --scenario then
            "--scenario", meta["scenario"]]
    if ros2:
        argv.append("--ros2")
    return start_process(run, procs, "mcap" if n == 1 else f"mcap-{n}", argv, "mcap", None, ns, cfg)


def start_monitor(run, procs):
    meta = procs["meta"]
    ns, cfg = dds_config(run, procs, "monitor", "monitor")
    # the fleet decides when the run ends (down, or the sim stopping): a sim paused or restarted by a
    # fault is not the end of the run
    argv = [binary("picket-monitor"), "--scenario", meta["scenario"], "--out", run, "--idle-timeout", "3600"]
    if not meta.get("no_video"):
        # the video's mask tiles are the robots' own perception: the fleet's policy and robot config
        argv += ["--video", "--policy", meta["policy"]]
        if meta.get("config"):
            argv += ["--robot-config", meta["config"]]
    return start_process(run, procs, "monitor", argv, "monitor", None, ns, cfg)


def start_ros2_bridge(run, procs, ros_domain):
    """picket-ros2-bridge (picket up --ros2): the fleet's sensors and truth as ROS 2 topics in ros_domain"""
    # the scenario: the Range's cone and limits and the camera mount on /tf_static are the world's own
    return start_process(run, procs, "ros2", [binary("picket-ros2-bridge"), "--ros-domain", str(ros_domain),
                                              "--scenario", procs["meta"]["scenario"]], "ros2_bridge")


def wait_ros2_bridging(rec, ids, timeout_s):
    """None once the bridge's log says it bridges every robot in ids, else why not"""
    deadline = time.time() + timeout_s
    while time.time() < deadline:
        if state_of(rec) not in LIVE:
            return f"the ROS 2 bridge exited: {failure_reason(rec)}"
        with open(rec["log"], errors="replace") as f:
            text = f.read()
        if all(f"robot {i}: bridging" in text for i in ids):
            return None
        time.sleep(0.1)
    return f"the ROS 2 bridge did not see every robot within {timeout_s:.0f} s (log {rec['log']})"


def live_robot_ids(procs):
    return sorted(r["id"] for r in live_records(procs) if r["kind"] == "robot" and state_of(r) == "running")


def restart_sim(run, procs, reason):
    """stops the sim and starts it again: the world restarts from the scenario (robots respawn at their
    start poses, sim time from 0); the monitor sees a new segment; returns a health failure or None"""
    old = newest(procs, "sim")
    if old is not None and state_of(old) in LIVE:
        # TERM: the sim says "sim stopping" (the monitor ends its run on that: an open monitor issue).
        # SIGKILL instead kept the monitor going, but once left a robot answering the new sim's first
        # frame only, for 75 s (nemesis seed 7; docs/decisions/cli.md)
        stop([old], grace_s=3.0)
    segment = sum(1 for p in procs["processes"] if p["kind"] == "sim")
    log_event(run, {"t": sim_time_now(run), "fault": "sim_restart", "action": "inject", "segment": segment,
                    "reason": reason})
    # the new sim waits for the truth readers still there (a monitor that already gave up is not)
    readers = sum(1 for r in live_records(procs) if r["kind"] in ("monitor", "recorder", "mcap"))
    readers += int(os.environ.get("PICKET_TRUTH_LISTENERS", "0") or 0)
    argv = list(procs["meta"]["sim_argv"])
    i = argv.index("--wait-truth-readers")
    argv[i + 1] = str(readers)
    # in lockstep, for the robots alive now (not the fleet's first count: a killed or removed one never
    # comes); in realtime not at all: the run is under way, and the robots rejoin as they hear it
    if "--wait-robots" in argv:
        lockstep = procs["meta"].get("clock") == "lockstep"
        argv[argv.index("--wait-robots") + 1] = str(len(live_robot_ids(procs)) if lockstep else 0)
    ns, cfg = dds_config(run, procs, "sim", "sim")
    before = last_frame(run)  # the old sim's newest frame the recorder has: later ones may still come
    # the sim log is appended to: the old sim's refusals are not the new one's
    sim_off = log_size(old["log"]) if old is not None else 0
    rec = _priority_note(start_process(run, procs, "sim", argv, "sim", None, ns, cfg, nice=SIM_NICE), "the simulator")
    ids = live_robot_ids(procs)
    watched = [rec] + [r for r in live_records(procs) if r["kind"] == "robot"]
    why = wait_healthy(run, rec, watched, ids, health_timeout(len(ids)), sim_log_offset=sim_off,
                       new_sim_after=before.get("frame", -1) if before else -1)
    return rec, ids, why


def restart_robot(run, procs, robot_id):
    """kills (if needed) and starts robot `robot_id` again with the same id, argv and namespace"""
    rec = newest(procs, "robot", robot_id)
    if rec is None:
        raise UserError(f"no robot with id {robot_id} in this fleet")
    if state_of(rec) in LIVE:
        os.kill(rec["pid"], signal.SIGKILL)
        deadline = time.time() + 3
        while state_of(rec) in LIVE and time.time() < deadline:
            time.sleep(0.02)
    sim = newest(procs, "sim")
    wait_body_released(run, robot_id)  # the sim refuses a new process while it sees the old one alive
    sim_off = log_size(sim["log"])
    new = start_robot(run, procs, robot_id, argv=rec["argv"])
    why = wait_healthy(run, sim, [sim, new], [robot_id], HEALTH_TIMEOUT_S, sim_log_offset=sim_off)
    return new, why


__all__ = ["BIN", "restart_sim", "restart_robot", "start_robot", "start_sim", "start_monitor", "start_recorder",
           "start_mcap_recorder"]
