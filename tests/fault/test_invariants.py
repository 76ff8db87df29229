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

    def test_accelerating_from_rest_drives_on_its_last_command(self):
        # at rest when killed, wheels commanded at 3 rad/s (0.29 m/s): the sim drives on for the watchdog
        lines = []
        for i in range(30):
            x = 0.0 if i < 8 else 0.29 * min(0.0625 * (i - 8), 0.45)
            fr = frame(0.0625 * i, {1: (x, 0, 0.0 if i < 9 else 0.29, True, min(i, 8))})
            fr["robots"]["1"] += [3.0, 3.0] if i < 15 else [0.0, 0.0]
            lines.append(fr)
        text, rec = record(lines)
        r = inv.check_no_drive(rec, offset_of(text, 8), None, 1, 0.5)
        self.assertTrue(r["ok"], r["detail"])

    def test_pushed_is_not_driving(self):
        # stopped at the fault, then an intruder pushes it 0.4 m: every step in contact with "blue"
        lines = [frame(0.0625 * i, {1: (0, 0, 0.0, True, i)}) for i in range(8)]
        for i in range(20):
            fr = frame(0.5 + 0.0625 * i, {1: (0.02 * i, 0, 0.3, True, 8)})
            fr["contacts"] = [["blue", "robot_1"]]
            lines.append(fr)
        text, rec = record(lines)
        r = inv.check_no_drive(rec, offset_of(text, 8), None, 1, 0.5)
        self.assertTrue(r["ok"], r["detail"])
        self.assertIn("pushed 0.380 m in contact with blue", r["detail"])
        for fr in lines[8:]:
            fr["contacts"] = []
        text, rec = record(lines)
        self.assertFalse(inv.check_no_drive(rec, offset_of(text, 8), None, 1, 0.5)["ok"])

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

    def test_held_by_the_watchdog_is_not_driving(self):
        # answering from frame 0, but the sim's watchdog holds it until frame 13 (0.81 s)
        lines = [frame(0.0625 * i, {1: (0, 0, 0.0, True, i)}) for i in range(30)]
        for i, fr in enumerate(lines):
            fr["robots"]["1"][6] = i < 13
        r = inv.check_drives_after_restart(record(lines)[1], 0, 1)
        self.assertTrue(r["ok"], r["detail"])
        self.assertIn("0.81", r["detail"])
        for fr in lines:
            fr["robots"]["1"][6] = True
        self.assertFalse(inv.check_drives_after_restart(record(lines)[1], 0, 1)["ok"])

    def test_drives_after_restart(self):
        lines = [frame(0.0625 * i, {1: (0, 0, 0.2, True, max(0, i - 10))}) for i in range(30)]
        self.assertTrue(inv.check_drives_after_restart(record(lines)[1], 0, 1)["ok"])
        late = [frame(0.0625 * i, {1: (0, 0, 0.0, True, max(0, i - 40))}) for i in range(60)]
        self.assertFalse(inv.check_drives_after_restart(record(late)[1], 0, 1)["ok"])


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

    def test_a_teammate_that_saw_it_has_two_seconds(self):
        lines = [{"claim": 2, "t": 4.5, "target": "", "mode": "search", "sees": ["blue"]},
                 {"claim": 1, "t": 5.0, "target": "blue", "mode": "pursue", "sees": ["blue"]},
                 {"claim": 2, "t": 8.0, "target": "blue", "mode": "pursue", "sees": ["blue"]}]
        text, rec = record(lines)
        r = inv.check_followed_again(rec, offset_of(text, 2), 1)
        self.assertFalse(r["ok"], r["detail"])
        self.assertIn("teammates [2] saw it", r["detail"])

    def test_a_target_nobody_saw_is_searched_for(self):
        lines = [{"claim": 2, "t": 4.5, "target": "", "mode": "search", "sees": []},
                 {"claim": 1, "t": 5.0, "target": "blue", "mode": "pursue", "sees": ["blue"]},
                 {"claim": 2, "t": 9.95, "target": "blue", "mode": "pursue", "sees": ["blue"]}]
        text, rec = record(lines)
        r = inv.check_followed_again(rec, offset_of(text, 2), 1)
        self.assertTrue(r["ok"], r["detail"])
        self.assertIn("found by search", r["detail"])
        late = lines[:2] + [dict(lines[2], t=31.0)]
        text, rec = record(late)
        self.assertFalse(inv.check_followed_again(rec, offset_of(text, 2), 1)["ok"])

    def test_the_verdict_names_its_bound(self):
        saw = [{"claim": 2, "t": 4.5, "target": "", "mode": "search", "sees": ["blue"]},
               {"claim": 1, "t": 5.0, "target": "blue", "mode": "pursue", "sees": ["blue"]},
               {"claim": 2, "t": 6.0, "target": "blue", "mode": "pursue", "sees": ["blue"]}]
        text, rec = record(saw)
        r = inv.check_followed_again(rec, offset_of(text, 2), 1)
        self.assertEqual((r["bound"], r["bound_s"], r["after_s"]), ("backup", 2.0, 1.0))
        unseen = [dict(saw[0], sees=[])] + saw[1:]
        text, rec = record(unseen)
        r = inv.check_followed_again(rec, offset_of(text, 2), 1)
        self.assertEqual((r["bound"], r["bound_s"]), ("search", 25.0))
        text, rec = record(saw[1:])
        r = inv.check_followed_again(rec, offset_of(text, 1), 1)
        self.assertEqual((r["bound"], r["bound_s"]), ("no_claims", 2.0))

    def test_bounds_are_counted_in_the_table(self):
        rows = [{"n": 1, "t": 3.0, "fault": "kill", "targets": [1], "checks": [
                    {"check": "intruder followed again", "robot": 1, "ok": True, "bound": "backup", "bound_s": 2.0,
                     "after_s": 0.8, "detail": "d"}]},
                {"n": 2, "t": 9.0, "fault": "kill", "targets": [2], "checks": [
                    {"check": "intruder followed again", "robot": 2, "ok": True, "bound": "search", "bound_s": 25.0,
                     "after_s": 6.5, "detail": "d"},
                    {"check": "answers after heal", "robot": 2, "ok": True, "detail": "d"}]},
                {"n": 3, "t": 19.0, "fault": "kill", "targets": [3], "checks": [
                    {"check": "intruder followed again", "robot": 3, "ok": False, "bound": "backup", "bound_s": 2.0,
                     "after_s": 2.4, "detail": "d"}]}]
        b = inv.followed_again_bounds(rows)
        self.assertEqual(b["backup"], {"n": 2, "pass": 1, "fail": 1, "max_s": 2.4})
        self.assertEqual(b["search"], {"n": 1, "pass": 1, "fail": 0, "max_s": 6.5})
        self.assertEqual(b["no_claims"]["n"], 0)
        text = inv.bounds_text(rows)
        self.assertIn("2 with the 2 s bound", text)
        self.assertIn("1 with the 25 s bound", text)
        table = inv.verdict_table(rows)
        self.assertIn("| search 25 s |", table)
        self.assertIn("| - |", table)  # a check without a bound

    def test_following_nothing_is_not_applicable(self):
        text, rec = record([{"claim": 1, "t": 5.0, "target": "", "mode": "search"}])
        self.assertIsNone(inv.check_followed_again(rec, offset_of(text, 1), 1)["ok"])


class Window(unittest.TestCase):
    def test_a_lagging_recorder_does_not_move_the_window(self):
        # the sim's wall clock starts at unix 1000; frames every 0.1 s; the recorder wrote frames 0-9 on
        # time, then fell 1 s behind (frames 10-19 arrive 1 s late); the fault happened at unix 1001.5
        lines = []
        for i in range(30):
            fr = frame(0.1 * i, {1: (0.1 * i, 0, 0.3, True, i)})
            fr["wall"] = 0.1 * i
            fr["rx"] = 1000 + 0.1 * i + (1.0 if 10 <= i < 20 else 0.0) + 0.002
            lines.append(fr)
        text, rec = record(lines)
        # the fault was logged when the record stood at frame 15 (written at unix ~1002.5 - 1 late)
        event = {"wall": 1001.5, "truth_offset": offset_of(text, 12)}
        got = inv.window(rec, event)
        self.assertAlmostEqual(got[0]["t"], 1.5)
        self.assertEqual(len(got), 15)
        # with offsets only, frames before the fault are in the window
        self.assertEqual(inv.window(rec, offset_of(text, 12))[0]["t"], 1.2000000000000002)

    def test_a_restarted_sim_has_its_own_epoch(self):
        lines = []
        for i in range(10):
            fr = frame(0.1 * i, {1: (0, 0, 0, True, i)})
            fr["wall"], fr["rx"] = 0.1 * i, 1000 + 0.1 * i
            lines.append(fr)
        for i in range(10):  # the new sim: started at unix 1005
            fr = frame(0.1 * i, {1: (0, 0, 0, True, i)})
            fr["wall"], fr["rx"] = 0.1 * i, 1005 + 0.1 * i
            lines.append(fr)
        text, rec = record(lines)
        got = inv.window(rec, {"wall": 1004.0, "truth_offset": offset_of(text, 10)})
        self.assertEqual(len(got), 10)
        self.assertEqual(got[0]["rx"], 1005)

    def test_covered_counts_what_the_sim_had_published_not_what_arrived(self):
        # frames every 0.1 s from unix 1000; the recorder on time for frames 0-9, then trailing 0.8 s; the
        # event at unix 1001.0: the newest frame recorded (t 1.4) was published 0.4 s after it
        lines = []
        for i in range(15):
            fr = frame(0.1 * i, {1: (0, 0, 0, True, i)})
            fr["wall"], fr["rx"] = 0.1 * i, 1000 + 0.1 * i + (0.8 if i >= 10 else 0.001)
            lines.append(fr)
        text, rec = record(lines)
        event = {"wall": 1001.0, "truth_offset": offset_of(text, 10)}
        self.assertAlmostEqual(inv.covered_s(rec, event), 0.4, places=2)
        self.assertEqual(inv.covered_s([], event), 0.0)
        # without rx stamps: the sim time spanned after the event, a restart's jump back not counted
        text, bare = record([frame(t, {1: (0, 0, 0, True, 0)}) for t in (4.0, 5.0, 5.5, 6.0, 0.0, 0.5)])
        self.assertAlmostEqual(inv.covered_s(bare, {"wall": 0, "truth_offset": offset_of(text, 1)}), 1.5)


def cut_frame(i, answered, last_frame):
    """frame i (16 Hz) of robot 1 with its answered count and the newest frame it answered"""
    fr = frame(0.0625 * i, {1: (0, 0, 0.0, True, answered)})
    fr["frame"] = i
    fr["robots"]["1"] += [0.0, 0.0, 0, 0.0, last_frame]
    return fr


class Cut(unittest.TestCase):
    def test_answers_in_flight_at_the_cut_pass(self):
        # cut at frame 8: two answers (to frames 7 and 8... sent before the cut) counted in the next 0.125 s
        lines = [cut_frame(i, i, i - 1) for i in range(8)]
        lines += [cut_frame(8, 8, 7), cut_frame(9, 9, 7), cut_frame(10, 9, 7)]
        lines += [cut_frame(i, 9, 7) for i in range(11, 40)]
        text, rec = record(lines)
        r = inv.check_cut(rec, offset_of(text, 8), None, 1)
        self.assertTrue(r["ok"], r["detail"])
        self.assertIn("1 answers counted within", r["detail"])

    def test_an_answer_to_a_frame_after_the_cut_fails(self):
        lines = [cut_frame(i, i, i - 1) for i in range(8)]
        lines += [cut_frame(8, 8, 7), cut_frame(9, 9, 8)]  # frame 8 was published after the cut
        lines += [cut_frame(i, 9, 8) for i in range(10, 40)]
        text, rec = record(lines)
        r = inv.check_cut(rec, offset_of(text, 8), None, 1)
        self.assertFalse(r["ok"], r["detail"])
        self.assertIn("1 to frames published after it", r["detail"])

    def test_a_late_answer_fails(self):
        # an answer to an old frame counted 1 s after the cut: held somewhere the cut should have stopped
        lines = [cut_frame(i, i, i - 1) for i in range(8)]
        lines += [cut_frame(i, 8, 7) for i in range(8, 24)] + [cut_frame(24, 9, 7)]
        text, rec = record(lines)
        r = inv.check_cut(rec, offset_of(text, 8), None, 1)
        self.assertFalse(r["ok"], r["detail"])
        self.assertIn("1 later", r["detail"])


class MonitorCrash(unittest.TestCase):
    def test_nothing_lost(self):
        before = {"frames": 100, "sim_time_s": {"first_s": 0, "last_s": 6.4}, "claims": {"received": 30},
                  "collisions": {"total": 0}, "events": {"total": 3}}
        after = dict(before, frames=160, sim_time_s={"first_s": 0, "last_s": 10.2})
        self.assertTrue(inv.check_monitor_crash(before, after, 1000.0, 998.5)["ok"])

    def test_a_torn_or_shrunk_record_fails(self):
        before = {"frames": 100, "sim_time_s": {"last_s": 6.4}, "claims": {"received": 30}}
        self.assertFalse(inv.check_monitor_crash(before, None, 1000.0, 999.0)["ok"])
        r = inv.check_monitor_crash(before, dict(before, frames=90), 1000.0, 999.0)
        self.assertFalse(r["ok"])
        self.assertIn("frames 100 -> 90", r["detail"])

    def test_a_stale_record_fails(self):
        m = {"frames": 100, "sim_time_s": {"last_s": 6.4}}
        self.assertFalse(inv.check_monitor_crash(m, m, 1000.0, 980.0)["ok"])


class Table(unittest.TestCase):
    def test_fail_is_bold(self):
        rows = [{"n": 1, "t": 3.0, "fault": "partition", "targets": [1],
                 "checks": [{"check": "c", "robot": 1, "ok": False, "detail": "d"}]}]
        self.assertIn("**FAIL**", inv.verdict_table(rows))


if __name__ == "__main__":
    unittest.main()
