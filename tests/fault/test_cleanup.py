#!/usr/bin/env python3
"""a fault test stopped mid-run leaves nothing: SIGTERM (ctest's TIMEOUT on some versions, ^C) to a test
holding a fleet in namespaces: its harness stops the fleet and deletes the namespaces; SIGKILL (no
handler can run): `picket down --force` deletes the dead fleet's namespaces. Exit 77 where the kernel
refuses a namespace."""

import os
import signal
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "integration", "fleet"))
sys.path.insert(0, HERE)
from cli_harness import Cli  # noqa: E402
from test_fault_cli import namespaces_refused  # noqa: E402
from picket_fleet import netns  # noqa: E402

CHILD = """
import sys, time
sys.path.insert(0, {harness!r})
from cli_harness import Cli
cli = Cli("cleanup-child")
rc, out = cli("up", "--netns", "--scenario", "open_field", "--robots", "2", "--duration", "0", "--no-video",
              timeout=240)
print("UP" if rc == 0 else "UP FAILED " + out, flush=True)
time.sleep(600)
"""


CHILDREN = []


def ours():
    return {n for n in netns.existing_namespaces() if netns.FLEET_NS.match(n)}


def start_child():
    before = ours()
    p = subprocess.Popen([sys.executable, "-c", CHILD.format(harness=os.path.join(HERE, "..", "integration", "fleet"))],
                         stdout=subprocess.PIPE, text=True)
    CHILDREN.append(p)
    line = ""
    while not line.startswith("UP"):  # the harness echoes the command and its output first
        line = p.stdout.readline()
        assert line, "the child test ended before its fleet was up"
    assert line.strip() == "UP", line
    made = ours() - before
    assert made, "the child's fleet made no namespaces"
    return p, made


def main():
    why = namespaces_refused()
    if why:
        print(f"SKIP: {why}")
        return 77
    # SIGTERM: the harness's handler cleans up
    p, made = start_child()
    p.send_signal(signal.SIGTERM)
    p.wait(timeout=60)
    left = made & ours()
    print(f"SIGTERM: exit {p.returncode}; namespaces made {sorted(made)}, left {sorted(left)}")
    assert not left, left
    # SIGKILL: nothing runs in the child; its fleet's processes are killed here (as ctest would leave
    # them to die with their lease), then down --force finds the empty namespaces
    p, made = start_child()
    p.kill()
    p.wait(timeout=30)
    for ns in made:
        pids = subprocess.run(["ip", "netns", "pids", ns], capture_output=True, text=True).stdout.split()
        for pid in pids:
            try:
                os.kill(int(pid), signal.SIGKILL)
            except ProcessLookupError:
                pass
    time.sleep(4)
    assert made <= ours(), "the namespaces were there after SIGKILL"
    cli = Cli("cleanup")
    try:
        rc, out = cli("down", "--force", env={"PICKET_STRAY_NS_AGE_S": "3"})
    finally:
        cli.cleanup()
    left = made & ours()
    print(f"SIGKILL, then picket down --force: namespaces made {sorted(made)}, left {sorted(left)}")
    assert not left, left
    assert "removed stray namespace" in out, out
    print("PASS")
    return 0


if __name__ == "__main__":
    try:
        rc = main()
    finally:
        for c in CHILDREN:  # a failed check here must not leave a child test (and its fleet) running
            if c.poll() is None:
                c.terminate()
                c.wait(timeout=60)
    sys.exit(rc)
