#!/usr/bin/env python3
"""unit tests of the command line's value checks (scripts/picket_fleet/checks.py)"""

import math
import os
import sys
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts"))

from picket_fleet import checks  # noqa: E402
from picket_fleet.runs import UserError  # noqa: E402


class Values(unittest.TestCase):
    def test_durations(self):
        for bad in (-5, math.nan, math.inf, 1e9):
            with self.assertRaises(UserError):
                checks.check_duration(bad)
        self.assertEqual(checks.check_duration(0), 0)
        self.assertEqual(checks.check_duration(90), 90)

    def test_rtf(self):
        for bad in (-1, 0, math.nan, math.inf, 1e6):
            with self.assertRaises(UserError):
                checks.check_rtf(bad)
        self.assertEqual(checks.check_rtf(2.0), 2.0)

    def test_ids_and_counts(self):
        for bad in (-3, 0, 1000):
            with self.assertRaises(UserError):
                checks.check_robot_id(bad)
        with self.assertRaises(UserError):
            checks.check_robot_count(1000)
        with self.assertRaises(UserError):
            checks.check_robot_count(-1)

    def test_poses(self):
        for bad in ("nan,nan,nan", "1,2", "1,2,inf", "a,b,c", "1,2,3,4"):
            with self.assertRaises(UserError):
                checks.parse_pose(bad)
        self.assertEqual(checks.parse_pose("1.5,2,90"), "1.5,2,90")
        with self.assertRaises(UserError):
            checks.check_pose_in_area("50,2,0", [0, 0, 16, 6])
        checks.check_pose_in_area("5,2,0", [0, 0, 16, 6])

    def test_robot_ids(self):
        self.assertEqual(checks.robot_ids_for([1, 2, 3, 4], 6), [1, 2, 3, 4, 5, 6])
        self.assertEqual(checks.robot_ids_for([1, 2, 3, 4], 2), [1, 2])
        self.assertEqual(checks.robot_ids_for([2, 5], 3), [2, 5, 1])
        self.assertEqual(checks.robot_ids_for([1], None), [1])


if __name__ == "__main__":
    unittest.main()
