#!/usr/bin/env python3
"""picket fault disk-full on a fleet whose runs folder is a 16 MB tmpfs this test mounts (root): the sim,
robots, recorder and monitor keep running while no byte can be written; metrics.json keeps what it had;
after the heal the truth record marks its hole, the monitor's status, metrics.json and report.md say
what it could not write, and its metrics count the frames of the hole (kept in memory). Exit 77 where
the kernel refuses the tmpfs mount (naming what it refused)."""

import json
import os
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "integration", "fleet"))
from cli_harness import Cli, faults_lines  # noqa: E402
from picket_fleet import faults, invariants as inv  # noqa: E402
from picket_fleet.health import record_covering  # noqa: E402
from picket_fleet.runs import UserError, proc_state  # noqa: E402

HOLD_S = 6.0


def read_json(path):
    try:
        with open(path) as f:
            return json.load(f)
    except (OSError, ValueError):
        return None


def wait_for(what, fn, timeout_s):
    deadline = time.time() + timeout_s
    while time.time() < deadline:
        v = fn()
        if v:
            return v
        time.sleep(0.2)
    raise AssertionError(f"not within {timeout_s:g} s: {what}")


def main():
    if os.geteuid() != 0:
        print("SKIP: not root: mount -t tmpfs needs CAP_SYS_ADMIN")
        return 77
    cli = Cli("diskfull")
    p = subprocess.run(["mount", "-t", "tmpfs", "-o", "size=16m", "picket-diskfull", cli.runs], capture_output=True,
                       text=True)
    if p.returncode != 0:
        cli.cleanup()
        print(f"SKIP: mount -t tmpfs refused: {p.stderr.strip()}")
        return 77
    try:
        return run(cli)
    finally:
        cli.cleanup()
        subprocess.run(["umount", "-l", cli.runs], capture_output=True)
        os.rmdir(cli.runs) if os.path.isdir(cli.runs) else None


def run(cli):
    rc, out = cli("up", "--scenario", "open_field", "--robots", "3", "--duration", "0", "--no-video", timeout=240)
    assert rc == 0, out
    run_dir = cli.current()
    # refused on a filesystem too large to fill safely (this source tree's, when it is that large)
    st = os.statvfs(HERE)
    if st.f_blocks * st.f_frsize > faults.DISK_MAX_MB * 1e6:
        try:
            faults.disk_full(HERE, cli.procs())
            raise AssertionError(f"disk-full accepted {HERE}'s filesystem")
        except UserError as e:
            assert "refused" in str(e), e
    metrics = os.path.join(run_dir, "metrics.json")
    before = wait_for("a partial metrics.json of 50 frames or more",
                      lambda: (lambda m: m if m and m.get("frames", 0) >= 50 else None)(read_json(metrics)), 40)
    rc, out = cli("fault", "disk-full")
    assert rc == 0, out
    assert "filesystem is full" in out, out
    fill = [f for f in faults_lines(run_dir) if f["fault"] == "disk_full"][-1]
    with open(os.path.join(run_dir, "probe.tmp"), "w") as f:
        try:
            f.write("x" * 65536)
            f.flush()
            raise AssertionError("the disk took 64 KB after disk-full")
        except OSError:
            pass
    time.sleep(HOLD_S)
    rc, out = cli("status")
    print(f"  status while full: exit {rc}")
    while_full = read_json(metrics)
    assert while_full is not None, "metrics.json does not parse while the disk is full"
    assert while_full.get("frames", 0) >= before.get("frames", 0)
    rc, out = cli("fault", "heal")
    assert rc == 0, out
    assert "disk space freed" in out, out
    # this fleet has no namespaces: heal must not claim it removed network faults
    assert "every network fault removed" not in out and "without --netns" in out, out
    heal = [f for f in faults_lines(run_dir) if f["fault"] == "disk"][-1]
    status = wait_for("the monitor's status says its writes work again",
                      lambda: (lambda s: s if s and s.get("writes") and not s["writes"].get("failing") else None)(
                          read_json(os.path.join(run_dir, "status.json"))), 15)
    after = wait_for("a partial metrics.json with its write failures",
                     lambda: (lambda m: m if m and m.get("writes") else None)(read_json(metrics)), 30)
    record = record_covering(run_dir, heal, 2.5)
    procs = cli.procs()["processes"]
    alive = {p["name"]: proc_state(p["pid"], p["binary"]) != "dead" for p in procs}
    v = inv.check_disk_full(record, fill, heal, while_full, after, status, alive)
    print(f"  {v['check']}: {v['detail']}", flush=True)
    assert v["ok"], v
    for rid in (1, 2, 3):
        a = inv.check_answers_after(record, heal, rid)
        print(f"  {a['check']} robot {rid}: {a['detail']}")
        assert a["ok"], a
    with open(os.path.join(run_dir, "report.md")) as f:
        assert "**Writes failed**" in f.read(), "report.md says what the monitor could not write"
    with open(os.path.join(run_dir, "logs", "monitor.log"), errors="replace") as f:
        assert "writing works again" in f.read(), "the monitor's log says its writes work again"
    rc, out = cli("down")
    assert rc == 0, out
    final = read_json(metrics)
    assert final and not final.get("partial") and final["writes"]["failures"] >= 1, final
    print("PASS")
    return 0


if __name__ == "__main__":
    sys.exit(main())
