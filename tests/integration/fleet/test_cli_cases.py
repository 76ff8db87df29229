#!/usr/bin/env python3
"""the fleet command line tells the truth: every bad value refused before anything starts (one line, no
traceback, no run folder), a fleet that cannot start stopped again with the failing process's reason,
a tag in use refused, down twice, a sim restart seen by status and the truth record"""

import os
import re
import stat
import sys
import tempfile
import time
import unittest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from cli_harness import BUILD, Cli, SOURCE, faults_lines, truth_lines  # noqa: E402


def one_line_error(test, rc, out, pattern, status=2):
    test.assertEqual(rc, status, out)
    test.assertNotIn("Traceback", out)
    lines = [ln for ln in out.splitlines() if ln.strip()]
    test.assertEqual(len(lines), 1, out)
    test.assertRegex(lines[0], pattern)


class Refusals(unittest.TestCase):
    """bad values: nothing starts, no run folder, one clear line"""

    @classmethod
    def setUpClass(cls):
        cls.cli = Cli("refusals")

    @classmethod
    def tearDownClass(cls):
        cls.cli.cleanup()

    def refused(self, args, pattern, status=2):
        rc, out = self.cli(*args)
        one_line_error(self, rc, out, pattern, status)
        self.assertEqual(self.cli.run_folders(), [], "a refused command left a run folder")

    def test_bad_up_values(self):
        self.refused(["up", "--duration", "-5"], r"--duration -5")
        self.refused(["up", "--duration", "nan"], r"--duration nan")
        self.refused(["up", "--rtf", "-1"], r"--rtf -1")
        self.refused(["up", "--rtf", "0"], r"--rtf 0")
        self.refused(["up", "--robots", "1000"], r"--robots 1000: expected 0\.\.64")
        self.refused(["up", "--robots", "-1"], r"--robots -1")

    def test_robots_that_do_not_fit(self):
        # corridor.yaml: one robot pose and one spawn point
        self.refused(["up", "--scenario", "corridor", "--robots", "20"], r"scenario corridor fits 2 robots")

    def test_bad_policy_and_config(self):
        self.refused(["up", "--policy", "nope"], r"--policy 'nope': .*known: .*thesis")
        with tempfile.NamedTemporaryFile("w", suffix=".yaml", delete=False) as f:
            f.write("this: [is not: a robot config\n")
        try:
            self.refused(["up", "--config", f.name], r"--config .*")
        finally:
            os.unlink(f.name)
        self.refused(["up", "--config", "/nonexistent.yaml"], r"--config '/nonexistent.yaml': no such file")

    def test_bad_scenario(self):
        with tempfile.NamedTemporaryFile("w", suffix=".yaml", delete=False) as f:
            f.write("name: broken\narena:\n  size: [-4, 6]\n")
        try:
            rc, out = self.cli("up", "--scenario", f.name)
            one_line_error(self, rc, out, re.escape(f.name) + r":\d+:")
            self.assertEqual(self.cli.run_folders(), [])
        finally:
            os.unlink(f.name)
        self.refused(["up", "--scenario", "no_such_world"], r"scenario 'no_such_world' not found")

    def test_bad_add_values(self):
        self.refused(["add", "--id", "-3"], r"--id -3: robot ids are 1\.\.999")
        self.refused(["add", "--id", "0"], r"--id 0")
        self.refused(["add", "--pose", "nan,nan,nan"], r"--pose 'nan,nan,nan': expected x,y,yaw_deg")
        self.refused(["add", "--pose", "1,2"], r"--pose '1,2'")

    def test_commands_without_a_fleet(self):
        self.refused(["down"], r"no fleet is running", status=1)
        self.refused(["sim", "restart"], r"no fleet is running", status=1)

    def test_netns_without_root(self):
        if os.geteuid() == 0:
            self.skipTest("running as root: --netns is allowed")
        self.refused(["up", "--netns"], r"--netns needs root")


class Fleets(unittest.TestCase):
    """real fleets on loopback"""

    def setUp(self):
        self.cli = Cli("fleet")

    def tearDown(self):
        self.cli.cleanup()

    def test_a_fleet_that_cannot_start_is_stopped_with_the_reason(self):
        # a robot binary that dies at start-up (a bin folder with the real sim, monitor and probe)
        fake = tempfile.mkdtemp(prefix="picket-fakebin-")
        os.makedirs(os.path.join(fake, "bin"))
        for b in ("picket-sim", "picket-monitor", "picket-probe"):
            os.symlink(os.path.join(BUILD, "bin", b), os.path.join(fake, "bin", b))
        robot = os.path.join(fake, "bin", "picket-robot")
        with open(robot, "w") as f:
            # named picket-robot in /proc (exec -a), as the real one would be
            f.write("#!/bin/bash\nexec -a \"$0\" /bin/bash -c \"echo '[2026-01-01 00:00:00.000] [picket-robot 1] "
                    "[error] cannot open the camera'; sleep 0.5; exit 1\"\n")
        os.chmod(robot, os.stat(robot).st_mode | stat.S_IEXEC)
        rc, out = self.cli("up", "--scenario", "corridor", "--duration", "0", "--no-video",
                           env={"PICKET_BUILD_DIR": fake})
        self.assertEqual(rc, 1, out)
        self.assertIn("robot-1 exited: cannot open the camera", out)
        self.assertIn("stopped everything", out)
        procs = self.cli.procs()
        from picket_fleet.runs import proc_state
        self.assertTrue(all(proc_state(p["pid"], p["binary"]) in ("dead", "zombie") for p in procs["processes"]),
                        procs["processes"])
        # nothing is running: down says so, non-zero
        rc, out = self.cli("down")
        self.assertEqual(rc, 1, out)
        self.assertIn("nothing is running", out)

    def test_a_fleet_not_healthy_in_time_is_stopped(self):
        rc, out = self.cli("up", "--scenario", "corridor", "--duration", "0", "--no-video",
                           env={"PICKET_HEALTH_TIMEOUT": "0.3"})
        self.assertEqual(rc, 1, out)
        self.assertRegex(out, r"did not come up: .*within 0 s")
        procs = self.cli.procs()
        from picket_fleet.runs import proc_state
        self.assertTrue(all(proc_state(p["pid"], p["binary"]) in ("dead", "zombie") for p in procs["processes"]))

    def test_up_healthy_tag_in_use_sim_restart_down_twice(self):
        tag = f"cli-test-{os.getpid()}"
        rc, out = self.cli("up", "--scenario", "corridor", "--duration", "0", "--no-video",
                           env={"PICKET_DDS_TAG": tag})
        self.assertEqual(rc, 0, out)
        self.assertIn("every robot answering", out)
        run = self.cli.current()
        frames = [ln for ln in truth_lines(run) if "robots" in ln]
        self.assertTrue(frames and frames[-1]["robots"]["1"][4], "robot 1 online in the truth record")

        # a second fleet on the same tag: refused, from our own records and from DDS (another runs folder)
        rc, out = self.cli("up", "--scenario", "corridor", env={"PICKET_DDS_TAG": tag})
        self.assertEqual(rc, 2, out)
        self.assertIn("already up", out)
        other = Cli("other")
        try:
            rc, out = other("up", "--scenario", "corridor", env={"PICKET_DDS_TAG": tag})
            one_line_error(self, rc, out, rf"PICKET_DDS_TAG={tag} is in use: a simulator is publishing")
            self.assertEqual(other.run_folders(), [])
        finally:
            other.cleanup()

        # add: a bad id refused, a good one spawned and answering when add returns
        rc, out = self.cli("add", "--id", "1")
        self.assertEqual(rc, 2, out)
        self.assertIn("already running", out)
        rc, out = self.cli("add", "--id", "7")
        self.assertEqual(rc, 0, out)
        self.assertIn("robot 7 started", out)
        # sim restart: the world restarts, robots answer the new sim, status and the records show it
        rc, out = self.cli("sim", "restart")
        self.assertEqual(rc, 0, out)
        self.assertIn("world restarted", out)
        self.assertIn("robots [1, 7] answering again", out)
        rc, out = self.cli("status")
        self.assertIn("sim restarted 1x", out)
        ev = [f for f in faults_lines(run) if f["fault"] == "sim_restart"]
        self.assertEqual(len(ev), 1)
        with open(os.path.join(run, "truth.jsonl"), "rb") as f:
            f.seek(ev[0]["truth_offset"])
            after = [ln for ln in f.read().decode().splitlines() if '"robots"' in ln]
        import json
        self.assertLess(json.loads(after[0])["t"], 1.0, "the new sim's clock starts again")

        rc, out = self.cli("down")
        self.assertEqual(rc, 0, out)
        rc, out = self.cli("down")
        self.assertEqual(rc, 1, out)
        self.assertIn("nothing is running", out)


if __name__ == "__main__":
    unittest.main(verbosity=2)
