"""the sub-commands of scripts/picket"""

import argparse
import datetime
import json
import os
import shutil
import signal
import subprocess
import sys
import time

from . import checks, fleet, netns
from .health import log_size, read_status, sim_time_now, wait_body_released, wait_healthy
from .runs import (BINARIES, BIN, LIVE, ROOT, RUNS, UserError, binary, current_run, failure_reason,
                   live_records, load_procs, log_event, newest, proc_state, save_procs, send, state_of, stop)
from .fleet import secure_module

USAGE = """picket: the fleet command line.

  picket up [--scenario S] [--robots N] [--clock realtime|lockstep] [--policy P] [--config F]
            [--duration S] [--rtf R] [--netns] [--secure [--protection encrypt|sign|none]] [--record]
  picket status | add [--id N] [--pose x,y,yaw] | kill ID [--signal S] | pause ID | resume ID
  picket logs ID | down [--force] | demo [--fast] [--record] | record | sim restart | fault ... | nemesis ...

Every process (sim, robots, monitor, the truth recorder) runs on its own, with its own log, in a run folder
runs/<time>-<scenario>/; the folder's procs.json is how later commands find them. up, add and resume
return only once what they started runs (sim stepping, robots answering frames), else they stop it again
and exit 1 with the reason from the failing process's log. DDS uses the project's loopback config, or
with --netns a generated config per network namespace."""


def need_binaries():
    missing = [b for b in BINARIES if not os.path.exists(binary(b))]
    if missing:
        print(f"picket: {', '.join(missing)} not built yet; running scripts/setup", flush=True)
        if subprocess.run([os.path.join(ROOT, "scripts", "setup")]).returncode != 0:
            raise UserError("scripts/setup failed", 1)


def find_scenario(name):
    for cand in (name, os.path.join(ROOT, "scenarios", name), os.path.join(ROOT, "scenarios", name + ".yaml")):
        if os.path.isfile(cand):
            return os.path.abspath(cand)
    raise UserError(f"scenario '{name}' not found (looked for it as a path and in scenarios/)")


def fleet_is_live(run):
    return bool(run) and any(state_of(p) in LIVE for p in load_procs(run)["processes"])


def tags_in_use_locally(tag):
    """run folders under RUNS whose fleet uses `tag` and still has a live process"""
    out = []
    try:
        names = os.listdir(RUNS)
    except OSError:
        return out
    for n in names:
        run = os.path.join(RUNS, n)
        if n == "current" or not os.path.isfile(os.path.join(run, "procs.json")):
            continue
        try:
            procs = load_procs(run)
        except (OSError, ValueError):
            continue
        if procs.get("meta", {}).get("dds_tag") == tag and fleet_is_live(run):
            out.append(run)
    return out


FLEET_BINARIES = BINARIES + ("picket-record", "picket-bridge", "picket-teleop", "picket-secure-probe")


def tag_users(tag):
    """pids of picket processes of this user whose environment carries PICKET_DDS_TAG=tag, whatever run
    folder or runs dir started them, secure fleets included (their traffic is invisible to a probe without
    the fleet's certificate); other users' environments are not readable and are not seen here"""
    want = b"PICKET_DDS_TAG=" + tag.encode()
    out = []
    for d in os.listdir("/proc"):
        if not d.isdigit() or int(d) == os.getpid():
            continue
        try:
            with open(f"/proc/{d}/cmdline", "rb") as f:
                prog = os.path.basename(f.read().split(b"\0")[0].decode(errors="replace"))
            if prog not in FLEET_BINARIES or proc_state(int(d), prog) == "dead":
                continue
            with open(f"/proc/{d}/environ", "rb") as f:
                env = f.read().split(b"\0")
        except OSError:
            continue
        if want in env:
            out.append((int(d), prog))
    return out


def check_tag_free(tag):
    """refuses a tag a live fleet uses: one of ours (procs.json under this runs dir), a picket process of
    this user carrying it (any runs dir, secure or not), or any plain sim publishing truth with it"""
    local = tags_in_use_locally(tag)
    if local:
        raise UserError(f"PICKET_DDS_TAG={tag} is in use by the fleet in {local[0]}; pick another tag "
                        "(or unset it: each fleet gets its own)")
    env = dict(os.environ, PICKET_DDS_TAG=tag, CYCLONEDDS_URI="file://" + os.path.join(ROOT, "idl",
                                                                                      "cyclonedds-loopback.xml"))
    p = subprocess.run([binary("picket-probe"), "truth", "--seconds", "1.5"], capture_output=True, text=True,
                       env=env, timeout=30)
    if p.returncode == 0:
        raise UserError(f"PICKET_DDS_TAG={tag} is in use: a simulator is publishing sim/truth on it "
                        "(another fleet); pick another tag")
    # a secure fleet's truth is invisible to that probe (no certificate): its processes are not
    users = tag_users(tag)
    if users:
        pid, prog = users[0]
        raise UserError(f"PICKET_DDS_TAG={tag} is in use by {prog} (pid {pid}) of another fleet; pick another "
                        "tag (or unset it: each fleet gets its own)")


def cmd_up(args, quiet=False):
    need_binaries()
    # ---- every limit, before anything starts
    checks.check_duration(args.duration)
    rtf = checks.check_rtf(args.rtf)
    checks.check_robot_count(args.robots)
    checks.check_dds_domain(os.environ.get("PICKET_DDS_DOMAIN"))
    if args.netns:
        netns.require_root()
    scenario = find_scenario(args.scenario)
    config = checks.check_policy(args.policy, args.config)
    wanted = args.robots if args.robots is not None else checks.MAX_ROBOTS
    info = checks.check_scenario(scenario, wanted)
    ids = checks.robot_ids_for(info["robots"], args.robots)
    if len(ids) > info["capacity"]:
        raise UserError(f"--robots {len(ids)}: scenario {info['name']} fits {info['capacity']} robots "
                        f"({len(info['robots'])} scenario poses, {info['spawn_points']} spawn points)")
    old = current_run(required=False)
    if fleet_is_live(old):
        raise UserError(f"a fleet is already up in {old}; 'picket down' first (or set PICKET_RUNS_DIR)")
    explicit_tag = os.environ.get("PICKET_DDS_TAG")
    if explicit_tag:
        check_tag_free(explicit_tag)
    protection = getattr(args, "protection", None)
    secure = bool(getattr(args, "secure", False))
    if protection is not None and not secure:
        raise UserError("--protection needs --secure")
    ros2 = ros2_domain(args)
    if ros2 is not None and (getattr(args, "netns", False) or secure):
        raise UserError("--ros2 runs the bridge on loopback with the plain config: not with --netns or --secure")
    if secure:
        sec = secure_module()
        protection = protection or "encrypt"
        try:
            sec.check_domain(os.environ.get("PICKET_DDS_DOMAIN") or 0)
        except sec.SecureError as e:
            raise UserError(f"--secure: {e}") from None
        if not shutil.which("openssl"):
            raise UserError("--secure needs openssl (Debian package 'openssl'; scripts/setup installs it)")

    # ---- the run folder, the network, the processes
    name = info["name"]
    now = datetime.datetime.now()
    stamp = now.strftime("%Y%m%d-%H%M%S")
    run = os.path.join(RUNS, f"{stamp}-{name}")
    if os.path.exists(os.path.join(run, "procs.json")):
        raise UserError(f"run folder {run} already holds a fleet (started within the same second)")
    short = f"{(os.getpid() ^ int(now.timestamp())) & 0xfff:03x}"
    os.makedirs(run, exist_ok=True)
    sim_argv = [binary("picket-sim"), "--scenario", scenario, "--clock", args.clock, "--duration",
                str(args.duration)]
    # the monitor's report and the truth record start at frame 0 (in lockstep, so do the robots); a
    # caller listening in too (a test checking the report) says so with PICKET_TRUTH_LISTENERS
    listeners = int(os.environ.get("PICKET_TRUTH_LISTENERS", "0") or 0)
    sim_argv += ["--wait-truth-readers", str(2 + listeners + (1 if getattr(args, "record", False) else 0))]
    # frame 0 waits for the fleet in both clocks: a realtime --duration is the fleet's time, not the time
    # its robots took to join (64 robots need about 20 s on 2 cores)
    sim_argv += ["--wait-robots", str(len(ids))]
    if rtf:
        sim_argv += ["--rtf", str(rtf)]
    # sensor faults (picket fault latency / drop-frames): the sim re-reads this file when it changes
    sim_argv += ["--fault-file", os.path.join(run, "sensor_faults.txt")]
    procs = {"meta": {"scenario": scenario, "scenario_name": name, "clock": args.clock, "policy": args.policy,
                      "config": config, "run": run, "no_video": args.no_video,
                      # a fleet's own discovery tag keeps it apart from other fleets; PICKET_DDS_TAG
                      # (a caller that wants to listen in, e.g. a test) overrides it, if no fleet uses it
                      "dds_tag": explicit_tag or f"picket-{stamp}-{os.getpid()}",
                      "duration": args.duration, "robots": ids, "sim_argv": sim_argv,
                      "area": info.get("area"), "max_speed_m_s": info.get("max_speed_m_s"),
                      "watchdog_s": info.get("watchdog_s"), "net": None,
                      # DDS Security: every process runs with its own identity and permissions from
                      # security/ (scripts/picket_secure.py); None: a plain fleet (identity by writer only)
                      "secure": ({"protection": protection, "dir": os.path.join(run, "security")}
                                 if secure else None)},
             "processes": []}
    if secure:
        try:
            sec.prepare(run, ids, protection)
        except sec.SecureError as e:
            raise UserError(f"--secure: {e}", 1) from None
    save_procs(run, procs)
    link = os.path.join(RUNS, "current")
    if os.path.islink(link) or os.path.exists(link):
        os.remove(link)
    os.symlink(run, link)
    try:
        if args.netns:
            net = netns.plan(short)
            procs["meta"]["net"] = net
            save_procs(run, procs)
            netns.create_hub(net)
            for host in ["sim", "monitor"] + [f"r{i}" for i in ids]:
                netns.add_host(run, net, host)
            save_procs(run, procs)
        sim = fleet.start_sim(run, procs)
        recorder = fleet.start_recorder(run, procs)
        # a fleet bridged to ROS 2 records the ROS-typed channels too
        recording = ([fleet.start_mcap_recorder(run, procs, ros2=ros2 is not None)]
                     if getattr(args, "record", False) else [])
        monitor = fleet.start_monitor(run, procs)
        robots = [fleet.start_robot(run, procs, i) for i in ids]
        bridge = [fleet.start_ros2_bridge(run, procs, ros2)] if ros2 is not None else []
    except (UserError, OSError) as e:
        teardown(run, procs)
        raise UserError(f"could not start the fleet: {e}; stopped what had started", 1)
    def progress(elapsed_s, stepping, answering):
        if not quiet:
            print(f"picket up: {answering} of {len(ids)} robots answering after {elapsed_s:.0f} s"
                  + ("" if stepping else " (the simulator is not stepping yet)"), file=sys.stderr, flush=True)
    why = wait_healthy(run, sim, [sim, recorder, monitor] + recording + robots + bridge, ids,
                       fleet.health_timeout(len(ids)), progress=progress)
    if not why and bridge:
        why = fleet.wait_ros2_bridging(bridge[0], ids, fleet.HEALTH_TIMEOUT_S)
    if why:
        teardown(run, procs)
        raise UserError(f"the fleet did not come up: {why}; stopped everything it started "
                        f"(logs in {os.path.join(run, 'logs')})", 1)
    where = f" in network namespaces pk{short}-* ({procs['meta']['net']['net']}.0.0/16)" if args.netns else ""
    if secure:
        where += f"; DDS Security on (topics {protection}, an identity per process in {run}/security)"
    if bridge:
        where += f"; ROS 2 bridge in ROS_DOMAIN_ID {ros2} (rt/robot_N/..., docs/ROS2.md)"
    if not quiet:
        print(f"picket: fleet up in {run}: sim, monitor and {len(ids)} robots {ids} ({args.clock} clock, "
              f"policy {args.policy}{', config ' + config if config else ''}){where}; every robot answering"
              + (f"; recording {recording[0]['argv'][2]}" if recording else ""))
    return 0


def ros2_domain(args):
    """the ROS domain of picket up --ros2 (ROS_DOMAIN_ID, 0 when unset), None without --ros2; never the fleet's
    own domain, where ROS peers would meet picket's raw topics"""
    if not getattr(args, "ros2", False):
        return None
    if not os.path.exists(binary("picket-ros2-bridge")):
        raise UserError(f"--ros2: {binary('picket-ros2-bridge')} is not built (scripts/setup builds it)")
    text = os.environ.get("ROS_DOMAIN_ID") or "0"
    if not text.isdigit() or int(text) > 232:
        raise UserError(f"ROS_DOMAIN_ID='{text}': expected an integer 0..232")
    fleet_domain = int(os.environ.get("PICKET_DDS_DOMAIN") or 0)
    if int(text) == fleet_domain:
        raise UserError(f"--ros2: ROS_DOMAIN_ID {text} is the fleet's own DDS domain (PICKET_DDS_DOMAIN "
                        f"{fleet_domain}); move one of them, e.g. PICKET_DDS_DOMAIN=1 picket up --ros2")
    return int(text)


def teardown(run, procs, force=True):
    """stops every process of the fleet (monitor too) and removes its namespaces"""
    live = live_records(procs)
    left = stop([p for p in live if p["kind"] != "mcap"], grace_s=3.0 if force else 10.0)
    left += stop_recordings(run, [p for p in live if p["kind"] == "mcap"])
    net = procs["meta"].get("net")
    if net:
        left_ns = netns.destroy(net)
        if left_ns:
            print(f"picket: could not delete namespaces {left_ns}", file=sys.stderr)
    return left


def cmd_status(args):
    run = current_run()
    procs = load_procs(run)
    status = read_status(run)
    robots = {int(k): v for k, v in status.get("robots", {}).items()}
    age = time.time() - status["written_unix"] if "written_unix" in status else None
    meta = procs["meta"]
    sims = sum(1 for p in procs["processes"] if p["kind"] == "sim")
    print(f"run {run}  scenario {os.path.basename(meta['scenario'])}  clock {meta['clock']}  policy "
          f"{meta['policy']}" + (f"  netns {meta['net']['net']}.0.0/16" if meta.get("net") else "") +
          (f"  secure ({meta['secure']['protection']})" if meta.get("secure") else "") +
          (f"  sim restarted {sims - 1}x (world restarted each time)" if sims > 1 else ""))
    if status:
        print(f"sim time {status.get('sim_time_s', 0):.1f} s  rtf {status.get('rtf', 0):.2f}  "
              f"{coverage_text(status)}  (monitor status {age:.1f} s old)")
    t = sim_time_now(run)
    if t is not None:
        print(f"truth record: sim time {t:.1f} s")
    for p in procs["processes"]:
        if p["kind"] == "mcap" and state_of(p) in LIVE and os.path.exists(p["argv"][2]):
            print(f"recording {p['argv'][2]} ({os.path.getsize(p['argv'][2]) / 1e6:.1f} MB so far)")
    if status.get("refused_by_robots"):
        print(f"refused by the robots themselves (forged frames, events, claims): {status['refused_by_robots']}")
    print(f"{'name':<10} {'id':>3} {'pid':>7} {'process':<8} {'body':<8} {'follows':<8} {'answered':>8} "
          f"{'last frame age':>14} {'refused':>8}")
    last = {}
    for p in procs["processes"]:
        last.pop(p["name"], None)
        last[p["name"]] = p
    sim = newest(procs, "sim")
    sim_alive = sim is not None and state_of(sim) in LIVE
    for p in last.values():
        st = state_of(p)
        r = robots.get(p["id"], {}) if p["kind"] == "robot" else {}
        body = ("online" if r.get("online") else "offline") if r else "-"
        if r and not sim_alive:
            body = "sim gone"  # the last status the monitor wrote is history now
        follows = r.get("target") or "-"
        answered = str(r.get("frames_answered", "-")) if r else "-"
        lfa = f"{r['last_frame_age_s']:.2f} s" if r.get("last_frame_age_s") is not None else "-"
        refused = r.get("refused") if r else None
        refused_text = str(sum(v for v in refused.values() if isinstance(v, int))) if isinstance(refused, dict) else \
            ("0" if r else "-")
        print(f"{p['name']:<10} {p['id'] if p['id'] is not None else '-':>3} {p['pid']:>7} {st:<8} {body:<8} "
              f"{follows:<8} {answered:>8} {lfa:>14} {refused_text:>8}")
    return 0


def running_sim(procs):
    sim = newest(procs, "sim")
    if sim is None or state_of(sim) not in LIVE:
        raise UserError("the fleet's simulator is not running ('picket sim restart' starts it again, "
                        "'picket up' a new fleet)", 1)
    if state_of(sim) == "stopped":
        raise UserError("the fleet's simulator is paused; 'picket fault sim resume' first", 1)
    return sim


def cmd_add(args):
    checks.check_robot_id(args.id)
    checks.parse_pose(args.pose)
    run = current_run()
    procs = load_procs(run)
    meta = procs["meta"]
    checks.check_pose_in_area(args.pose, meta.get("area"))
    sim = running_sim(procs)
    live_ids = {p["id"] for p in live_records(procs) if p["kind"] == "robot"}
    if len(live_ids) >= checks.MAX_ROBOTS:
        raise UserError(f"the fleet has {len(live_ids)} robots, the most one fleet runs ({checks.MAX_ROBOTS})")
    if args.id is None:
        used = {p["id"] for p in procs["processes"] if p["kind"] == "robot"}
        args.id = next(i for i in range(1, checks.MAX_ROBOT_ID + 1) if i not in used)
    elif args.id in live_ids:
        raise UserError(f"robot {args.id} is already running (pid {newest(procs, 'robot', args.id)['pid']}); "
                        "pick another --id")
    sim_off = log_size(sim["log"])
    rec = fleet.start_robot(run, procs, args.id, pose=args.pose)
    why = wait_healthy(run, sim, [sim, rec], [args.id], fleet.HEALTH_TIMEOUT_S, sim_log_offset=sim_off)
    if why:
        stop([rec])
        rec["removed"] = True  # not a fault for 'fault heal' to undo
        save_procs(run, procs)
        raise UserError(f"robot {args.id} did not join: {why}; stopped it", 1)
    print(f"picket: robot {args.id} started (pid {rec['pid']}), spawned and answering frames")
    return 0


SIGNALS = {"KILL": signal.SIGKILL, "TERM": signal.SIGTERM, "STOP": signal.SIGSTOP, "INT": signal.SIGINT}


def robot_record(procs, robot_id):
    rec = newest(procs, "robot", robot_id)
    if rec is None:
        ids = sorted({p["id"] for p in procs["processes"] if p["kind"] == "robot"})
        raise UserError(f"no robot with id {robot_id} in this fleet (robots: {ids})")
    return rec


def signal_robot(robot_id, sig, verb):
    run = current_run()
    procs = load_procs(run)
    rec = robot_record(procs, robot_id)
    if state_of(rec) not in LIVE:
        raise UserError(f"robot {robot_id} (pid {rec['pid']}) is not running", 1)
    send(rec, sig)
    log_event(run, {"t": sim_time_now(run), "fault": "robot_signal", "action": "inject", "robots": [robot_id],
                    "signal": signal.Signals(sig).name})
    print(f"picket: robot {robot_id} (pid {rec['pid']}) {verb}")
    return 0


def cmd_kill(args):
    name = args.signal.upper().removeprefix("SIG")
    if name not in SIGNALS:
        raise UserError(f"--signal '{args.signal}': expected one of {', '.join(SIGNALS)}")
    return signal_robot(args.id, SIGNALS[name], f"sent SIG{name}")


def cmd_pause(args):
    return signal_robot(args.id, signal.SIGSTOP, "paused (SIGSTOP)")


def cmd_resume(args):
    run = current_run()
    procs = load_procs(run)
    rec = robot_record(procs, args.id)
    sim = running_sim(procs)
    st = state_of(rec)
    if st == "running":
        print(f"picket: robot {args.id} is already running")
        return 0
    sim_off = log_size(sim["log"])
    if st == "stopped":
        send(rec, signal.SIGCONT)
        verb = "resumed (SIGCONT)"
    else:
        # the old process is gone, but the sim refuses a new one for its id until it sees that too
        wait_body_released(run, args.id)
        rec = fleet.start_robot(run, procs, args.id, argv=rec["argv"])
        verb = f"restarted (pid {rec['pid']}); it took its body over"
    log_event(run, {"t": sim_time_now(run), "fault": "robot_resume", "action": "heal", "robots": [args.id]})
    why = wait_healthy(run, sim, [sim, rec], [args.id], fleet.HEALTH_TIMEOUT_S, sim_log_offset=sim_off)
    if why:
        if verb.startswith("restarted"):
            stop([rec])
        raise UserError(f"robot {args.id} {verb.split(' (')[0]} but is not answering: {why}", 1)
    print(f"picket: robot {args.id} {verb}, answering frames")
    return 0


def cmd_logs(args):
    run = current_run()
    procs = load_procs(run)
    if args.id in ("sim", "monitor", "recorder"):
        rec = newest(procs, args.id)
        if rec is None:
            raise UserError(f"no {args.id} in this fleet")
    else:
        try:
            rid = int(args.id)
        except ValueError:
            raise UserError(f"'{args.id}': expected a robot id, 'sim', 'monitor' or 'recorder'")
        rec = robot_record(procs, rid)
    with open(rec["log"], errors="replace") as f:
        lines = f.readlines()
    sys.stdout.writelines(lines[-args.lines:])
    return 0


def coverage_text(status):
    """the monitor's coverage so far: what robots detected and followed (means over intruders), and all at once"""
    cov = status.get("coverage")
    if not isinstance(cov, dict):
        return "coverage -"

    def f(key):
        v = cov.get(key)
        return f"{v:.2f}" if isinstance(v, (int, float)) else "-"
    return f"detected {f('detected')}  followed {f('followed')}  all followed {f('all_followed')}"


def wait_for_monitor(run, mon, force, out=sys.stdout):
    """waits for the monitor to write its report and exit, with a progress line every 2 s; with force,
    kills it after 10 s. True when its report is complete (status.json says finished)."""
    start = time.time()
    last_line = 0.0
    termed = False
    send(mon, signal.SIGCONT)
    while state_of(mon) in LIVE:
        waited = time.time() - start
        # it ends by itself when the sim reached its duration; a sim stopped by a signal may be restarting, so
        # the monitor keeps listening for a new one until it is asked to finish (the sims are stopped by now)
        if not termed and waited > 0.3:
            send(mon, signal.SIGTERM)
            termed = True
        if force and waited > 10.0:
            send(mon, signal.SIGKILL)
            print("picket down: --force: monitor killed before its report was complete", file=out, flush=True)
            break
        if time.time() - last_line >= 2.0:
            last_line = time.time()
            have = [f for f in ("metrics.json", "report.md") if os.path.exists(os.path.join(run, f))]
            print(f"picket down: waiting for the monitor's report ({waited:.0f} s; "
                  f"{', '.join(have) if have else 'nothing'} written so far)", file=out, flush=True)
        time.sleep(0.1)
    return bool(read_status(run).get("finished"))


def cmd_down(args):
    if args.force and os.geteuid() == 0:  # dead fleets' namespaces (a test killed at its ctest TIMEOUT)
        for ns in netns.remove_stray():
            print(f"picket down: removed stray namespace {ns} (no process left in its fleet)")
    run = current_run()
    procs = load_procs(run)
    live = live_records(procs)
    net = procs["meta"].get("net")
    if not live:
        if net:
            netns.destroy(net)
        raise UserError(f"nothing is running: the fleet in {run} is down already", 1)
    robots = [p for p in live if p["kind"] == "robot"]
    sims = [p for p in live if p["kind"] == "sim"]
    mons = [p for p in live if p["kind"] == "monitor"]
    mcaps = [p for p in live if p["kind"] == "mcap"]
    others = [p for p in live if p["kind"] not in ("robot", "sim", "monitor", "mcap")]
    # robots first (they command zero while the sim still runs), then the sim, whose stop the monitor sees
    left = stop(robots, 3.0) + stop(sims, 5.0)
    report_ok = True
    for mon in mons:
        report_ok = wait_for_monitor(run, mon, args.force) and report_ok
    left += stop(others, 3.0) + stop_recordings(run, mcaps) + [m for m in mons if state_of(m) in LIVE]
    if net:
        left_ns = netns.destroy(net)
        if left_ns:
            print(f"picket down: could not delete namespaces {left_ns}", file=sys.stderr)
            return 1
    if left:
        print(f"picket down: could not stop {[p['name'] for p in left]}", file=sys.stderr)
        return 1
    log_event(run, {"fault": "down", "action": "heal"})
    if mons and not report_ok:
        print(f"picket down: fleet in {run} is down ({len(live)} processes stopped); the monitor's report is "
              "incomplete", file=sys.stderr)
        return 1
    print(f"picket: fleet in {run} is down ({len(live)} processes stopped)"
          + (f"; report {os.path.join(run, 'report.md')}" if mons else ""))
    return 0


def recording_closed(path):
    """True when an MCAP file ends with its footer and closing magic (its recorder closed it)"""
    try:
        with open(path, "rb") as f:
            f.seek(-8, os.SEEK_END)
            return f.read(8) == b"\x89MCAP0\r\n"
    except OSError:
        return False


def stop_recordings(run, recs, out=sys.stdout):
    """stops picket-record processes (TERM: they write the summary and footer and read the file back) and
    says for each whether its file is closed; the processes still running afterwards"""
    left = stop(recs, 20.0)
    for r in recs:
        path = r["argv"][2]
        if recording_closed(path):
            print(f"picket: recording {path} closed (footer written, metadata.yaml beside it)", file=out)
        else:
            print(f"picket: recording {path} was not closed cleanly: readable up to its last complete chunk "
                  f"(see {r['log']})", file=sys.stderr)
    return left


def cmd_record(args):
    run = current_run()
    procs = load_procs(run)
    if not fleet_is_live(run):
        raise UserError(f"nothing is running: the fleet in {run} is down", 1)
    live = [p for p in live_records(procs) if p["kind"] == "mcap"]
    if live:
        raise UserError(f"the fleet is already being recorded to {live[0]['argv'][2]}", 1)
    rec = fleet.start_mcap_recorder(run, procs, ros2=args.ros2)
    path = rec["argv"][2]
    # done only once the recorder runs and its file has the MCAP header on disk
    deadline = time.time() + 10.0
    while time.time() < deadline and state_of(rec) in LIVE:
        try:
            with open(path, "rb") as f:
                if f.read(8) == b"\x89MCAP0\r\n":
                    break
        except OSError:
            pass
        time.sleep(0.1)
    else:
        raise UserError(f"picket-record did not start: see {rec['log']}", 1)
    print(f"picket: recording the fleet to {path} ('picket down' closes it)")
    return 0


def cmd_sim(args):
    run = current_run()
    procs = load_procs(run)
    if not fleet_is_live(run):
        raise UserError(f"nothing is running: the fleet in {run} is down", 1)
    rec, ids, why = fleet.restart_sim(run, procs, "picket sim restart")
    if why:
        raise UserError(f"the simulator restarted (pid {rec['pid']}) but the fleet is not healthy: {why}", 1)
    print(f"picket: simulator restarted (pid {rec['pid']}): the world restarted from the scenario (sim time "
          f"from 0, robots respawned at their start poses); robots {ids} answering again; the monitor sees a "
          "new segment")
    return 0


def cmd_demo(args):
    need_binaries()
    args.scenario = args.scenario or "thesis"
    args.clock = "lockstep" if args.fast else "realtime"
    args.robots = None
    args.rtf = None
    if args.duration == 0:
        raise UserError("--duration 0: a demo needs an end (sim seconds > 0)")
    cmd_up(args)
    run = current_run()
    procs = load_procs(run)
    sim = newest(procs, "sim")
    start = time.time()
    last = 0.0
    try:
        while state_of(sim) in LIVE:
            time.sleep(0.5)
            if time.time() - last >= 5.0:
                last = time.time()
                st = read_status(run)
                if st:
                    print(f"  sim {st.get('sim_time_s', 0):6.1f} / {args.duration:.0f} s   rtf "
                          f"{st.get('rtf', 0):5.2f}   {coverage_text(st)}   "
                          f"robots online {sum(1 for r in st.get('robots', {}).values() if r.get('online'))}",
                          flush=True)
        mon = newest(procs, "monitor")
        stop([p for p in live_records(procs) if p["kind"] == "robot"], 3.0)
        wait_for_monitor(run, mon, force=False)
    except KeyboardInterrupt:
        print("picket: interrupted; stopping the fleet")
    finally:
        teardown(run, procs)
    metrics_path = os.path.join(run, "metrics.json")
    if not os.path.exists(metrics_path):
        print(f"picket: the monitor wrote no metrics; see {os.path.join(run, 'logs')}", file=sys.stderr)
        return 1
    with open(metrics_path) as f:
        m = json.load(f)
    cov = m.get("coverage", {})
    means = dict(cov.get("means", {})) if isinstance(cov, dict) else {}
    means["all_followed"] = cov.get("all_followed") if isinstance(cov, dict) else None
    print(f"\npicket demo: {time.time() - start:.0f} s wall")
    print(f"  collisions {m.get('collisions', {}).get('total', '?')}   {coverage_text({'coverage': means})}   rtf "
          f"{m.get('rtf', float('nan')):.2f}   latency p50 {m.get('latency_ms', {}).get('p50', float('nan')):.2f} "
          f"ms p99 {m.get('latency_ms', {}).get('p99', float('nan')):.2f} ms")
    print(f"  report: {os.path.join(run, 'report.md')}")
    return 0


def main(argv):
    from . import faults, nemesis  # noqa: F401 (their sub-commands)

    ap = argparse.ArgumentParser(prog="picket", description=USAGE, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="command", required=True)

    def add_up_args(p, demo=False):
        p.add_argument("--scenario", default=None if demo else "thesis", help="scenario name or path")
        if not demo:
            p.add_argument("--robots", type=int, help="number of robots (default: the scenario's)")
            p.add_argument("--clock", choices=["realtime", "lockstep"], default="realtime")
            p.add_argument("--rtf", type=float, help="realtime clock: run this many times faster")
            p.add_argument("--netns", action="store_true", help="every process in its own network namespace (root)")
            p.add_argument("--secure", action="store_true",
                           help="DDS Security: a fleet authority, an identity and permissions per process")
            p.add_argument("--protection", choices=["encrypt", "sign", "none"],
                           help="--secure: what topic data gets (default encrypt)")
        p.add_argument("--policy", default=os.environ.get("PICKET_POLICY", "picket"),
                       help="decision policy of every robot")
        p.add_argument("--config", help="robot config YAML passed to every robot")
        p.add_argument("--duration", type=float, default=90.0, help="sim seconds to run (0 = until stopped)")
        p.add_argument("--no-video", action="store_true", help="skip the top-down video")
        p.add_argument("--ros2", action="store_true", help="also start picket-ros2-bridge (ROS_DOMAIN_ID, docs/ROS2.md)")
        p.add_argument("--record", action="store_true", help="record every topic to runs/<run>/run.mcap (picket-record)")

    add_up_args(sub.add_parser("up", help="start a fleet; returns once every process runs"))
    sub.add_parser("status", help="every process of the fleet")
    p = sub.add_parser("add", help="a new robot joins the running fleet")
    p.add_argument("--id", type=int)
    p.add_argument("--pose", help="x,y,yaw_deg")
    for name, h in (("kill", "signal a robot"), ("pause", "SIGSTOP a robot"), ("resume", "continue a robot")):
        p = sub.add_parser(name, help=h)
        p.add_argument("id", type=int)
        if name == "kill":
            p.add_argument("--signal", default="TERM", help="KILL, TERM, STOP or INT")
    p = sub.add_parser("logs", help="the log of a robot id, 'sim', 'monitor' or 'recorder'")
    p.add_argument("id")
    p.add_argument("-n", "--lines", type=int, default=40)
    p = sub.add_parser("down", help="stop everything the fleet started (waits for the monitor's report)")
    p.add_argument("--force", action="store_true", help="kill the monitor if its report takes over 10 s")
    p = sub.add_parser("record", help="record the running fleet to runs/<run>/run.mcap (picket-record)")
    p.add_argument("--ros2", action="store_true", help="also ROS-typed channels (sensor_msgs, nav_msgs, tf)")
    p = sub.add_parser("sim", help="the fleet's simulator: 'picket sim restart'")
    p.add_argument("action", choices=["restart"])
    p = sub.add_parser("demo", help="the thesis scenario, 4 robots, 2 intruders, a report")
    add_up_args(p, demo=True)
    p.add_argument("--fast", action="store_true", help="lockstep, as fast as the machine allows")
    p.set_defaults(netns=False)
    faults.add_parser(sub)
    nemesis.add_parser(sub)

    args = ap.parse_args(argv)
    handler = {"up": cmd_up, "status": cmd_status, "add": cmd_add, "kill": cmd_kill, "pause": cmd_pause,
               "resume": cmd_resume, "logs": cmd_logs, "down": cmd_down, "demo": cmd_demo, "sim": cmd_sim,
               "record": cmd_record,
               "fault": faults.cmd_fault, "nemesis": nemesis.cmd_nemesis}[args.command]
    try:
        return handler(args)
    except UserError as e:
        print(f"picket {args.command}: {e}", file=sys.stderr)
        return e.status
    except KeyboardInterrupt:
        print(f"picket {args.command}: interrupted", file=sys.stderr)
        return 130
