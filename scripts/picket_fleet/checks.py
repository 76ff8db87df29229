"""limits checked before anything starts: values (pure), and the scenario, policy and config as the
sim's loader and the robot's factory judge them (through picket-probe, which links their code)"""

import json
import math
import os
import subprocess

from .runs import UserError, binary

MAX_ROBOTS = 64        # the most robot processes one fleet starts (2-core machines run out far earlier)
MAX_ROBOT_ID = 999     # robot ids are 1..999
MAX_DURATION_S = 86400.0
MAX_RTF = 100.0


def check_duration(value, what="--duration"):
    """sim seconds to run: finite, > 0, or 0 for 'until stopped'"""
    if value is None or not math.isfinite(value) or value < 0 or value > MAX_DURATION_S:
        raise UserError(f"{what} {value}: expected sim seconds in (0, {MAX_DURATION_S:.0f}] (0 = until stopped)")
    return value


def check_positive_seconds(value, what):
    if value is None or not math.isfinite(value) or value <= 0 or value > MAX_DURATION_S:
        raise UserError(f"{what} {value}: expected seconds > 0")
    return value


def check_rtf(value):
    if value is None:
        return None
    if not math.isfinite(value) or value <= 0 or value > MAX_RTF:
        raise UserError(f"--rtf {value}: expected a real-time factor in (0, {MAX_RTF:g}]")
    return value


def check_robot_count(value):
    if value is None:
        return None
    if value < 0 or value > MAX_ROBOTS:
        raise UserError(f"--robots {value}: expected 0..{MAX_ROBOTS}")
    return value


def check_robot_id(value):
    if value is None:
        return None
    if value < 1 or value > MAX_ROBOT_ID:
        raise UserError(f"--id {value}: robot ids are 1..{MAX_ROBOT_ID}")
    return value


def parse_pose(text):
    """'x,y,yaw_deg' -> the same text, checked: three finite numbers"""
    if text is None:
        return None
    parts = text.split(",")
    try:
        vals = [float(v) for v in parts]
    except ValueError:
        vals = []
    if len(vals) != 3 or not all(math.isfinite(v) for v in vals):
        raise UserError(f"--pose '{text}': expected x,y,yaw_deg (three finite numbers)")
    return text


def check_pose_in_area(pose_text, area):
    """a pose inside the arena's floor (area = [x0, y0, x1, y1] from the probe), else UserError"""
    if pose_text is None or area is None:
        return
    x, y, _ = (float(v) for v in pose_text.split(","))
    if not (area[0] < x < area[2] and area[1] < y < area[3]):
        raise UserError(f"--pose '{pose_text}': ({x:g}, {y:g}) is outside the arena "
                        f"[{area[0]:g}, {area[2]:g}] x [{area[1]:g}, {area[3]:g}]")


def probe(args, timeout_s=60):
    """runs picket-probe ARGS; its one JSON answer (a crash is an answer too)"""
    try:
        p = subprocess.run([binary("picket-probe")] + args, capture_output=True, text=True, timeout=timeout_s)
    except subprocess.TimeoutExpired:
        return {"ok": False, "error": f"picket-probe {' '.join(args)} took over {timeout_s} s"}
    for line in reversed(p.stdout.splitlines()):
        if line.startswith("{"):
            try:
                return json.loads(line)
            except ValueError:
                break
    err = (p.stderr.strip().splitlines() or ["no answer"])[-1]
    return {"ok": False, "error": f"picket-probe {args[0]}: {err}"}


def check_scenario(path, robots_wanted):
    """the loader's verdict on the scenario, and how many robots fit; UserError naming file:line:key"""
    if not os.path.isfile(path):
        raise UserError(f"scenario '{path}' not found")
    ans = probe(["scenario", path, "--robots", str(max(robots_wanted, 1))])
    if not ans.get("ok"):
        where = ans.get("file", path)
        if ans.get("line"):
            where += f":{ans['line']}"
        if ans.get("key"):
            where += f":{ans['key']}"
        msg = ans.get("error", "refused")
        # the loader's message names file:line: key itself
        raise UserError(msg if msg.startswith(ans.get("file", path)) else f"{where}: {msg}")
    return ans


def check_policy(name, config):
    """the robot's own policy factory judges the name and the config file"""
    if config is not None:
        if not os.path.isfile(config):
            raise UserError(f"--config '{config}': no such file")
        config = os.path.abspath(config)
    ans = probe(["policy", name] + (["--config", config] if config else []))
    if not ans.get("ok"):
        err = ans.get("error", "refused")
        known = ", ".join(ans.get("policies", []))
        if config and name in ans.get("policies", []):
            raise UserError(f"--config {config}: {err}")
        raise UserError(f"--policy '{name}': {err}" + (f" (known: {known})" if known and name not in known else ""))
    return config


def robot_ids_for(scenario_ids, count):
    """the ids a fleet of `count` robots gets: the scenario's own first, then the lowest free ones"""
    if count is None:
        return list(scenario_ids)
    free = (i for i in range(1, MAX_ROBOT_ID + 1) if i not in scenario_ids)
    ids = list(scenario_ids)[:count]
    while len(ids) < count:
        ids.append(next(free))
    return ids
