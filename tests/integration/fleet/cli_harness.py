"""runs scripts/picket in a temporary runs folder and cleans up whatever happens (used by the fleet
command-line tests here and the fault tests in tests/fault)"""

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


class Cli:
    def __init__(self, name):
        self.runs = tempfile.mkdtemp(prefix=f"picket-{name}-")
        self.env = dict(os.environ, PICKET_RUNS_DIR=self.runs, PICKET_BUILD_DIR=BUILD,
                        CYCLONEDDS_URI="file://" + os.path.join(SOURCE, "idl", "cyclonedds-loopback.xml"))
        self.env.pop("PICKET_DDS_TAG", None)

    def __call__(self, *args, env=None, timeout=180):
        """(exit status, stdout + stderr) of `picket ARGS`"""
        e = dict(self.env, **(env or {}))
        p = subprocess.run(["bash", os.path.join(SOURCE, "scripts", "picket")] + [str(a) for a in args],
                           capture_output=True, text=True, env=e, timeout=timeout)
        out = p.stdout + p.stderr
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
