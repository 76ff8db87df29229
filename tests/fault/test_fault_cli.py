#!/usr/bin/env python3
"""picket fault on a fleet in network namespaces (root): loss, partitions both and one way, bandwidth, robot
kill / pause / restart, sim pause / restart, monitor kill, heal; after each, its invariant checked on the
truth record; every fault in faults.jsonl; down removes every namespace. Exit 77 where the kernel refuses
a namespace (naming what it refused)."""

import os
import subprocess
import sys
import time
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "integration", "fleet"))
from cli_harness import Cli, faults_lines  # noqa: E402
from picket_fleet import invariants as inv  # noqa: E402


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
        time.sleep(3)
        rec = self.record()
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
        time.sleep(3)
        self.check(inv.check_answers_after(self.record(), heal, 1))

    def test_5_robot_kill_pause_restart(self):
        rc, out = self.cli("fault", "robot", "kill", "2")
        self.assertEqual(rc, 0, out)
        ev = self.last_event("robot_kill")
        time.sleep(2.5)
        rc, out = self.cli("fault", "robot", "restart", "2")
        self.assertEqual(rc, 0, out)
        heal = self.last_event("robot_restart")
        self.check(inv.check_no_drive(self.record(), ev, heal, 2, self.meta["watchdog_s"]))
        rc, out = self.cli("fault", "robot", "pause", "3")
        self.assertEqual(rc, 0, out)
        ev = self.last_event("robot_pause")
        time.sleep(2.5)
        rc, out = self.cli("resume", "3")
        self.assertEqual(rc, 0, out)
        heal = self.last_event("robot_resume")
        rec = self.record()
        self.check(inv.check_no_drive(rec, ev, heal, 3, self.meta["watchdog_s"]))
        self.check(inv.check_answers_after(rec, heal, 3))

    def test_6_sim_pause_and_restart(self):
        rc, out = self.cli("fault", "sim", "pause")
        self.assertEqual(rc, 0, out)
        time.sleep(3)
        rc, out = self.cli("fault", "sim", "resume")
        self.assertEqual(rc, 0, out)
        heal = self.last_event("sim_resume")
        time.sleep(3)
        rec = self.record()
        for rid in (1, 2, 3):
            self.check(inv.check_answers_after(rec, heal, rid))
        rc, out = self.cli("fault", "sim", "restart")
        self.assertEqual(rc, 0, out)
        ev = self.last_event("sim_restart")
        time.sleep(2.5)
        rec = self.record()
        for rid in (1, 2, 3):
            self.check(inv.check_drives_after_restart(rec, ev, rid))

    def test_7_monitor_kill_then_heal(self):
        rc, out = self.cli("fault", "monitor", "kill")
        self.assertEqual(rc, 0, out)
        time.sleep(0.5)
        rc, out = self.cli("status")
        self.assertRegex(out, r"monitor +- +\d+ dead")
        rc, out = self.cli("fault", "heal")
        self.assertEqual(rc, 0, out)
        kinds = {f["fault"] for f in faults_lines(self.run_dir)}
        for k in ("loss", "partition", "bandwidth", "robot_kill", "robot_restart", "robot_pause", "sim_pause",
                  "sim_resume", "sim_restart", "monitor_kill", "network", "all"):
            self.assertIn(k, kinds)


if __name__ == "__main__":
    why = namespaces_refused()
    if why:
        print(f"SKIP: {why}")
        sys.exit(77)
    unittest.main(verbosity=2)
