"""waiting until what a command started is running: the sim stepping and each robot answering frames,
read from the fleet's truth record (truth.jsonl, written by its picket-probe recorder)"""

import json
import os
import re
import time

from . import invariants
from .runs import failure_reason, state_of, LIVE


class TruthTail:
    """reads the frames appended to truth.jsonl since it was opened (or since the start)"""

    def __init__(self, run, from_start=False):
        self.path = os.path.join(run, "truth.jsonl")
        self.offset = 0 if from_start else (os.path.getsize(self.path) if os.path.exists(self.path) else 0)
        self.buf = ""

    def frames(self):
        """the new frame lines (claims skipped), oldest first"""
        try:
            with open(self.path) as f:
                f.seek(self.offset)
                data = f.read()
                self.offset = f.tell()
        except OSError:
            return []
        self.buf += data
        lines = self.buf.split("\n")
        self.buf = lines.pop()
        out = []
        for ln in lines:
            try:
                rec = json.loads(ln)
            except ValueError:
                continue
            if "robots" in rec:
                out.append(rec)
        return out


def record_covering(run, since, span_s, timeout_s=30.0):
    """the parsed truth record once it holds what the sim published up to `span_s` after event `since`
    (a faults.jsonl record): its recorder is a process of its own and trails the sim under load, so a
    check read after a fixed sleep can find its window empty. After `timeout_s` what it holds then."""
    path = os.path.join(run, "truth.jsonl")
    deadline = time.time() + max(timeout_s, span_s)
    while True:
        try:
            with open(path) as f:
                record = invariants.parse_record(f.read())
        except OSError:
            record = []
        if invariants.covered_s(record, since) >= span_s or time.time() >= deadline:
            return record
        time.sleep(0.2)


def last_frame(run):
    """the newest frame of the truth record, or None"""
    path = os.path.join(run, "truth.jsonl")
    try:
        with open(path, "rb") as f:
            f.seek(0, 2)
            size = f.tell()
            f.seek(max(0, size - 262144))
            lines = f.read().decode(errors="replace").split("\n")
    except OSError:
        return None
    for ln in reversed(lines):
        if '"robots"' in ln:
            try:
                return json.loads(ln)
            except ValueError:
                continue
    return None


BODY_RELEASE_S = 5.0  # a killed process's presence lapses with its 1 s lease; the sim then shows the body offline


def wait_body_released(run, robot_id, timeout_s=BODY_RELEASE_S):
    """waits until the truth record shows robot `robot_id`'s body offline: the sim refuses a new process for
    an id whose old process it still sees alive (until its lease lapses). True when it does."""
    deadline = time.time() + timeout_s
    while time.time() < deadline:
        f = last_frame(run)
        row = f["robots"].get(str(robot_id)) if f else None
        if not row or not row[4]:
            return True
        time.sleep(0.05)
    return False


def sim_time_now(run):
    f = last_frame(run)
    return f["t"] if f else None


_SPAWN_FAILED = re.compile(r"event (spawn_failed|duplicate_refused) robot (\d+) (.*)")


def sim_log_refusals(sim_log, offset):
    """robot id -> the sim's reason for refusing it, from the sim log past `offset`"""
    out = {}
    try:
        with open(sim_log, errors="replace") as f:
            f.seek(offset)
            for ln in f:
                m = _SPAWN_FAILED.search(ln)
                if m:
                    out[int(m.group(2))] = f"{m.group(1).replace('_', ' ')}: {m.group(3).strip()}"
    except OSError:
        pass
    return out


def log_size(path):
    try:
        return os.path.getsize(path)
    except OSError:
        return 0


class NewSimFrames:
    """after a sim restart, passes only the new sim's frames: the truth recorder trails the sim under load,
    so frames of the old sim can still arrive after the new one started (a health wait once said a
    restarted fleet was healthy on them while the new sim had published nothing). The sim numbers its
    frames from 0 and the old one's only grow, so the new sim begins at the first frame whose number is
    not above the one before it (or the newest in the record when the wait began)."""

    def __init__(self, last_frame_no):
        self.last = last_frame_no  # None: no earlier sim in the record, every frame is the new one's
        self.reset = last_frame_no is None

    def keep(self, fr):
        n = fr.get("frame")
        if not self.reset and n is not None and self.last is not None and n <= self.last:
            self.reset = True
        if n is not None:
            self.last = n
        return self.reset


PROGRESS_EVERY_S = 5.0  # a wait longer than this says how far it got


def wait_healthy(run, sim_rec, watched, robot_ids, timeout_s, sim_log_offset=0, new_sim_after=None, progress=None):
    """Waits until the sim steps (two frames, later sim time) and every robot in robot_ids is online and
    answers frames (its count grows between two frames read during the wait); `watched` are the records
    that must stay alive. new_sim_after: after a sim restart, the newest frame number of the old sim (the
    record's newest before it started; -1 for none), so only the new sim's frames count (NewSimFrames).
    progress(elapsed_s, stepping, answering_count) is called every few seconds while it waits.
    Returns None when healthy, else the reason (from the failing process's log)."""
    tail = TruthTail(run)
    fresh = NewSimFrames(new_sim_after if new_sim_after is None or new_sim_after >= 0 else None)
    start = time.time()
    deadline = start + timeout_s
    next_progress = start + PROGRESS_EVERY_S
    first_t = None
    stepping = False
    answering = set()
    latest = {}
    prev = {}
    while time.time() < deadline:
        for rec in watched:
            if state_of(rec) not in LIVE:
                what = "the simulator" if rec["kind"] == "sim" else rec["name"]
                return f"{what} exited: {failure_reason(rec)}"
        if sim_rec is not None and state_of(sim_rec) == "stopped":
            return "the simulator is paused (SIGSTOP); 'picket fault sim resume' first"
        for rid, why in sim_log_refusals(sim_rec["log"], sim_log_offset).items() if sim_rec else ():
            if rid in robot_ids:
                return f"the simulator refused robot {rid}: {why}"
        for fr in tail.frames():
            if not fresh.keep(fr):
                continue
            if first_t is None or fr["t"] < first_t:  # a restarted sim's clock starts again
                first_t = fr["t"]
            elif fr["t"] > first_t:
                stepping = True
            for k, row in fr["robots"].items():
                rid = int(k)
                latest[rid] = row
                # online and answering: its count grew from one frame to the next within this wait
                if rid in robot_ids and row[4] and rid in prev and row[5] > prev[rid]:
                    answering.add(rid)
                prev[rid] = row[5]
        if stepping and answering >= set(robot_ids):
            return None
        if progress is not None and time.time() >= next_progress:
            progress(time.time() - start, stepping, len(answering & set(robot_ids)))
            next_progress += PROGRESS_EVERY_S
        time.sleep(0.1)
    if not stepping:
        return (f"the simulator published no advancing frames within {timeout_s:.0f} s "
                f"(its log: {failure_reason(sim_rec)})" if sim_rec else "no frames")
    missing = sorted(set(robot_ids) - answering)
    parts = []
    for rid in missing:
        row = latest.get(rid)
        state = "never seen by the sim" if row is None else ("offline" if not row[4] else f"answered {row[5]}")
        rec = next((r for r in watched if r.get("id") == rid), None)
        log = f"; its log: {failure_reason(rec)}" if rec else ""
        parts.append(f"robot {rid} ({state}{log})")
    return f"not answering frames within {timeout_s:.0f} s: " + ", ".join(parts)


def read_status(run):
    """the monitor's status.json, or {}"""
    try:
        with open(os.path.join(run, "status.json")) as f:
            return json.load(f)
    except (OSError, ValueError):
        return {}
