#!/usr/bin/env python3
"""plot_run.py RUN_DIR: draws a picket run's plots from RUN_DIR/timeseries.json (written by
picket-monitor) into RUN_DIR as PNG files:

  trajectories.png        top-down map: arena, obstacles, each robot's path, the intruders' paths
  centering_robot_<id>.png left/right clearance, gap, midpoint and offset in the passage (thesis Fig. 23-26)
  follow_distance.png     distance to the followed intruder over time (thesis Fig. 31)
  coverage.png            cumulative coverage per intruder over time (in view) and detected / followed by body
  clearance.png           each robot's clearance to the nearest obstacle, wall or robot
  stuck.png               contact time per collision type (from metrics.json) and each robot's wedged stretches

Exit status: 0 drawn, 2 bad arguments or input, 3 matplotlib missing.
"""

import json
import math
import os
import sys

EXIT_BAD_INPUT = 2
EXIT_NO_MATPLOTLIB = 3
# a gap longer than this between samples breaks a line (the robot left the passage, or lost its target)
LINE_BREAK_S = 0.5
ROBOT_STYLES = ["#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2", "#7f7f7f",
                "#bcbd22", "#17becf"]

try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib import patches
except ImportError as e:  # the monitor says so in the report
    print(f"plot_run.py: matplotlib is not available ({e}); no plots drawn", file=sys.stderr)
    sys.exit(EXIT_NO_MATPLOTLIB)


def nums(values):
    """a JSON array with nulls as floats (nan)"""
    return [math.nan if v is None else float(v) for v in values]


def broken(t, *series):
    """inserts a nan wherever time jumps by more than LINE_BREAK_S, so lines do not bridge gaps"""
    out_t = []
    outs = [[] for _ in series]
    for i, ti in enumerate(t):
        if i > 0 and ti - t[i - 1] > LINE_BREAK_S:
            out_t.append(math.nan)
            for o in outs:
                o.append(math.nan)
        out_t.append(ti)
        for o, s in zip(outs, series):
            o.append(s[i])
    return [out_t] + outs


def rgb(color):
    return tuple(c / 255.0 for c in color)


def robot_color(rid):
    return ROBOT_STYLES[(int(rid) - 1) % len(ROBOT_STYLES)]


def save(fig, run_dir, name):
    fig.tight_layout()
    fig.savefig(os.path.join(run_dir, name), dpi=110)
    plt.close(fig)


def draw_arena(ax, arena):
    sx, sy, t = arena["size_x_m"], arena["size_y_m"], arena["wall_thickness_m"]
    wall = rgb(arena.get("wall_color", [170, 160, 150]))
    for (x, y, w, h) in ((0, 0, sx, t), (0, sy - t, sx, t), (0, 0, t, sy), (sx - t, 0, t, sy)):
        ax.add_patch(patches.Rectangle((x, y), w, h, color=wall))
    for o in arena["obstacles"]:
        color = rgb(o["color"])
        if o["shape"] == "cylinder":
            p = patches.Circle((o["x_m"], o["y_m"]), o["radius_m"], color=color, alpha=0.5 if o["moving"] else 1.0)
        else:
            c, s = math.cos(o["yaw_rad"]), math.sin(o["yaw_rad"])
            hx, hy = o["size_x_m"] / 2, o["size_y_m"] / 2
            corners = [(o["x_m"] + c * u * hx - s * v * hy, o["y_m"] + s * u * hx + c * v * hy)
                       for u, v in ((1, 1), (-1, 1), (-1, -1), (1, -1))]
            p = patches.Polygon(corners, closed=True, color=color, alpha=0.5 if o["moving"] else 1.0)
        ax.add_patch(p)
    ax.set_xlim(0, sx)
    ax.set_ylim(0, sy)
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")


def plot_trajectories(ts, run_dir):
    arena = ts["arena"]
    aspect = arena["size_y_m"] / max(arena["size_x_m"], 1e-3)
    fig, ax = plt.subplots(figsize=(11, max(3.0, 11 * aspect) + 0.6))
    draw_arena(ax, arena)
    for rid, r in sorted(ts["robots"].items(), key=lambda kv: int(kv[0])):
        x, y = nums(r["x_m"]), nums(r["y_m"])
        if not x:
            continue
        ax.plot(x, y, color=robot_color(rid), lw=1.5, label=f"robot {rid}")
        ax.plot(x[0], y[0], "o", color=robot_color(rid), ms=5)
        ax.plot(x[-1], y[-1], "s", color=robot_color(rid), ms=6, mec="black")
    for name, b in sorted(ts["bodies"].items()):
        x, y = nums(b["x_m"]), nums(b["y_m"])
        if not x:
            continue
        if b["kind"] == "intruder":
            color = rgb(arena["intruders"].get(name, {}).get("color", [0, 0, 0]))
            ax.plot(x, y, color=color, lw=3, label=f"intruder {name}")
            ax.plot(x[-1], y[-1], "D", color=color, ms=8, mec="black")
        else:
            ax.plot(x, y, color="grey", lw=1, ls="--")
    ax.set_title(f"{ts.get('scenario', '')}: trajectories (o start, square end)")
    ax.legend(loc="upper left", fontsize=8, ncol=2, framealpha=0.8)
    save(fig, run_dir, "trajectories.png")


def plot_centering(ts, run_dir):
    drawn = 0
    for rid, r in sorted(ts["robots"].items(), key=lambda kv: int(kv[0])):
        p = r["passage"]
        t = nums(p["t_s"])
        if not t:
            continue
        left, right = nums(p["left_m"]), nums(p["right_m"])
        total = [a + b for a, b in zip(left, right)]
        mid = [g / 2 for g in total]
        actual = [max(a, b) for a, b in zip(left, right)]  # the thesis's eq. 15: sup(D_L, D_R)
        offset = [(a - b) / 2 for a, b in zip(left, right)]
        t2, left, right, total, mid, actual, offset = broken(t, left, right, total, mid, actual, offset)
        fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(9, 6), sharex=True, gridspec_kw={"height_ratios": [2, 1]})
        ax1.plot(t2, total, color="tab:blue", label="total distance between obstacles (left + right)")
        ax1.plot(t2, mid, color="tab:red", label="midpoint (suggested position)")
        ax1.plot(t2, actual, color="tab:green", label="actual position, max(left, right)")
        ax1.plot(t2, left, color="0.4", lw=0.8, ls="--", label="left clearance")
        ax1.plot(t2, right, color="0.4", lw=0.8, ls=":", label="right clearance")
        ax1.set_ylabel("m")
        ax1.set_title(f"robot {rid}: in the passage (like the thesis's Fig. 23-26)")
        ax1.legend(fontsize=8)
        ax1.grid(alpha=0.3)
        ax2.axhline(0, color="black", lw=0.8)
        ax2.plot(t2, offset, color=robot_color(rid))
        ax2.set_ylabel("offset from midpoint (m)\n+ = right of it")
        ax2.set_xlabel("sim time (s)")
        ax2.grid(alpha=0.3)
        save(fig, run_dir, f"centering_robot_{rid}.png")
        drawn += 1
    return drawn


def plot_follow(ts, run_dir):
    fig, ax = plt.subplots(figsize=(9, 4.5))
    any_line = False
    followed = set()
    for rid, r in sorted(ts["robots"].items(), key=lambda kv: int(kv[0])):
        f = r["follow"]
        t = nums(f["t_s"])
        gap = [g if ok else math.nan for g, ok in zip(nums(f["gap_m"]), f["following"])]
        if all(math.isnan(g) for g in gap):
            continue
        for target, ok in zip(f["target"], f["following"]):
            if ok and target:
                followed.add(target)
        t2, gap2 = broken(t, gap)
        ax.plot(t2, gap2, color=robot_color(rid), label=f"robot {rid} (camera to followed intruder)")
        any_line = True
    for name in sorted(followed):
        b = ts["bodies"].get(name)
        if not b or b.get("moving_since_s") is None:
            continue
        t, path = nums(b["t_s"]), nums(b["path_m"])
        t0 = b["moving_since_s"]
        base = next((p for ti, p in zip(t, path) if ti >= t0), 0.0)
        tt = [ti for ti in t if ti >= t0]
        moved = [p - base for ti, p in zip(t, path) if ti >= t0]
        color = rgb(ts["arena"]["intruders"].get(name, {}).get("color", [0, 0, 0]))
        ax.plot(tt, moved, color=color, ls="--", lw=2, label=f"distance moved by {name}")
        any_line = True
    if not any_line:
        ax.text(0.5, 0.5, "no robot followed an intruder", ha="center", va="center", transform=ax.transAxes)
    ax.set_xlabel("sim time (s)")
    ax.set_ylabel("m")
    ax.set_title("following (like the thesis's Fig. 31)")
    ax.grid(alpha=0.3)
    if any_line:
        ax.legend(fontsize=8)
    save(fig, run_dir, "follow_distance.png")


def plot_coverage(ts, run_dir):
    c = ts["coverage"]
    t = nums(c["t_s"])
    fig, ax = plt.subplots(figsize=(9, 4.5))
    for name, seen in sorted(c["seen"].items()):
        color = rgb(ts["arena"]["intruders"].get(name, {}).get("color", [0, 0, 0]))
        ax.plot(t, nums(seen), color=color, label=f"{name} seen")
        if name in c["followed"]:
            ax.plot(t, nums(c["followed"][name]), color=color, ls="--", label=f"{name} followed")
    if c["mean_seen"]:
        ax.plot(t, nums(c["mean_seen"]), color="black", lw=2, label="mean in view (truth pixels)")
    d = ts.get("detection", {})
    if d.get("t_s"):
        td = nums(d["t_s"])
        ax.plot(td, nums(d["mean_detected"]), color="black", lw=2, ls=":", label="mean detected (claims)")
        ax.plot(td, nums(d["mean_followed"]), color="black", lw=2, ls="--", label="mean followed (by body)")
        ax.plot(td, nums(d["all_followed"]), color="purple", lw=2, label="all followed at once")
    ax.set_ylim(-0.02, 1.02)
    ax.set_xlabel("sim time (s)")
    ax.set_ylabel("fraction of frames so far")
    ax.set_title("coverage over time (cumulative)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    save(fig, run_dir, "coverage.png")


def plot_clearance(ts, run_dir):
    fig, ax = plt.subplots(figsize=(9, 4.5))
    for rid, r in sorted(ts["robots"].items(), key=lambda kv: int(kv[0])):
        t2, c2 = broken(nums(r["t_s"]), nums(r["clearance_m"]))
        ax.plot(t2, c2, color=robot_color(rid), label=f"robot {rid}")
    ax.axhline(0, color="red", lw=1)
    ax.set_xlabel("sim time (s)")
    ax.set_ylabel("clearance (m)")
    ax.set_title("footprint clearance to the nearest obstacle, wall or robot")
    ax.grid(alpha=0.3)
    if ts["robots"]:
        ax.legend(fontsize=8)
    save(fig, run_dir, "clearance.png")


def plot_stuck(ts, run_dir):
    metrics = {}
    try:
        with open(os.path.join(run_dir, "metrics.json")) as f:
            metrics = json.load(f)
    except (OSError, ValueError):
        pass
    contact = metrics.get("collisions", {}).get("contact_s", {})
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(11, 4.5), gridspec_kw={"width_ratios": [1, 2]})
    names = sorted(contact)
    ax1.bar(range(len(names)), [contact[n] for n in names], color="#d62728")
    ax1.set_xticks(range(len(names)))
    ax1.set_xticklabels([n.replace("robot_", "r-") for n in names], rotation=30, fontsize=8)
    ax1.set_ylabel("seconds touching")
    ax1.set_title("contact time per type")
    end = 0.0
    for rid, r in ts.get("robots", {}).items():
        if r["t_s"]:
            end = max(end, nums(r["t_s"])[-1] or 0.0)
    wedged = ts.get("wedged", {})
    ids = sorted(wedged, key=int)
    for row, rid in enumerate(ids):
        changes = wedged[rid]
        for i, (t, on) in enumerate(changes):
            if not on:
                continue
            t_end = changes[i + 1][0] if i + 1 < len(changes) else end
            ax2.broken_barh([(t, max(t_end - t, 0.01))], (row - 0.4, 0.8), color=robot_color(rid))
    ax2.set_yticks(range(len(ids)))
    ax2.set_yticklabels([f"robot {i}" for i in ids], fontsize=8)
    ax2.set_xlim(0, max(end, 1.0))
    ax2.set_xlabel("sim time (s)")
    wedged_n = metrics.get("stuck", {}).get("wedged_robots", 0)
    ax2.set_title(f"wedged: < 0.3 m in 10 s, not at a standoff ({wedged_n} robots)")
    ax2.grid(alpha=0.3)
    save(fig, run_dir, "stuck.png")


def main(argv):
    if len(argv) != 2:
        print(__doc__, file=sys.stderr)
        return EXIT_BAD_INPUT
    run_dir = argv[1]
    path = os.path.join(run_dir, "timeseries.json")
    try:
        with open(path) as f:
            ts = json.load(f)
    except (OSError, ValueError) as e:
        print(f"plot_run.py: cannot read {path}: {e}", file=sys.stderr)
        return EXIT_BAD_INPUT
    plot_trajectories(ts, run_dir)
    n = plot_centering(ts, run_dir)
    plot_follow(ts, run_dir)
    plot_coverage(ts, run_dir)
    plot_clearance(ts, run_dir)
    plot_stuck(ts, run_dir)
    print(f"plot_run.py: wrote trajectories, {n} centring, follow, coverage, clearance and stuck plots into {run_dir}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
