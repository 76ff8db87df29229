"""what must hold after each fault, checked on the truth record (pure: frames and fault records in,
verdicts out; no processes, no DDS)

A frame is a truth.jsonl line: {"t", "frame", "robots": {id: [x, y, yaw, speed, online, answered,
watchdog_stopped, session]}, ...}; a claim line is {"claim": id, "t", "target", "mode"}. Windows are
byte offsets into truth.jsonl (faults.jsonl records where the record stood at each event), so a sim
restart (its clock starts at 0 again) never confuses before and after."""

import json
import math

WATCHDOG_MARGIN_S = 0.2   # the fault's moment is known to one frame (64 ms) plus the injection's own lag
COAST_M = 0.05            # a stopped Pioneer's coasting and contact give-way
ANSWER_WITHIN_S = 2.0


def parse_record(text):
    """(offset, line) pairs of a truth.jsonl text; frames and claims"""
    out = []
    off = 0
    for ln in text.split("\n"):
        start = off
        off += len(ln.encode()) + 1
        if not ln.strip():
            continue
        try:
            out.append((start, json.loads(ln)))
        except ValueError:
            continue
    return out


def frames_between(record, start_off, end_off=None):
    return [r for o, r in record if "robots" in r and o >= start_off and (end_off is None or o < end_off)]


def claims_between(record, start_off, end_off=None):
    return [r for o, r in record if "claim" in r and o >= start_off and (end_off is None or o < end_off)]


def speed_before(record, start_off, rid, window_s=1.0):
    """the fastest the robot moved in the second before start_off"""
    before = [r for o, r in record if "robots" in r and o < start_off]
    if not before:
        return 0.0
    t_end = before[-1]["t"]
    v = 0.0
    for fr in reversed(before):
        if fr["t"] < t_end - window_s or fr["t"] > t_end:
            break
        row = fr["robots"].get(str(rid))
        if row and row[3] is not None:
            v = max(v, row[3])
    return v


def check_no_drive(record, start_off, end_off, rid, watchdog_s):
    """a robot without brain, link or fresh frames moves at most its speed x the watchdog"""
    frames = frames_between(record, start_off, end_off)
    pos = [(fr["t"], fr["robots"][str(rid)]) for fr in frames if str(rid) in fr["robots"]
           and fr["robots"][str(rid)][0] is not None]
    if len(pos) < 2:
        return {"check": "no drive without brain", "robot": rid, "ok": None, "detail": "no frames in the window"}
    v = max(speed_before(record, start_off, rid), pos[0][1][3] or 0.0)
    limit = v * (watchdog_s + WATCHDOG_MARGIN_S) + COAST_M
    x0, y0 = pos[0][1][0], pos[0][1][1]
    t0 = pos[0][0]
    moved = 0.0
    for t, row in pos:
        if t < t0:  # the sim restarted inside the window: a new world
            break
        moved = max(moved, math.hypot(row[0] - x0, row[1] - y0))
    return {"check": "no drive without brain", "robot": rid, "ok": moved <= limit,
            "detail": f"moved {moved:.3f} m, limit {limit:.3f} m (speed {v:.2f} m/s x ({watchdog_s:g} + "
                      f"{WATCHDOG_MARGIN_S:g}) s + {COAST_M:g} m)"}


def first_answer_after(frames, rid):
    """sim seconds from the first frame to the first frame in which the robot's answered count grew"""
    prev = None
    t0 = None
    for fr in frames:
        if t0 is None or fr["t"] < t0:
            t0 = fr["t"]
            prev = None
        row = fr["robots"].get(str(rid))
        if row is None:
            continue
        if prev is not None and row[4] and row[5] > prev:
            return fr["t"] - t0
        prev = row[5]
    return None


def check_answers_after(record, heal_off, rid, within_s=ANSWER_WITHIN_S, what="answers after heal"):
    frames = frames_between(record, heal_off)
    dt = first_answer_after(frames, rid)
    return {"check": what, "robot": rid, "ok": dt is not None and dt <= within_s,
            "detail": f"answered again {dt:.2f} s after" if dt is not None else "never answered again"}


def first_drive_after(frames, rid, min_speed=0.02):
    t0 = None
    for fr in frames:
        if t0 is None or fr["t"] < t0:
            t0 = fr["t"]
        row = fr["robots"].get(str(rid))
        if row and row[4] and row[3] is not None and row[3] >= min_speed:
            return fr["t"] - t0
    return None


def check_drives_after_restart(record, restart_off, rid, within_s=ANSWER_WITHIN_S):
    """after a sim restart, the robot drives again within `within_s` of the new sim's first frame"""
    # faults.jsonl records the restart after the old sim stopped and before the new one started:
    # every frame past that offset is the new world's
    seg = frames_between(record, restart_off)
    dt = first_drive_after(seg, rid)
    return {"check": "drives after sim restart", "robot": rid, "ok": dt is not None and dt <= within_s,
            "detail": f"drove {dt:.2f} s after the new sim's first frame" if dt is not None else "never drove"}


def check_followed_again(record, kill_off, rid, within_s=ANSWER_WITHIN_S):
    """the intruder the killed robot followed is claimed by another robot within `within_s`"""
    before = [r for o, r in record if "claim" in r and o < kill_off and r["claim"] == rid]
    target = before[-1]["target"] if before else ""
    if not target:
        return {"check": "intruder followed again", "robot": rid, "ok": None,
                "detail": "the robot followed nothing when killed"}
    t_kill = before[-1]["t"]
    for c in claims_between(record, kill_off):
        if c["claim"] != rid and c["target"] == target and c["t"] >= t_kill:
            dt = c["t"] - t_kill
            return {"check": "intruder followed again", "robot": rid, "ok": dt <= within_s,
                    "detail": f"{target} claimed by robot {c['claim']} {dt:.2f} s after"}
    return {"check": "intruder followed again", "robot": rid, "ok": False, "detail": f"{target} never claimed again"}


def verdict_table(rows):
    """markdown table of nemesis rows: {n, t, fault, targets, checks: [...]}"""
    out = ["| # | sim t (s) | fault | targets | check | robot | verdict | measured |",
           "|---|---|---|---|---|---|---|---|"]
    for r in rows:
        checks = r.get("checks") or [{"check": "-", "robot": "-", "ok": None, "detail": "no invariant applies"}]
        for c in checks:
            v = "PASS" if c["ok"] else ("n/a" if c["ok"] is None else "**FAIL**")
            t = f"{r['t']:.1f}" if isinstance(r.get("t"), (int, float)) else "-"
            out.append(f"| {r['n']} | {t} | {r['fault']} | {r['targets']} | {c['check']} | {c['robot']} | {v} | "
                       f"{c['detail']} |")
    return "\n".join(out) + "\n"
