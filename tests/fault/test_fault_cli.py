#!/usr/bin/env python3
"""picket fault on a fleet in network namespaces (root): loss, partitions both and one way, bandwidth, robot
kill / pause / restart, sim pause / restart, monitor kill, heal; after each, its invariant checked on the
truth record; every fault in faults.jsonl; down removes every namespace. Exit 77 where the kernel refuses
a namespace (naming what it refused)."""

import json
import os
import subprocess
import sys
import time
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "integration", "fleet"))
from cli_harness import Cli, faults_lines  # noqa: E402
from picket_fleet import invariants as inv  # noqa: E402
from picket_fleet.health import record_covering  # noqa: E402


def namespaces_refused():
    """why this machine cannot make our namespaces, or None"""
    if os.geteuid() != 0:
        return "not root: ip netns add needs CAP_SYS_ADMIN"
    name = f"pkprobe{os.getpid()}"
    p = subprocess.run(["ip", "netns", "add", name], capture_output=True, text=True)
    if p.returncode != 0:
        return f"ip netns add refused: {p.stderr.strip()}"
    try:
        for cmd in (["ip", "-n", name, "link", "add", "br0", "type", "bridge"],
                    ["ip", "netns", "exec", name, "nft", "add", "table", "inet", "picket_probe"],
                    ["ip", "netns", "exec", name, "tc", "qdisc", "add", "dev", "lo", "root", "tbf", "rate", "1mbit",
                     "burst", "32kbit", "latency", "400ms"]):
            p = subprocess.run(cmd, capture_output=True, text=True)
            if p.returncode != 0:
                return f"{' '.join(cmd[3:] if cmd[1] == 'netns' else cmd)} refused: {p.stderr.strip()}"
    finally:
        subprocess.run(["ip", "netns", "del", name], capture_output=True)
    return None


class Faults(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.cli = Cli("faults")
        rc, out = cls.cli("up", "--netns", "--scenario", "open_field", "--robots", "3", "--duration", "0",
                          "--no-video", timeout=240)
        if rc != 0:
            cls.cli.cleanup()
            raise RuntimeError(f"up --netns failed: {out}")
        cls.run_dir = cls.cli.current()
        cls.meta = cls.cli.procs()["meta"]

    @classmethod
    def tearDownClass(cls):
        cls.cli("down", "--force")
        net = cls.meta["net"]
        left = [n for n in subprocess.run(["ip", "netns", "list"], capture_output=True, text=True).stdout.split()
                if n.startswith(f"pk{net['short']}-")]
        cls.cli.cleanup()
        assert not left, f"namespaces left after down: {left}"

    def record(self):
        with open(os.path.join(self.run_dir, "truth.jsonl")) as f:
            return inv.parse_record(f.read())

    def settled(self, event, span_s=inv.ANSWER_WITHIN_S + 0.5):
        """the truth record once the recorder wrote `span_s` past the event (it trails the sim under load)"""
        return record_covering(self.run_dir, event, span_s)

    def last_event(self, fault):
        ev = [f for f in faults_lines(self.run_dir) if f["fault"] == fault]
        self.assertTrue(ev, f"{fault} not in faults.jsonl")
        return ev[-1]

    def check(self, verdict):
        print(f"  {verdict['check']} robot {verdict['robot']}: {verdict['detail']}", flush=True)
        self.assertTrue(verdict["ok"], verdict)

    def answered_fraction(self, start_off, rid):
        frames = inv.frames_between(self.record(), start_off)
        rows = [fr["robots"][str(rid)] for fr in frames if str(rid) in fr["robots"]]
        if len(rows) < 2:
            return 0.0
        return (rows[-1][5] - rows[0][5]) / (len(rows) - 1)

    def test_1_loss(self):
        rc, out = self.cli("fault", "loss", "30", "--robot", "1")
        self.assertEqual(rc, 0, out)
        ev = self.last_event("loss")
        time.sleep(6)
        self.settled(ev, 5.5)
        frac = self.answered_fraction(ev["truth_offset"], 1)
        print(f"  30 % loss both ways: robot 1 answered {frac:.2f} of its frames", flush=True)
        self.assertGreater(frac, 0.3)
        rows = [fr["robots"]["1"] for fr in inv.frames_between(self.record(), ev["truth_offset"])]
        self.assertTrue(all(r[4] for r in rows), "robot 1 stayed online under 30 % loss")
        rc, out = self.cli("fault", "heal")
        self.assertEqual(rc, 0, out)

    def partition_and_heal(self, robot, oneway=None):
        args = ["fault", "partition", "--robots", str(robot), "--for", "3"] + (["--oneway", oneway] if oneway else [])
        rc, out = self.cli(*args)
        self.assertEqual(rc, 0, out)
        ev = self.last_event("partition")
        heal = self.last_event("network")
        rec = self.settled(heal)
        print(f"  heal took {heal['heal_s']:.3f} s (every host's rules removed at once)", flush=True)
        self.check(inv.check_cut(rec, ev, heal, robot))
        self.check(inv.check_no_drive(rec, ev, heal, robot, self.meta["watchdog_s"]))
        self.check(inv.check_answers_after(rec, heal, robot))

    def test_2_partition_both_ways(self):
        self.partition_and_heal(2)

    def test_3_partition_one_way(self):
        self.partition_and_heal(3, "out")
        self.partition_and_heal(3, "in")

    def test_4_bandwidth(self):
        rc, out = self.cli("fault", "bandwidth", "1mbit", "--robot", "1")
        self.assertEqual(rc, 0, out)
        time.sleep(3)
        rc, out = self.cli("fault", "heal")
        self.assertEqual(rc, 0, out)
        heal = self.last_event("network")
        self.check(inv.check_answers_after(self.settled(heal), heal, 1))

    def test_5_robot_kill_pause_restart(self):
        rc, out = self.cli("fault", "robot", "kill", "2")
        self.assertEqual(rc, 0, out)
        ev = self.last_event("robot_kill")
        time.sleep(2.5)
        rc, out = self.cli("fault", "robot", "restart", "2")
        self.assertEqual(rc, 0, out)
        heal = self.last_event("robot_restart")
        self.check(inv.check_no_drive(self.settled(heal, 0.5), ev, heal, 2, self.meta["watchdog_s"]))
        rc, out = self.cli("fault", "robot", "pause", "3")
        self.assertEqual(rc, 0, out)
        ev = self.last_event("robot_pause")
        time.sleep(2.5)
        rc, out = self.cli("resume", "3")
        self.assertEqual(rc, 0, out)
        heal = self.last_event("robot_resume")
        rec = self.settled(heal)
        self.check(inv.check_no_drive(rec, ev, heal, 3, self.meta["watchdog_s"]))
        self.check(inv.check_answers_after(rec, heal, 3))

    def test_6_sim_pause_and_restart(self):
        rc, out = self.cli("fault", "sim", "pause")
        self.assertEqual(rc, 0, out)
        time.sleep(3)
        rc, out = self.cli("fault", "sim", "resume")
        self.assertEqual(rc, 0, out)
        heal = self.last_event("sim_resume")
        rec = self.settled(heal)
        for rid in (1, 2, 3):
            self.check(inv.check_answers_after(rec, heal, rid))
        rc, out = self.cli("fault", "sim", "restart")
        self.assertEqual(rc, 0, out)
        ev = self.last_event("sim_restart")
        rec = self.settled(ev)
        for rid in (1, 2, 3):
            self.check(inv.check_drives_after_restart(rec, ev, rid))

    def metrics(self):
        try:
            with open(os.path.join(self.run_dir, "metrics.json")) as f:
                return json.load(f)
        except (OSError, ValueError):
            return None

    def test_5m_monitor_crash(self):
        # kill -9 the monitor: what it wrote (its partial metrics.json and report.md) stays whole; the
        # truth record (its own recorder) goes on. Before the sim restart: the monitor counts a restarted
        # sim's frames only once their numbers pass the old sim's (a monitor bug, open)
        path = os.path.join(self.run_dir, "metrics.json")
        deadline = time.time() + 10
        while self.metrics() is None and time.time() < deadline:
            time.sleep(0.2)
        before = self.metrics()
        self.assertIsNotNone(before, "the monitor wrote a partial metrics.json")
        rc, out = self.cli("fault", "monitor", "kill")
        self.assertEqual(rc, 0, out)
        ev = self.last_event("monitor_kill")
        time.sleep(1.0)
        rc, out = self.cli("status")
        self.assertRegex(out, r"monitor +- +\d+ dead")
        self.check(inv.check_monitor_crash(before, self.metrics(), ev["wall"], os.path.getmtime(path)))
        with open(os.path.join(self.run_dir, "report.md")) as f:
            self.assertIn("partial", f.read().lower())
        after = inv.window(self.settled(ev, 1.0), ev)
        self.assertGreater(len(after), 5, "the truth record goes on without the monitor")

    def test_7_heal_and_the_fault_log(self):
        rc, out = self.cli("fault", "heal")
        self.assertEqual(rc, 0, out)
        self.assertIn("every network fault removed", out)
        kinds = {f["fault"] for f in faults_lines(self.run_dir)}
        for k in ("loss", "partition", "bandwidth", "robot_kill", "robot_restart", "robot_pause", "sim_pause",
                  "sim_resume", "sim_restart", "monitor_kill", "network", "all"):
            self.assertIn(k, kinds)

    def rows_after(self, event, rid, span_s):
        """robot rid's truth rows of the frames the sim published after the event (by the sim's own clock,
        not where the record stood: a recorder running behind writes frames from before the change after
        the event's offset), once the recorder has written `span_s` past it"""
        return [fr["robots"][str(rid)] for fr in inv.window(self.settled(event, span_s), event)
                if str(rid) in fr["robots"]]

    def test_8_sensor_latency_and_frame_drops(self):
        # refused before anything changes
        for args in (["latency", "--ms", "-5"], ["latency", "--ms", "20000"], ["drop-frames", "--pct", "150"],
                     ["drop-frames", "--pct", "nan"], ["latency", "--ms", "100", "--robot", "99"]):
            rc, out = self.cli("fault", *args)
            self.assertEqual(rc, 2, out)
        robot1_log = next(p["log"] for p in reversed(self.cli.procs()["processes"]) if p["name"] == "robot-1")
        log_off = os.path.getsize(robot1_log)
        # the sim sends robot 1's frames 400 ms late: older than the robot's 0.25 s limit, it says so
        rc, out = self.cli("fault", "latency", "--ms", "400", "--robot", "1")
        self.assertEqual(rc, 0, out)
        self.assertIn("the sim applies: latency 1:400 ms", out)
        lat = self.last_event("sensor_latency")
        rc, out = self.cli("fault", "drop-frames", "--pct", "50", "--robot", "2")
        self.assertEqual(rc, 0, out)
        self.assertIn("drop 2:50 %", out)
        drop = self.last_event("sensor_drop")
        time.sleep(4)
        # each event is logged once the sim said it applies the change: every frame it published after that
        # carries it
        r1 = self.rows_after(lat, 1, 3.5)
        self.assertTrue(r1 and all(r[11] == 400 for r in r1), "the truth shows 400 ms on robot 1")
        with open(robot1_log, errors="replace") as f:
            f.seek(log_off)
            self.assertIn("s behind the newest sim time heard", f.read(), "robot 1 noticed its stale frames")
        r2 = self.rows_after(drop, 2, 3.5)
        share = (r2[-1][10] - r2[0][10]) / (len(r2) - 1)
        print(f"  drop-frames 50 %: the sim withheld {share:.2f} of robot 2's frames over {len(r2)} frames",
              flush=True)
        self.assertTrue(0.3 < share < 0.7, share)
        rc, out = self.cli("fault", "heal")
        self.assertEqual(rc, 0, out)
        self.assertIn("sensor faults removed (sim: none)", out)
        heal = self.last_event("sensor")
        r1, r2 = self.rows_after(heal, 1, 2.5), self.rows_after(heal, 2, 2.5)
        self.assertTrue(len(r1) > 10 and all(r[11] == 0 for r in r1), "no latency after the heal")
        self.assertTrue(len(r2) > 10 and r2[-1][10] == r2[0][10], "no frame withheld after the heal")
        self.check(inv.check_answers_after(self.settled(heal), heal, 1))
        with open(os.path.join(self.run_dir, "sensor_faults.txt")) as f:
            self.assertNotIn("latency_ms", f.read())


if __name__ == "__main__":
    why = namespaces_refused()
    if why:
        print(f"SKIP: {why}")
        sys.exit(77)
    unittest.main(verbosity=2)
