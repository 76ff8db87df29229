"""runs scripts/picket in a temporary runs folder and cleans up whatever happens (used by the fleet
command-line tests here and the fault tests in tests/fault)"""

import atexit
import glob
import json
import os
import shutil
import signal
import subprocess
import sys
import tempfile

SOURCE = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", ".."))
sys.path.insert(0, os.path.join(SOURCE, "scripts"))
from picket_fleet import netns as _netns  # noqa: E402
from picket_fleet.runs import proc_state  # noqa: E402

BUILD = os.environ.get("PICKET_BUILD_DIR", os.path.join(SOURCE, "build"))

_LIVE = []  # every Cli not cleaned up yet: cleaned at exit and on SIGTERM / SIGINT (ctest's TIMEOUT, ^C)


def _cleanup_all():
    for cli in list(_LIVE):
        cli.cleanup()


def _on_signal(signum, _frame):
    signal.signal(signum, signal.SIG_DFL)
    print(f"cli_harness: {signal.Signals(signum).name}: stopping the fleets and namespaces this test started",
          file=sys.stderr, flush=True)
    _cleanup_all()
    os._exit(128 + signum)


atexit.register(_cleanup_all)
for _sig in (signal.SIGTERM, signal.SIGINT, signal.SIGHUP):
    signal.signal(_sig, _on_signal)


class Cli:
    def __init__(self, name):
        self.runs = tempfile.mkdtemp(prefix=f"picket-{name}-")
        self.env = dict(os.environ, PICKET_RUNS_DIR=self.runs, PICKET_BUILD_DIR=BUILD,
                        CYCLONEDDS_URI="file://" + os.path.join(SOURCE, "idl", "cyclonedds-loopback.xml"))
        self.env.pop("PICKET_DDS_TAG", None)
        self.child = None  # the picket command running now (stopped first by a cleanup)
        _LIVE.append(self)

    def __call__(self, *args, env=None, timeout=180):
        """(exit status, stdout + stderr) of `picket ARGS`"""
        e = dict(self.env, **(env or {}))
        p = subprocess.Popen(["bash", os.path.join(SOURCE, "scripts", "picket")] + [str(a) for a in args],
                             stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=e,
                             start_new_session=True)
        self.child = p
        try:
            stdout, stderr = p.communicate(timeout=timeout)
        except subprocess.TimeoutExpired:
            os.killpg(p.pid, signal.SIGKILL)
            p.communicate()
            raise
        finally:
            self.child = None
        out = stdout + stderr
        sys.stdout.write(f"$ picket {' '.join(str(a) for a in args)}  -> {p.returncode}\n{out}")
        sys.stdout.flush()
        return p.returncode, out

    def run_folders(self):
        return sorted(d for d in glob.glob(os.path.join(self.runs, "*")) if os.path.isdir(d) and
                      not os.path.islink(d))

    def current(self):
        return os.path.realpath(os.path.join(self.runs, "current"))

    def procs(self):
        with open(os.path.join(self.current(), "procs.json")) as f:
            return json.load(f)

    def cleanup(self):
        """kills every process any run folder here recorded, deletes their namespaces, the folder"""
        if self in _LIVE:
            _LIVE.remove(self)
        child = self.child
        if child is not None and child.poll() is None:
            try:
                os.killpg(child.pid, signal.SIGKILL)  # the picket command (a nemesis, an up) first
            except ProcessLookupError:
                pass
        for pj in glob.glob(os.path.join(self.runs, "*", "procs.json")):
            try:
                with open(pj) as f:
                    procs = json.load(f)
            except (OSError, ValueError):
                continue
            for p in procs.get("processes", []):
                if proc_state(p["pid"], p["binary"]) != "dead":
                    try:
                        os.kill(p["pid"], signal.SIGKILL)
                    except ProcessLookupError:
                        pass
            net = procs.get("meta", {}).get("net")
            if net:
                _netns.destroy(net)
        if not os.environ.get("KEEP_TEST_RUNS"):
            shutil.rmtree(self.runs, ignore_errors=True)


def truth_lines(run):
    out = []
    try:
        with open(os.path.join(run, "truth.jsonl")) as f:
            for ln in f:
                try:
                    out.append(json.loads(ln))
                except ValueError:
                    pass
    except OSError:
        pass
    return out


def faults_lines(run):
    try:
        with open(os.path.join(run, "faults.jsonl")) as f:
            return [json.loads(ln) for ln in f if ln.strip()]
    except OSError:
        return []
