#!/usr/bin/env python3
"""unit tests of the fleet's health waits (scripts/picket_fleet/health.py) and process starts (runs.py)"""

import os
import shutil
import sys
import tempfile
import time
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts"))

from picket_fleet import runs  # noqa: E402
from picket_fleet.health import NewSimFrames  # noqa: E402


def numbers(last, seq):
    f = NewSimFrames(last)
    return [n for n in seq if f.keep({"frame": n})]


class NewSim(unittest.TestCase):
    def test_old_frames_arriving_late_are_dropped(self):
        # the record ended at the old sim's frame 40; the recorder still delivers 41..43, then the new sim's
        self.assertEqual(numbers(40, [41, 42, 43, 0, 1, 2]), [0, 1, 2])

    def test_new_sim_first_in_line(self):
        self.assertEqual(numbers(40, [0, 1, 2]), [0, 1, 2])
        # the old sim had only published frame 0 before it stopped
        self.assertEqual(numbers(0, [0, 1]), [0, 1])

    def test_new_sim_frame_0_missed(self):
        self.assertEqual(numbers(40, [41, 3, 4]), [3, 4])

    def test_only_old_frames_count_for_nothing(self):
        self.assertEqual(numbers(40, [41, 42, 43, 44]), [])

    def test_no_earlier_sim(self):
        self.assertEqual(numbers(None, [5, 6]), [5, 6])


class Start(unittest.TestCase):
    def test_a_started_program_is_running_at_once(self):
        # /proc/PID/cmdline is empty for a moment after Popen returns (exec not done): start_process waits
        # that out, so a health check right after never sees a program it just started as dead
        run = tempfile.mkdtemp(prefix="picket-health-test.")
        self.addCleanup(shutil.rmtree, run, True)
        procs = {"meta": {"dds_tag": "unit"}, "processes": []}
        # a program with shared libraries to map (python3) makes the window wide enough to hit often
        prog = [os.path.realpath(sys.executable), "-c", "import time; time.sleep(30)"]
        recs = []
        try:
            for i in range(30):
                rec = runs.start_process(run, procs, f"s{i}", prog, "other")
                recs.append(rec)
                self.assertEqual(runs.state_of(rec), "running")
        finally:
            self.assertEqual(runs.stop(recs, grace_s=2.0), [])

    def test_a_program_that_exits_at_once_is_dead(self):
        run = tempfile.mkdtemp(prefix="picket-health-test.")
        self.addCleanup(shutil.rmtree, run, True)
        procs = {"meta": {"dds_tag": "unit"}, "processes": []}
        rec = runs.start_process(run, procs, "f", [shutil.which("false")], "other")
        self.assertEqual(runs.wait_gone([rec], 5.0), [])
        self.assertEqual(runs.state_of(rec), "dead")

    def test_a_restarted_process_is_judged_by_its_own_lines(self):
        # a restarted sim appends to the log of the one it replaces: the reason it failed must come from its
        # own lines, never from the error its predecessor logged before it was killed
        run = tempfile.mkdtemp(prefix="picket-health-test.")
        self.addCleanup(shutil.rmtree, run, True)
        procs = {"meta": {"dds_tag": "unit"}, "processes": []}
        sh = shutil.which("sh")
        old = runs.start_process(run, procs, "sim", [sh, "-c", "echo '[t] [sim] [error] old sim: bind failed'"],
                                 "sim")
        self.assertEqual(runs.wait_gone([old], 5.0), [])
        self.assertEqual(runs.failure_reason(old), "old sim: bind failed")
        new = runs.start_process(run, procs, "sim", [sh, "-c", "echo '[t] [sim] [info] stepping'; exit 3"], "sim")
        self.assertEqual(runs.wait_gone([new], 5.0), [])
        self.assertGreater(new["log_offset"], 0)
        self.assertEqual(runs.failure_reason(new), "stepping")
        # a path alone still reads the whole file (the last error in it)
        self.assertEqual(runs.failure_reason(new["log"]), "old sim: bind failed")

    def test_a_process_started_at_a_higher_priority_has_it_in_every_thread(self):
        # the sim runs ahead of its robots: its autogroup (its own session) and each of its threads at `nice`
        if os.geteuid() != 0:
            self.skipTest("raising a priority needs root or CAP_SYS_NICE")
        run = tempfile.mkdtemp(prefix="picket-health-test.")
        self.addCleanup(shutil.rmtree, run, True)
        procs = {"meta": {"dds_tag": "unit"}, "processes": []}
        prog = [os.path.realpath(sys.executable), "-c",
                "import threading, time; threading.Thread(target=time.sleep, args=(30,)).start(); time.sleep(30)"]
        rec = runs.start_process(run, procs, "hi", prog, "other", nice=-3)
        plain = runs.start_process(run, procs, "plain", prog, "other")
        try:
            self.assertEqual(rec["nice"], {"asked": -3, "process": -3, "autogroup": -3})
            self.assertEqual(runs.priority_of(plain["pid"])[0], 0)
            deadline = time.time() + 5
            while time.time() < deadline and len(os.listdir(f"/proc/{rec['pid']}/task")) < 2:
                time.sleep(0.05)
            for tid in os.listdir(f"/proc/{rec['pid']}/task"):
                self.assertEqual(os.getpriority(os.PRIO_PROCESS, int(tid)), -3)
        finally:
            self.assertEqual(runs.stop([rec, plain], grace_s=2.0), [])


if __name__ == "__main__":
    unittest.main()
