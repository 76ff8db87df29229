#!/usr/bin/env python3
"""unit tests of the fault invariants (scripts/picket_fleet/invariants.py) on constructed truth records"""

import json
import os
import sys
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts"))

from picket_fleet import invariants as inv  # noqa: E402


def frame(t, robots):
    """robots: id -> (x, y, speed, online, answered)"""
    return {"t": t, "frame": int(t * 16), "robots": {str(k): [x, y, 0.0, v, on, a, False, 1]
                                                      for k, (x, y, v, on, a) in robots.items()}}


def record(lines):
    text = "\n".join(json.dumps(x) for x in lines) + "\n"
    return text, inv.parse_record(text)


def offset_of(text, index):
    return sum(len(ln.encode()) + 1 for ln in text.split("\n")[:index])


class NoDrive(unittest.TestCase):
    def test_stopping_within_the_watchdog_passes(self):
        # 0.3 m/s until the fault at t=1, then 0.5 s of coasting at that speed, then still
        lines = [frame(0.5 + 0.0625 * i, {1: (0.3 * 0.0625 * i, 0, 0.3, True, i)}) for i in range(8)]
        x = lines[-1]["robots"]["1"][0]
        lines += [frame(1.0 + 0.0625 * i, {1: (x + min(0.0625 * i, 0.5) * 0.3, 0, 0.3, True, 8)}) for i in range(20)]
        text, rec = record(lines)
        r = inv.check_no_drive(rec, offset_of(text, 8), None, 1, 0.5)
        self.assertTrue(r["ok"], r["detail"])

    def test_driving_on_fails(self):
        lines = [frame(0.0625 * i, {1: (0.3 * 0.0625 * i, 0, 0.3, True, i)}) for i in range(48)]
        text, rec = record(lines)
        r = inv.check_no_drive(rec, offset_of(text, 16), None, 1, 0.5)
        self.assertFalse(r["ok"], r["detail"])

    def test_no_frames_is_not_applicable(self):
        text, rec = record([frame(0, {1: (0, 0, 0, True, 0)})])
        self.assertIsNone(inv.check_no_drive(rec, offset_of(text, 1), None, 1, 0.5)["ok"])


class Answers(unittest.TestCase):
    def test_answers_within_two_seconds(self):
        lines = [frame(10 + 0.0625 * i, {2: (0, 0, 0, True, 100 + (i if i > 20 else 0))}) for i in range(40)]
        text, rec = record(lines)
        r = inv.check_answers_after(rec, 0, 2)
        self.assertTrue(r["ok"], r["detail"])
        self.assertIn("1.3", r["detail"])

    def test_too_late_or_never_fails(self):
        late = [frame(10 + 0.0625 * i, {2: (0, 0, 0, True, 100 + (i if i > 40 else 0))}) for i in range(60)]
        self.assertFalse(inv.check_answers_after(record(late)[1], 0, 2)["ok"])
        never = [frame(10 + 0.0625 * i, {2: (0, 0, 0, False, 100)}) for i in range(60)]
        self.assertFalse(inv.check_answers_after(record(never)[1], 0, 2)["ok"])

    def test_drives_after_restart(self):
        lines = [frame(0.0625 * i, {1: (0, 0, 0.2 if i > 10 else 0.0, True, i)}) for i in range(30)]
        self.assertTrue(inv.check_drives_after_restart(record(lines)[1], 0, 1)["ok"])
        still = [frame(0.0625 * i, {1: (0, 0, 0.0, True, i)}) for i in range(60)]
        self.assertFalse(inv.check_drives_after_restart(record(still)[1], 0, 1)["ok"])


class FollowedAgain(unittest.TestCase):
    def test_takeover_within_two_seconds(self):
        lines = [{"claim": 1, "t": 5.0, "target": "blue", "mode": "pursue"}, frame(5.0, {}),
                 {"claim": 2, "t": 5.5, "target": "", "mode": "search"},
                 {"claim": 2, "t": 6.2, "target": "blue", "mode": "pursue"}]
        text, rec = record(lines)
        r = inv.check_followed_again(rec, offset_of(text, 1), 1)
        self.assertTrue(r["ok"], r["detail"])
        self.assertIn("robot 2", r["detail"])

    def test_nobody_takes_over(self):
        lines = [{"claim": 1, "t": 5.0, "target": "blue", "mode": "pursue"},
                 {"claim": 2, "t": 9.0, "target": "blue", "mode": "pursue"}]
        text, rec = record(lines)
        self.assertFalse(inv.check_followed_again(rec, offset_of(text, 1), 1)["ok"])

    def test_following_nothing_is_not_applicable(self):
        text, rec = record([{"claim": 1, "t": 5.0, "target": "", "mode": "search"}])
        self.assertIsNone(inv.check_followed_again(rec, offset_of(text, 1), 1)["ok"])


class Table(unittest.TestCase):
    def test_fail_is_bold(self):
        rows = [{"n": 1, "t": 3.0, "fault": "partition", "targets": [1],
                 "checks": [{"check": "c", "robot": 1, "ok": False, "detail": "d"}]}]
        self.assertIn("**FAIL**", inv.verdict_table(rows))


if __name__ == "__main__":
    unittest.main()
