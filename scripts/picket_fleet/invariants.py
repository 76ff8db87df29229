"""what must hold after each fault, checked on the truth record (pure: frames and fault records in,
verdicts out; no processes, no DDS)

A frame is a truth.jsonl line: {"t", "frame", "robots": {id: [x, y, yaw, speed, online, answered,
watchdog_stopped, session, left, right, frames_dropped, injected_latency_ms, last_answered_frame]}, ...}
(older records end after session or after the wheels); a claim line is {"claim": id, "t", "target", "mode"}. Windows are
the faults.jsonl records of the events (their unix time against the sim's own wall clock in each frame,
with the byte offset where the record stood as a bound), or plain byte offsets; a sim restart (its
clocks start at 0 again) never confuses before and after."""

import json
import math

WATCHDOG_MARGIN_S = 0.2   # the fault's moment is known to one frame (64 ms) plus the injection's own lag
COAST_M = 0.05            # a stopped Pioneer's coasting and contact give-way
ANSWER_WITHIN_S = 2.0
WHEEL_RADIUS_M = 0.0975   # the Pioneer 3-DX's (scenario.hpp kPioneerWheelRadius_m): wheel speeds to m/s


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


LOOKBACK_BYTES = 262144  # how far before a logged offset a frame of the event's moment can be (recorder lag)


def frames_between(record, start_off, end_off=None):
    return [r for o, r in record if "robots" in r and o >= start_off and (end_off is None or o < end_off)]


def _with_epochs(frames):
    """(frame, epoch) pairs: epoch = the unix time of its sim's wall clock 0, the least rx - wall over its
    segment (a sim restart starts the wall clock again); None without rx stamps"""
    segs, cur, last = [], [], None
    for fr in frames:
        if last is not None and fr.get("wall", 0.0) < last:
            segs.append(cur)
            cur = []
        cur.append(fr)
        last = fr.get("wall", 0.0)
    segs.append(cur)
    out = []
    for seg in segs:
        es = [fr["rx"] - fr["wall"] for fr in seg if "rx" in fr and "wall" in fr]
        e = min(es) if es else None
        out += [(fr, e) for fr in seg]
    return out


def covered_s(record, since):
    """how many seconds after event `since` the sim had published the newest frame of `record`: by the sim's
    own clock (its segment's epoch, from the frames the recorder wrote on time) against the event's unix
    time; without rx stamps, the sim time the frames after the event span (a restart's jump back not counted)"""
    frames = [r for _, r in record if "robots" in r]
    if not frames:
        return 0.0
    fr, e = _with_epochs(frames)[-1]
    if e is not None:
        return e + fr["wall"] - since["wall"]
    span, prev = 0.0, None
    for fr in frames_between(record, since["truth_offset"]):
        if prev is not None and fr["t"] > prev:
            span += fr["t"] - prev
        prev = fr["t"]
    return span


def window(record, start, end=None):
    """the frames the sim published between two events (faults.jsonl records, or byte offsets). With
    events, by the sim's own clock against the events' unix times, so a recorder running behind does
    not put frames from before the fault into its window; with offsets, by where the record stood."""
    if isinstance(start, int) and (end is None or isinstance(end, int)):
        return frames_between(record, start, end)
    s_off = start["truth_offset"]
    e_off = None if end is None else end["truth_offset"]
    cand = [r for o, r in record if "robots" in r and o >= s_off - LOOKBACK_BYTES and
            (e_off is None or o < e_off + LOOKBACK_BYTES)]
    pairs = _with_epochs(cand)
    if any(e is None for _, e in pairs):
        return frames_between(record, s_off, e_off)
    return [fr for fr, e in pairs if e + fr["wall"] >= start["wall"] and (end is None or e + fr["wall"] < end["wall"])]


def claims_between(record, start_off, end_off=None):
    return [r for o, r in record if "claim" in r and o >= start_off and (end_off is None or o < end_off)]


def speed_before(record, first, rid, window_s=1.0):
    """the robot's speed in the second before frame `first`: the fastest it moved or was commanded to
    move (a robot accelerating from rest when it lost its brain drives on its last command)"""
    before = []
    for _, r in record:
        if r is first:
            break
        if "robots" in r:
            before.append(r)
    if not before:
        return 0.0
    t_end = before[-1]["t"]
    v = 0.0
    for fr in reversed(before):
        if fr["t"] < t_end - window_s or fr["t"] > t_end:
            break
        row = fr["robots"].get(str(rid))
        if row and row[3] is not None:
            v = max(v, row[3], commanded_speed(row))
    return v


def commanded_speed(row):
    """the forward speed the applied wheel speeds give (0 in records without them)"""
    if len(row) < 10 or row[8] is None:
        return 0.0
    return max(abs(row[8]), abs(row[9])) * WHEEL_RADIUS_M


def touching(frame, rid):
    """the bodies robot `rid` touches in this frame"""
    me = f"robot_{rid}"
    return [b if a == me else a for a, b in frame.get("contacts", []) if me in (a, b)]


def wheels_on(row):
    """the sim applies a non-zero wheel speed (rows recorded with wheel speeds), else None"""
    if len(row) < 10 or row[8] is None:
        return None
    return abs(row[8]) + abs(row[9]) > 0.05


def check_no_drive(record, start, end, rid, watchdog_s):
    """a robot without brain, link or fresh frames drives at most its speed x the watchdog: the path it
    covers in frames where nothing touches it (a stopped robot pushed by an intruder is not driving)"""
    frames = window(record, start, end)
    pos = [fr for fr in frames if str(rid) in fr["robots"] and fr["robots"][str(rid)][0] is not None]
    if len(pos) < 2:
        return {"check": "no drive without brain", "robot": rid, "ok": None, "detail": "no frames in the window"}
    row0 = pos[0]["robots"][str(rid)]
    v = max(speed_before(record, frames[0], rid), row0[3] or 0.0, commanded_speed(row0))
    limit = v * (watchdog_s + WATCHDOG_MARGIN_S) + COAST_M
    driven = pushed = wheel_s = 0.0
    pushers = set()
    for prev, fr in zip(pos, pos[1:]):
        if fr["t"] < prev["t"]:  # the sim restarted inside the window: a new world
            break
        a, b = prev["robots"][str(rid)], fr["robots"][str(rid)]
        step = math.hypot(b[0] - a[0], b[1] - a[1])
        by = touching(fr, rid)
        if by:
            pushed += step
            pushers.update(by)
        else:
            driven += step
        if wheels_on(b):
            wheel_s += fr["t"] - prev["t"]
    answered = pos[-1]["robots"][str(rid)][5] - pos[0]["robots"][str(rid)][5]
    detail = (f"drove {driven:.3f} m, limit {limit:.3f} m (speed {v:.2f} m/s x ({watchdog_s:g} + "
              f"{WATCHDOG_MARGIN_S:g}) s + {COAST_M:g} m); wheels on {wheel_s:.2f} s; the sim counted "
              f"{answered} answers in the window")
    if pushers:
        detail += f"; pushed {pushed:.3f} m in contact with {', '.join(sorted(pushers))}"
    return {"check": "no drive without brain", "robot": rid, "ok": driven <= limit, "detail": detail}


IN_FLIGHT_S = 0.2  # answers that passed the sim's input before the cut, still counted just after it


def check_cut(record, start, end, rid, in_flight_s=IN_FLIGHT_S):
    """a partitioned robot's answers do not reach the sim: between the cut (every rule in place) and the
    heal (before the first rule goes), the sim accepts no answer to a frame it published after the cut,
    and none at all later than `in_flight_s` after it (those sent before the cut may still be in the
    sim's socket or reader when the rules go in; nothing sent after can be)"""
    frames = window(record, start, end)
    rows = [(fr, fr["robots"][str(rid)]) for fr in frames if str(rid) in fr["robots"]]
    if len(rows) < 2:
        return {"check": "answers cut", "robot": rid, "ok": None, "detail": "no frames in the window"}
    t0 = rows[0][0]["t"]
    first_frame = rows[0][0]["frame"]
    in_flight = late = post_cut = 0
    prev = rows[0][1][5]
    for fr, row in rows[1:]:
        if fr["t"] < t0:  # a sim restart inside the window: a new world
            break
        grew = row[5] - prev
        prev = row[5]
        if grew <= 0:
            continue
        if len(row) > 12 and row[12] is not None and row[12] >= first_frame:
            post_cut += grew
        elif fr["t"] - t0 <= in_flight_s:
            in_flight += grew
        else:
            late += grew
    span = rows[-1][0]["t"] - t0
    detail = (f"over {span:.2f} s: {in_flight} answers counted within {in_flight_s:g} s of the cut (sent before "
              f"it), {late} later, {post_cut} to frames published after it")
    return {"check": "answers cut", "robot": rid, "ok": late == 0 and post_cut == 0, "detail": detail}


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


def check_answers_after(record, heal, rid, within_s=ANSWER_WITHIN_S, what="answers after heal"):
    frames = window(record, heal)
    dt = first_answer_after(frames, rid)
    return {"check": what, "robot": rid, "ok": dt is not None and dt <= within_s,
            "detail": f"answered again {dt:.2f} s after" if dt is not None else "never answered again"}


def first_drive_after(frames, rid):
    """sim seconds from the first frame until the robot drives again: online, answering (its count grows)
    and its commands applied (the sim's watchdog not holding it); a robot that then stops on purpose
    (at a standoff) still drives under its own brain"""
    t0 = None
    prev = None
    for fr in frames:
        if t0 is None or fr["t"] < t0:
            t0 = fr["t"]
            prev = None
        row = fr["robots"].get(str(rid))
        if not row:
            continue
        if row[4] and not row[6] and prev is not None and row[5] > prev:
            return fr["t"] - t0
        prev = row[5]
    return None


def check_drives_after_restart(record, restart, rid, within_s=ANSWER_WITHIN_S):
    """after a sim restart, the robot drives again within `within_s` of the new sim's first frame"""
    # faults.jsonl records the restart after the old sim stopped and before the new one started:
    # every frame past that offset is the new world's
    seg = window(record, restart)
    dt = first_drive_after(seg, rid)
    rows = [fr["robots"][str(rid)] for fr in seg if str(rid) in fr["robots"]]
    seen = (f" in {len(seg)} frames ({seg[-1]['t'] - seg[0]['t']:.1f} s): online in {sum(1 for r in rows if r[4])}, "
            f"answered {rows[-1][5] - rows[0][5] if rows else 0}, watchdog-stopped in "
            f"{sum(1 for r in rows if r[6])}") if seg else " (no frames of the new sim)"
    return {"check": "drives after sim restart", "robot": rid, "ok": dt is not None and dt <= within_s,
            "detail": f"drove {dt:.2f} s after the new sim's first frame" if dt is not None else "never drove" + seen}


SEARCH_WITHIN_S = 25.0  # a target no teammate saw: found by search (docs/decisions/policy.md, the kill test)
BACKUP_LOOKBACK_S = 2.0  # a teammate that saw the target this long before the kill is its backup follower


def check_followed_again(record, kill_off, rid, within_s=ANSWER_WITHIN_S, search_s=SEARCH_WITHIN_S):
    """the intruder the killed robot followed is claimed by another robot within `within_s` where a
    teammate had it in view in the 2 s before the kill (a backup follower: the policy's 2 s takeover),
    else within `search_s` (nobody saw it: it has to be searched for). Claim lines without 'sees' (older
    records) always get `within_s`. The verdict says which bound applied (bound: "backup", "search" or
    "no_claims"), bound_s its seconds, after_s the takeover's, t_kill the sim time of the killed robot's
    last claim."""
    before = [r for o, r in record if "claim" in r and o < kill_off and r["claim"] == rid]
    target = before[-1]["target"] if before else ""
    if not target:
        return {"check": "intruder followed again", "robot": rid, "ok": None, "bound": None,
                "detail": "the robot followed nothing when killed"}
    t_kill = before[-1]["t"]
    recent = [r for o, r in record if "claim" in r and o < kill_off and r["claim"] != rid and
              t_kill - BACKUP_LOOKBACK_S <= r["t"] <= t_kill]
    backup = sorted({r["claim"] for r in recent if target in r.get("sees", [target]) or r["target"] == target})
    searched = not backup and bool(recent)
    bound = search_s if searched else within_s
    why = (f"teammates {backup} saw it before the kill" if backup else
           "no teammate saw it in the 2 s before the kill: found by search" if recent else "no teammate claims")
    # which bound: "backup" (a teammate saw it: 2 s), "search" (teammates claimed, none saw it: 25 s),
    # "no_claims" (no teammate claimed anything in the 2 s before: nothing to judge by, the strict 2 s)
    name = "backup" if backup else ("search" if searched else "no_claims")
    out = {"check": "intruder followed again", "robot": rid, "bound": name, "bound_s": bound, "t_kill": t_kill}
    for c in claims_between(record, kill_off):
        if c["claim"] != rid and c["target"] == target and c["t"] >= t_kill:
            dt = c["t"] - t_kill
            return dict(out, ok=dt <= bound, after_s=round(dt, 3),
                        detail=f"{target} claimed by robot {c['claim']} {dt:.2f} s after (at most {bound:g} s: {why})")
    return dict(out, ok=False, detail=f"{target} never claimed again ({why})")


def followed_again_bounds(rows):
    """how often each bound of 'intruder followed again' applied over nemesis rows, and its verdicts:
    {"backup" | "search" | "no_claims": {"n", "pass", "fail", "max_s"}}"""
    out = {b: {"n": 0, "pass": 0, "fail": 0, "max_s": None} for b in ("backup", "search", "no_claims")}
    for r in rows:
        for c in r.get("checks") or []:
            if c.get("check") != "intruder followed again" or c.get("bound") not in out:
                continue
            b = out[c["bound"]]
            b["n"] += 1
            b["pass" if c["ok"] else "fail"] += 1
            if c.get("after_s") is not None:
                b["max_s"] = c["after_s"] if b["max_s"] is None else max(b["max_s"], c["after_s"])
    return out


def bounds_text(rows, within_s=ANSWER_WITHIN_S, search_s=SEARCH_WITHIN_S):
    """one markdown paragraph: which bound 'intruder followed again' applied how often"""
    b = followed_again_bounds(rows)

    def part(name, what, s):
        x = b[name]
        worst = f", slowest {x['max_s']:.2f} s" if x["max_s"] is not None else ""
        return f"{x['n']} with the {s:g} s bound ({what}: {x['pass']} passed, {x['fail']} failed{worst})"

    return ("Intruder followed again after a kill: " + part("backup", "a teammate saw the target in the 2 s "
            "before", within_s) + "; " + part("search", "nobody saw it: searched for", search_s) + "; " +
            part("no_claims", "no teammate claimed anything in the 2 s before", within_s) + ".\n")


MONITOR_TAIL_S = 8.0  # the monitor writes its partial record every 5 s of sim time, at most every 2 s wall


def check_monitor_crash(before, after, kill_wall, written_wall, tail_s=MONITOR_TAIL_S):
    """nothing the monitor recorded before a kill -9 is lost: its metrics.json read after the kill parses
    and holds at least what the one read just before it held (frames, sim time, claims, collisions), and
    it was written within `tail_s` before the kill (what it had not written yet is all that is lost).
    before / after: the parsed files (after None when it does not parse); written_wall: its mtime"""
    if before is None:
        return {"check": "monitor crash loses nothing recorded", "robot": "-", "ok": None,
                "detail": "the monitor had recorded nothing before the kill"}
    if after is None:
        return {"check": "monitor crash loses nothing recorded", "robot": "-", "ok": False,
                "detail": "metrics.json does not parse after the kill"}

    def value(m, key):
        """metrics.json's counts: frames, sim_time_s.last_s, claims.received, collisions.total, events.total"""
        v = m.get(key, 0)
        if isinstance(v, dict):
            v = v.get({"sim_time_s": "last_s", "claims": "received"}.get(key, "total"), 0)
        return v if isinstance(v, (int, float)) else 0

    keys = ("frames", "sim_time_s", "claims", "collisions", "events")
    lost = [f"{k} {value(before, k)} -> {value(after, k)}" for k in keys if value(after, k) < value(before, k)]
    age = kill_wall - written_wall
    ok = not lost and age <= tail_s
    detail = (f"metrics.json after the kill: {value(after, 'frames')} frames, {value(after, 'sim_time_s'):.1f} s sim, "
              f"{value(after, 'claims')} claims (just before it: {value(before, 'frames')} frames), written "
              f"{age:.1f} s before the kill (at most {tail_s:g})")
    if lost:
        detail += "; lost: " + ", ".join(lost)
    return {"check": "monitor crash loses nothing recorded", "robot": "-", "ok": ok, "detail": detail}


def verdict_table(rows):
    """markdown table of nemesis rows: {n, t, fault, targets, checks: [...]}"""
    out = ["| # | sim t (s) | fault | targets | check | robot | verdict | bound | measured |",
           "|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        checks = r.get("checks") or [{"check": "-", "robot": "-", "ok": None, "detail": "no invariant applies"}]
        for c in checks:
            v = "PASS" if c["ok"] else ("n/a" if c["ok"] is None else "**FAIL**")
            t = f"{r['t']:.1f}" if isinstance(r.get("t"), (int, float)) else "-"
            bound = f"{c['bound']} {c['bound_s']:g} s" if c.get("bound") and c.get("bound_s") else "-"
            out.append(f"| {r['n']} | {t} | {r['fault']} | {r['targets']} | {c['check']} | {c['robot']} | {v} | "
                       f"{bound} | {c['detail']} |")
    return "\n".join(out) + "\n"


def check_disk_full(record, fill, heal, metrics_before, metrics_after, status_after, alive):
    """a full disk crashes nothing and loses only what could not be written: every process still
    alive (`alive`: name -> bool); the truth record's hole is marked ({"lost": ...} line after the heal)
    and the frames around it show the sim stepping and every robot answering through it (frame numbers
    and answered counts grew across the hole); the monitor's metrics.json still parsed while full
    (metrics_before: read before the fill; metrics_after: after the heal, counting at least the frames
    before plus those of the hole: they were kept in memory), and its status says its writes failed and
    work again"""
    problems, seen = [], []
    dead = sorted(n for n, ok in alive.items() if not ok)
    if dead:
        problems.append(f"dead: {', '.join(dead)}")
    lost = [r["lost"] for o, r in record if "lost" in r and o >= fill["truth_offset"]]
    frames = [r for o, r in record if "robots" in r]
    before = [fr for fr in frames if fr.get("rx", 0) < fill["wall"]]
    after = window(record, heal) if frames else []
    if not lost:
        problems.append("no 'lost' mark in the truth record")
    else:
        seen.append(f"truth record: {sum(x['frames'] for x in lost)} frames lost (sim {lost[0]['from_t']:.1f}-"
                    f"{lost[-1]['to_t']:.1f} s, {lost[0]['error']})")
    if before and after:
        b, a = before[-1], after[0]
        seen.append(f"sim frames {b['frame']} -> {a['frame']} across the hole")
        if a["frame"] <= b["frame"]:
            problems.append("the sim did not step through the full disk")
        stalled = [k for k, row in b["robots"].items() if k in a["robots"] and a["robots"][k][5] <= row[5]]
        if stalled:
            problems.append(f"robots {stalled} answered nothing through it")
    else:
        problems.append("no frames before the fill or after the heal")
    if metrics_before is None or metrics_after is None:
        problems.append("metrics.json did not parse " + ("while full" if metrics_before is None else "after"))
    else:
        hole = sum(x["frames"] for x in lost)
        fb, fa = metrics_before.get("frames", 0), metrics_after.get("frames", 0)
        seen.append(f"monitor frames {fb} -> {fa}")
        if fa < fb + hole:
            problems.append(f"the monitor counts {fa} frames, fewer than {fb} + the {hole} of the hole")
    w = (status_after or {}).get("writes")
    if not w or not w.get("failures") or w.get("failing"):
        problems.append(f"the monitor's status does not say its writes failed and work again: {w}")
    else:
        seen.append(f"monitor: {w['failures']} writes failed ({', '.join(f'{k} {v}' for k, v in w['by_file'].items())})")
    return {"check": "disk full loses only what it could not write", "robot": "all", "ok": not problems,
            "detail": "; ".join(seen + problems)}
