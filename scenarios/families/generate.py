#!/usr/bin/python3
"""generate.py: writes the scenario families of the evaluation (scenarios/families/<family>/*.yaml).

Each family is one kind of world; each seed is one instance of it: its own clutter (placed here with
the seed, clear of every body, start and scripted path), its own start jitter of robots and
intruders, and for the passages its own section gaps. The files are committed; running this again
rewrites them byte for byte (`--check` says whether they are up to date).

  thesis    the thesis world (scenarios/thesis.yaml) with jittered starts and clutter in the open area
  bends     L-shaped (odd seeds) and S-shaped (even seeds) passages, gaps 1.4-3.0 m, 2 looping intruders
  open      an open field, 3 intruders on loops at 0.08-0.22 m/s, two of them blue
  dim       the thesis family's worlds under 25 % of the renderer's default light
  coloured  the thesis family's worlds under a tinted directional light (one tint per seed)
  crowd     8 robots in two files funnelling into a 1.4-2.0 m passage, 2 looping intruders beyond
  moving    4 moving obstacles crossing a cluttered field between the robots and 2 looping intruders

Only the standard library and PyYAML (to read thesis.yaml).
"""

import argparse
import math
import os
import random
import sys

import yaml

HERE = os.path.dirname(os.path.abspath(__file__))
SCENARIOS = os.path.dirname(HERE)
SEEDS = (1, 2, 3, 4, 5)

# the light of scenarios/thesis.yaml (the world the thesis's RGB thresholds were tuned for)
THESIS_LIGHT = {"ambient": 0.85, "directional_intensity": 0.2, "direction_azimuth_deg": 225,
                "direction_elevation_deg": 50}
# the renderer's default light (scenarios/README.md), the reference of "25 %" and of the tints
DEFAULT_AMBIENT = 0.45
DEFAULT_DIRECTIONAL = 0.65
DIM_FRACTION = 0.25
# one tint of the directional light per coloured seed
TINTS = {1: ("warm", [255, 200, 150]), 2: ("cool", [150, 200, 255]), 3: ("green", [200, 255, 200]),
         4: ("magenta", [255, 190, 255]), 5: ("amber", [255, 180, 100])}

BLUE = [20, 40, 230]
GREEN = [20, 210, 40]
# clutter paint: greys, browns, tan, white (no paint near an intruder's or a robot's colour)
CLUTTER_COLOURS = [[128, 128, 128], [190, 190, 185], [70, 70, 70], [120, 80, 45], [185, 155, 115],
                   [235, 235, 230]]
ROBOT_RADIUS = 0.30        # kPioneerFootprintRadius_m
INTRUDER_RADIUS = 0.30     # half diagonal of a 0.45 x 0.38 intruder
CLUTTER_CLEARANCE = 0.8    # free gap from clutter to every body and path
WALL_DEPTH = 1.0           # passage side boxes: deep enough that a 0.8 m gap step leaves no hole
WALL_HEIGHT = 1.0
SECTION_M = 1.5            # passage section length
PASSAGE_PAINT = [[130, 130, 130], [120, 80, 45], [225, 225, 220], [185, 155, 115], [190, 190, 185],
                 [70, 70, 70], [100, 100, 100]]


def r2(v, decimals=3):
    """a number as the files write it: 3 decimals (or `decimals`), no trailing zeros"""
    v = round(float(v), decimals)
    if v == int(v):
        return str(int(v))
    return ("%.*f" % (decimals, v)).rstrip("0")


# ---------------------------------------------------------------- geometry

class Rect:
    """an axis-aligned rectangle [x0, x1] x [y0, y1]"""

    def __init__(self, x0, y0, x1, y1):
        # on a 1 cm grid, so centres and sizes written with 3 decimals touch exactly where they should
        x0, y0, x1, y1 = (round(v, 2) for v in (x0, y0, x1, y1))
        self.x0, self.y0, self.x1, self.y1 = min(x0, x1), min(y0, y1), max(x0, x1), max(y0, y1)

    def area(self):
        return (self.x1 - self.x0) * (self.y1 - self.y0)

    def overlaps(self, o):
        return self.x0 < o.x1 and o.x0 < self.x1 and self.y0 < o.y1 and o.y0 < self.y1

    def minus(self, o):
        """self without o, as up to four disjoint rectangles"""
        if not self.overlaps(o):
            return [self]
        out = []
        if o.y1 < self.y1:
            out.append(Rect(self.x0, o.y1, self.x1, self.y1))
        if o.y0 > self.y0:
            out.append(Rect(self.x0, self.y0, self.x1, o.y0))
        ym0, ym1 = max(self.y0, o.y0), min(self.y1, o.y1)
        if o.x0 > self.x0:
            out.append(Rect(self.x0, ym0, o.x0, ym1))
        if o.x1 < self.x1:
            out.append(Rect(o.x1, ym0, self.x1, ym1))
        return out

    def distance_to_point(self, x, y):
        dx = max(self.x0 - x, 0.0, x - self.x1)
        dy = max(self.y0 - y, 0.0, y - self.y1)
        return math.hypot(dx, dy)


def disjoint_union(rects):
    """the union of rects as disjoint rectangles (later ones lose what earlier ones cover)"""
    out = []
    for r in rects:
        pieces = [r]
        for o in out:
            pieces = [p for q in pieces for p in q.minus(o)]
        out.extend(pieces)
    return out


def subtract_all(rects, holes):
    for h in holes:
        rects = [p for r in rects for p in r.minus(h)]
    # slivers under 5 cm are rounding dust
    return [r for r in rects if r.x1 - r.x0 > 0.05 and r.y1 - r.y0 > 0.05]


def point_segment_distance(px, py, ax, ay, bx, by):
    vx, vy = bx - ax, by - ay
    L2 = vx * vx + vy * vy
    t = 0.0 if L2 == 0 else max(0.0, min(1.0, ((px - ax) * vx + (py - ay) * vy) / L2))
    return math.hypot(px - (ax + t * vx), py - (ay + t * vy))


def obstacle_rect(o):
    """the bounding rectangle of an obstacle dict (box at any yaw, or cylinder)"""
    x, y = o["pose"]["x"], o["pose"]["y"]
    if o.get("shape") == "cylinder":
        r = o["radius_m"]
        return Rect(x - r, y - r, x + r, y + r)
    sx, sy = o["size"]
    yaw = math.radians(o["pose"].get("yaw_deg", 0))
    hx = 0.5 * (abs(sx * math.cos(yaw)) + abs(sy * math.sin(yaw)))
    hy = 0.5 * (abs(sx * math.sin(yaw)) + abs(sy * math.cos(yaw)))
    return Rect(x - hx, y - hy, x + hx, y + hy)


# ---------------------------------------------------------------- a world under construction

class World:
    """one scenario as plain dicts, written in the style of the shipped worlds"""

    def __init__(self, name, description, size, seed, duration_s):
        self.name, self.description, self.size, self.seed, self.duration_s = name, description, size, seed, duration_s
        self.header = []        # comment lines at the top
        self.obstacles = []     # obstacle dicts (static and moving)
        self.robots = []        # {id, start}
        self.spawn_points = []  # poses
        self.intruders = []     # intruder dicts
        self.lighting = dict(THESIS_LIGHT)

    # ---- paths: where scripted bodies will go, to keep clutter off them
    def scripted_paths(self):
        """every scripted path as (polyline points, body radius)"""
        paths = []
        for i in self.intruders:
            s = i["start"]
            m = i.get("motion", {"kind": "still"})
            pts = [(s["x"], s["y"])]
            if m["kind"] == "straight":
                run = max(0.0, self.duration_s - m.get("start_time_s", 0)) * m["speed_m_s"]
                h = math.radians(m["heading_deg"])
                pts.append((s["x"] + run * math.cos(h), s["y"] + run * math.sin(h)))
            elif m["kind"] == "waypoints":
                pts += [tuple(p) for p in m["waypoints"]]
                if m.get("loop", True):
                    pts.append(tuple(m["waypoints"][0]))
            paths.append((pts, INTRUDER_RADIUS))
        for o in self.obstacles:
            if o.get("waypoints"):
                r = o["radius_m"] if o.get("shape") == "cylinder" else 0.5 * math.hypot(*o["size"])
                pts = [(o["pose"]["x"], o["pose"]["y"])] + [tuple(p) for p in o["waypoints"]]
                if o.get("loop", True):
                    pts.append(tuple(o["waypoints"][0]))
                paths.append((pts, r))
        return paths

    def path_clear(self, intruder, margin=0.1):
        """True if the intruder's scripted path keeps `margin` from every static obstacle's bounding box"""
        saved = self.intruders
        self.intruders = [intruder]
        (pts, radius), = self.scripted_paths()
        self.intruders = saved
        for (ax, ay), (bx, by) in zip(pts, pts[1:] or pts):
            n = max(1, int(math.hypot(bx - ax, by - ay) / 0.05))
            for k in range(n + 1):
                x, y = ax + (bx - ax) * k / n, ay + (by - ay) * k / n
                if any(not o.get("waypoints") and obstacle_rect(o).distance_to_point(x, y) < radius + margin
                       for o in self.obstacles):
                    return False
        return True

    def clear_of_everything(self, x, y, radius, clearance):
        """True if a circle at (x, y) keeps `clearance` to every body, start, spawn point and path"""
        t = 0.2  # wall thickness
        if x - radius < t + clearance or y - radius < t + clearance:
            return False
        if x + radius > self.size[0] - t - clearance or y + radius > self.size[1] - t - clearance:
            return False
        for o in self.obstacles:
            if not o.get("waypoints") and obstacle_rect(o).distance_to_point(x, y) < radius + clearance:
                return False
        for p in [r["start"] for r in self.robots] + self.spawn_points:
            if math.hypot(p["x"] - x, p["y"] - y) < radius + ROBOT_RADIUS + clearance:
                return False
        for pts, body_r in self.scripted_paths():
            for (ax, ay), (bx, by) in zip(pts, pts[1:] or pts):
                if point_segment_distance(x, y, ax, ay, bx, by) < radius + body_r + clearance:
                    return False
        return True

    def add_clutter(self, rng, count, region, keep_out=()):
        """`count` boxes and cylinders in `region` (x0, y0, x1, y1), clear of everything and of keep_out rects"""
        placed = 0
        for _ in range(count * 400):
            if placed == count:
                break
            cyl = rng.random() < 0.4
            if cyl:
                radius = round(rng.uniform(0.2, 0.5), 2)
                bound = radius
            else:
                sx, sy = round(rng.uniform(0.4, 1.1), 2), round(rng.uniform(0.4, 1.1), 2)
                yaw = rng.choice([0, 15, 30, 45, 60, 75, 90])
                bound = 0.5 * math.hypot(sx, sy)
            x = round(rng.uniform(region[0], region[2]), 2)
            y = round(rng.uniform(region[1], region[3]), 2)
            colour = rng.choice(CLUTTER_COLOURS)
            if any(k.distance_to_point(x, y) < bound + CLUTTER_CLEARANCE for k in keep_out):
                continue
            if not self.clear_of_everything(x, y, bound, CLUTTER_CLEARANCE):
                continue
            o = {"name": f"clutter_{placed}", "pose": {"x": x, "y": y}, "height_m": 0.8, "color": colour}
            if cyl:
                o.update({"shape": "cylinder", "radius_m": radius})
            else:
                o.update({"shape": "box", "size": [sx, sy]})
                o["pose"]["yaw_deg"] = yaw
            self.obstacles.append(o)
            placed += 1
        if placed < count:
            raise SystemExit(f"{self.name}: placed only {placed} of {count} clutter bodies")

    def add_walls(self, rects, prefix, rng):
        for k, r in enumerate(rects):
            self.obstacles.append({"name": f"{prefix}_{k}", "shape": "box",
                                   "pose": {"x": 0.5 * (r.x0 + r.x1), "y": 0.5 * (r.y0 + r.y1)},
                                   "size": [r.x1 - r.x0, r.y1 - r.y0], "height_m": WALL_HEIGHT,
                                   "color": PASSAGE_PAINT[rng.randrange(len(PASSAGE_PAINT))]})

    # ---- output
    def to_yaml(self):
        L = list(self.header)
        L.append(f"name: {self.name}")
        L.append("description: >")
        words, line = self.description.split(), "  "
        for w in words:
            if len(line) + len(w) > 100:
                L.append(line.rstrip())
                line = "  "
            line += w + " "
        L.append(line.rstrip())
        L.append(f"duration_s: {r2(self.duration_s)}")
        L.append(f"seed: {self.seed}")
        L.append("")
        L.append("arena:")
        L.append(f"  size: [{r2(self.size[0])}, {r2(self.size[1])}]")
        L.append("")
        L.append("lighting:")
        for k in ("ambient", "directional_intensity", "directional_color", "direction_azimuth_deg",
                  "direction_elevation_deg"):
            if k in self.lighting:
                v = self.lighting[k]
                L.append(f"  {k}: " + (f"[{', '.join(str(c) for c in v)}]" if isinstance(v, list) else r2(v, 4)))
        L.append("")
        L.append("obstacles:")
        for o in self.obstacles:
            L.append("  - " + obstacle_flow(o))
        L.append("")
        L.append("robots:")
        for r in self.robots:
            L.append(f"  - {{id: {r['id']}, start: {pose_flow(r['start'])}}}")
        if self.spawn_points:
            L.append("")
            L.append("spawn_points:")
            for p in self.spawn_points:
                L.append(f"  - {pose_flow(p)}")
        L.append("")
        L.append("intruders:")
        for i in self.intruders:
            L.append(f"  - name: {i['name']}")
            L.append(f"    color: [{', '.join(str(c) for c in i['color'])}]")
            L.append(f"    start: {pose_flow(i['start'])}")
            m = i.get("motion", {"kind": "still"})
            parts = [f"kind: {m['kind']}"]
            for k in ("heading_deg", "speed_m_s", "start_time_s", "loop"):
                if k in m:
                    parts.append(f"{k}: " + (str(m[k]).lower() if isinstance(m[k], bool) else r2(m[k])))
            if "waypoints" in m:
                parts.append("waypoints: [" + ", ".join(f"[{r2(p[0])}, {r2(p[1])}]" for p in m["waypoints"]) + "]")
            L.append(f"    motion: {{{', '.join(parts)}}}")
        return "\n".join(L) + "\n"


def pose_flow(p):
    s = f"{{x: {r2(p['x'])}, y: {r2(p['y'])}"
    if p.get("yaw_deg", 0) != 0:
        s += f", yaw_deg: {r2(p['yaw_deg'])}"
    return s + "}"


def obstacle_flow(o):
    parts = [f"name: {o['name']}", f"shape: {o.get('shape', 'box')}", f"pose: {pose_flow(o['pose'])}"]
    if o.get("shape") == "cylinder":
        parts.append(f"radius_m: {r2(o['radius_m'])}")
    else:
        parts.append(f"size: [{r2(o['size'][0])}, {r2(o['size'][1])}]")
    parts.append(f"height_m: {r2(o.get('height_m', 1.0))}")
    parts.append(f"color: [{', '.join(str(c) for c in o['color'])}]")
    if o.get("waypoints"):
        parts.append("waypoints: [" + ", ".join(f"[{r2(p[0])}, {r2(p[1])}]" for p in o["waypoints"]) + "]")
        parts.append(f"loop: {str(o.get('loop', True)).lower()}")
        parts.append(f"speed_m_s: {r2(o['speed_m_s'])}")
    return "{" + ", ".join(parts) + "}"


def jitter_pose(rng, pose, xy_m, yaw_deg):
    return {"x": round(pose["x"] + rng.uniform(-xy_m, xy_m), 3), "y": round(pose["y"] + rng.uniform(-xy_m, xy_m), 3),
            "yaw_deg": round(pose.get("yaw_deg", 0) + rng.uniform(-yaw_deg, yaw_deg), 1)}


def loop_intruder(rng, name, colour, centre, half, speed):
    """an intruder on a rectangular loop of half sizes `half` around `centre`, starting on its first corner"""
    cx, cy = centre
    hx, hy = half
    corners = [[cx - hx, cy - hy], [cx + hx, cy - hy], [cx + hx, cy + hy], [cx - hx, cy + hy]]
    k = rng.randrange(4)
    corners = corners[k:] + corners[:k]
    if rng.random() < 0.5:
        corners = [corners[0]] + corners[:0:-1]
    start = corners[0]
    nxt = corners[1]
    heading = math.degrees(math.atan2(nxt[1] - start[1], nxt[0] - start[0]))
    wps = [[round(c[0], 2), round(c[1], 2)] for c in corners[1:] + corners[:1]]
    return {"name": name, "color": colour, "start": {"x": round(start[0], 2), "y": round(start[1], 2), "yaw_deg": round(heading)},
            "motion": {"kind": "waypoints", "speed_m_s": speed, "start_time_s": 0, "loop": True, "waypoints": wps}}


def blue_and_green(rng, c1, c2, half_x, half_y, speed):
    """a blue intruder looping around c1 and a green one around c2, half sizes and speeds drawn from the ranges"""
    out = []
    for name, colour, centre in (("blue", BLUE, c1), ("green", GREEN, c2)):
        half = (rng.uniform(*half_x), rng.uniform(*half_y))
        out.append(loop_intruder(rng, name, colour, centre, half, round(rng.uniform(*speed), 2)))
    return out


# ---------------------------------------------------------------- passages

def passage_walls(legs, rng, gap_range):
    """Side boxes of an orthogonal passage.

    legs: [(x, y, direction, length)] consecutive straight legs, direction one of 'E', 'N', 'S'; each
    leg's sections get gaps drawn from gap_range (the first leg may name a fixed entrance gap as a
    fifth item, for its first `entrance_m` metres). Returns (wall rects, free rects, exit point).
    """
    walls, free = [], []
    unit = {"E": (1, 0), "N": (0, 1), "S": (0, -1)}
    gaps = []
    for leg in legs:
        n = max(1, round(leg[3] / SECTION_M))
        # even centimetres, so half gaps stay on the 1 cm grid
        gaps.append([round(rng.uniform(*gap_range) * 50) / 50 for _ in range(n)])
    for k, leg in enumerate(legs):
        x, y, d, length = leg[:4]
        ux, uy = unit[d]
        n = len(gaps[k])
        # where this leg's sections begin and end: at a corner they stop at the corner square
        s0 = gaps[k - 1][-1] / 2 if k > 0 else 0.0
        s1 = length - (gaps[k + 1][0] / 2 if k + 1 < len(legs) else 0.0)
        edges = [s0 + (s1 - s0) * i / n for i in range(n + 1)]
        for i in range(n):
            g = gaps[k][i]
            a, b = edges[i], edges[i + 1]
            if ux:
                x0, x1 = x + a, x + b
                free.append(Rect(x0, y - g / 2, x1, y + g / 2))
                walls.append(Rect(x0, y + g / 2, x1, y + g / 2 + WALL_DEPTH))
                walls.append(Rect(x0, y - g / 2 - WALL_DEPTH, x1, y - g / 2))
            else:
                y0, y1 = y + uy * a, y + uy * b
                free.append(Rect(x - g / 2, y0, x + g / 2, y1))
                walls.append(Rect(x + g / 2, y0, x + g / 2 + WALL_DEPTH, y1))
                walls.append(Rect(x - g / 2 - WALL_DEPTH, y0, x - g / 2, y1))
        if k + 1 < len(legs):
            # the corner square where this leg meets the next, walled on every side, then opened
            cx, cy = x + ux * length, y + uy * length
            g_in, g_out = gaps[k][-1], gaps[k + 1][0]
            hw = g_out / 2 if ux else g_in / 2  # half width along x
            hh = g_in / 2 if ux else g_out / 2  # half width along y
            sq = Rect(cx - hw, cy - hh, cx + hw, cy + hh)
            free.append(sq)
            walls.append(Rect(sq.x0 - WALL_DEPTH, sq.y0 - WALL_DEPTH, sq.x1 + WALL_DEPTH, sq.y1 + WALL_DEPTH))
    last = legs[-1]
    ux, uy = unit[last[2]]
    exit_point = (last[0] + ux * last[3], last[1] + uy * last[3])
    walls = subtract_all(disjoint_union(walls), free)
    return walls, free, exit_point, gaps


def lane_robots(rng, ids, x_positions, y, yaw=0):
    return [{"id": i, "start": {"x": round(x + rng.uniform(-0.1, 0.1), 3), "y": round(y + rng.uniform(-0.1, 0.1), 3),
                                "yaw_deg": round(yaw + rng.uniform(-5, 5), 1)}}
            for i, x in zip(ids, x_positions)]


# ---------------------------------------------------------------- the families

def load_thesis():
    with open(os.path.join(SCENARIOS, "thesis.yaml")) as f:
        return yaml.safe_load(f)


def thesis_world(seed, name, family_note):
    """thesis.yaml's passage and fleet, starts jittered, 4 clutter bodies in the open area"""
    base = load_thesis()
    rng = random.Random(1000 + seed)
    w = World(name, f"The thesis world, seed {seed}: {family_note}", base["arena"]["size"], 2020 + seed,
              base["duration_s"])
    w.header = [f"# {name}.yaml: generated by scenarios/families/generate.py (do not edit): the thesis world",
                f"# (scenarios/thesis.yaml) with seed {seed}: robots jittered in their lane (+-0.1 m, +-5 deg),",
                "# intruders moved up to 0.5 m and turned up to 20 deg, 4 clutter bodies in the open area."]
    for o in base["obstacles"]:
        w.obstacles.append(dict(o))
    w.robots = [{"id": r["id"], "start": jitter_pose(rng, r["start"], 0.1, 5)} for r in base["robots"]]
    w.spawn_points = [dict(p) for p in base.get("spawn_points", [])]
    for i in base["intruders"]:
        # jitter again until its straight path keeps clear of every obstacle
        for _ in range(100):
            start = jitter_pose(rng, i["start"], 0.5, 0)
            m = dict(i["motion"])
            m["heading_deg"] = round(m["heading_deg"] + rng.uniform(-20, 20), 1)
            start["yaw_deg"] = m["heading_deg"]
            intruder = {"name": i["name"], "color": i["color"], "start": start, "motion": m}
            if w.path_clear(intruder):
                break
        else:
            raise SystemExit(f"{name}: no clear straight path for {i['name']}")
        w.intruders.append(intruder)
    # the open area beyond the exit (x = 15), clear of the exit mouth
    w.add_clutter(rng, 4, (16.5, 1.2, 31.0, 14.8), keep_out=[Rect(14.5, 5.0, 17.5, 11.0)])
    return w


def family_thesis(seed):
    return thesis_world(seed, f"thesis_s{seed}", "4 robots, a blue and a green intruder that start moving at 45 s, "
                                                 "the thesis light.")


def family_dim(seed):
    w = thesis_world(seed, f"dim_s{seed}", f"everything as thesis_s{seed}, under 25 % of the renderer's default "
                                           "light.")
    w.header.append("# Light: 25 % of the renderer's default (ambient 0.45, directional 0.65).")
    w.lighting = {"ambient": DEFAULT_AMBIENT * DIM_FRACTION, "directional_intensity": DEFAULT_DIRECTIONAL * DIM_FRACTION,
                  "direction_azimuth_deg": 225, "direction_elevation_deg": 50}
    return w


def family_coloured(seed):
    tint_name, tint = TINTS[seed]
    w = thesis_world(seed, f"coloured_s{seed}", f"everything as thesis_s{seed}, under the renderer's default light "
                                                f"with a {tint_name} directional lamp {tint}.")
    w.header.append(f"# Light: the renderer's default intensities, directional colour {tint} ({tint_name}).")
    w.lighting = {"ambient": DEFAULT_AMBIENT, "directional_intensity": DEFAULT_DIRECTIONAL, "directional_color": tint,
                  "direction_azimuth_deg": 225, "direction_elevation_deg": 50}
    return w


def family_bends(seed):
    rng = random.Random(2000 + seed)
    shape = "L" if seed % 2 else "S"
    name = f"bends_s{seed}"
    lane_y = 3.5
    if shape == "L":
        size = [26, 20]
        legs = [(5.5, lane_y, "E", 5.0), (10.5, lane_y, "N", 6.0)]
    else:
        size = [30, 16]
        legs = [(5.5, lane_y, "E", 4.0), (9.5, lane_y, "N", 5.0), (9.5, lane_y + 5.0, "E", 6.0)]
    w = World(name, f"An {shape}-shaped passage (seed {seed}, gaps 1.4-3.0 m) from an entrance lane into an open "
                    "area where a blue and a green intruder loop; 4 robots.", size, 3000 + seed, 90)
    walls, free, exit_point, gaps = passage_walls(legs, rng, (1.4, 3.0))
    gap_text = " | ".join(" ".join(f"{g:.2f}" for g in leg) for leg in gaps)
    w.header = [f"# {name}.yaml: generated by scenarios/families/generate.py (do not edit): an {shape}-shaped",
                "# passage of 1.5 m sections, each with its own gap (1.4-3.0 m; per leg: " + gap_text + "),",
                "# after a 2.4 m entrance lane holding 4 robots in single file; 2 intruders loop beyond the exit."]
    # the entrance lane, x 0.25..5.5, gap 2.4 around lane_y
    lane = [Rect(0.25, lane_y + 1.2, 5.5, lane_y + 1.2 + 0.3), Rect(0.25, lane_y - 1.5, 5.5, lane_y - 1.2)]
    w.add_walls(subtract_all(disjoint_union(lane + walls), free), "passage", rng)
    w.robots = lane_robots(rng, [1, 2, 3, 4], [4.7, 3.4, 2.1, 0.8], lane_y)
    ex, ey = exit_point
    if shape == "L":
        # the exit faces north: intruders 4-7 m beyond it, one each side of the axis
        c1 = (ex - rng.uniform(2.5, 4.5), ey + rng.uniform(3.5, 5.0))
        c2 = (ex + rng.uniform(2.5, 4.5), ey + rng.uniform(3.5, 5.0))
        clutter_region = (1.0, ey + 1.0, size[0] - 1.0, size[1] - 1.0)
        mouth = Rect(ex - 2.0, ey - 0.5, ex + 2.0, ey + 2.0)
    else:
        c1 = (ex + rng.uniform(3.5, 5.0), ey + rng.uniform(2.0, 3.5))
        c2 = (ex + rng.uniform(3.5, 5.0), ey - rng.uniform(2.0, 3.5))
        clutter_region = (ex + 1.0, 1.0, size[0] - 1.0, size[1] - 1.0)
        mouth = Rect(ex - 0.5, ey - 2.0, ex + 2.0, ey + 2.0)
    w.intruders = blue_and_green(rng, c1, c2, (0.8, 1.4), (0.8, 1.4), (0.08, 0.15))
    w.add_clutter(rng, 4, clutter_region, keep_out=[mouth])
    return w


def family_open(seed):
    rng = random.Random(4000 + seed)
    name = f"open_s{seed}"
    size = [22, 18]
    w = World(name, f"An open field (seed {seed}): 4 robots, 3 intruders on loops at 0.08, 0.15 and 0.22 m/s, "
                    "two of them blue, 6 clutter bodies.", size, 4000 + seed, 75)
    w.header = [f"# {name}.yaml: generated by scenarios/families/generate.py (do not edit): an open field,",
                "# 4 robots on its west side facing east, 3 intruders looping from the start at 0.08, 0.15",
                "# and 0.22 m/s (shuffled), two blue (blue, blue_2) and one green, 6 seeded clutter bodies."]
    w.robots = [{"id": i + 1, "start": jitter_pose(rng, {"x": 2.0, "y": y, "yaw_deg": 0}, 0.15, 10)}
                for i, y in enumerate([6.5, 8.0, 9.5, 11.0])]
    speeds = [0.08, 0.15, 0.22]
    rng.shuffle(speeds)
    # three loop centres in the east half, one per third of the field's height
    bands = [(2.5, 6.0), (6.5, 11.5), (12.0, 15.5)]
    rng.shuffle(bands)
    specs = [("blue", BLUE), ("blue_2", BLUE), ("green", GREEN)]
    for (nm, col), band, v in zip(specs, bands, speeds):
        hx, hy = rng.uniform(1.0, 2.0), rng.uniform(0.8, 1.2)
        c = (rng.uniform(9.0 + hx, size[0] - 1.5 - hx), rng.uniform(band[0] + hy, band[1] - hy))
        w.intruders.append(loop_intruder(rng, nm, col, c, (hx, hy), v))
    w.add_clutter(rng, 6, (4.0, 1.0, size[0] - 1.0, size[1] - 1.0))
    return w


def family_crowd(seed):
    rng = random.Random(5000 + seed)
    name = f"crowd_s{seed}"
    size = [34, 14]
    lane_y = 7.0
    w = World(name, f"A crowd (seed {seed}): 8 robots in two files funnel from a 3 m lane into a 10 m passage of "
                    "1.4-2.0 m gaps; a blue and a green intruder loop beyond its exit.", size, 5000 + seed, 90)
    walls, free, exit_point, gaps = passage_walls([(7.0, lane_y, "E", 10.0)], rng, (1.4, 2.0))
    w.header = [f"# {name}.yaml: generated by scenarios/families/generate.py (do not edit): 8 robots in two",
                "# files (y 6.4 / 7.6) in a 3 m entrance lane, then a narrow passage x 7..17 of 1.5 m sections",
                "# with gaps " + " ".join(f"{g:.2f}" for g in gaps[0]) + " m; 2 intruders loop beyond its exit."]
    lane = [Rect(0.25, lane_y + 1.5, 7.0, lane_y + 1.8), Rect(0.25, lane_y - 1.8, 7.0, lane_y - 1.5)]
    w.add_walls(subtract_all(disjoint_union(lane + walls), free), "passage", rng)
    xs = [5.9, 4.6, 3.3, 2.0]
    w.robots = (lane_robots(rng, [1, 3, 5, 7], xs, lane_y + 0.6) + lane_robots(rng, [2, 4, 6, 8], xs, lane_y - 0.6))
    w.robots.sort(key=lambda r: r["id"])
    ex, ey = exit_point
    c1 = (ex + rng.uniform(5.0, 8.0), ey + rng.uniform(2.0, 3.5))
    c2 = (ex + rng.uniform(5.0, 8.0), ey - rng.uniform(2.0, 3.5))
    w.intruders = blue_and_green(rng, c1, c2, (0.8, 1.5), (0.8, 1.2), (0.11, 0.11))
    w.add_clutter(rng, 4, (ex + 1.5, 1.0, size[0] - 1.0, size[1] - 1.0), keep_out=[Rect(ex - 0.5, ey - 2.0, ex + 3.0, ey + 2.0)])
    return w


def family_moving(seed):
    rng = random.Random(6000 + seed)
    name = f"moving_s{seed}"
    size = [26, 16]
    w = World(name, f"Moving obstacles (seed {seed}): 4 bodies patrol north-south across a cluttered field "
                    "between 4 robots and a blue and a green intruder that loop in its east part.", size, 6000 + seed, 75)
    w.header = [f"# {name}.yaml: generated by scenarios/families/generate.py (do not edit): 4 robots on the",
                "# west side, 4 obstacles patrolling north-south lines between x 6 and 16 at 0.15-0.3 m/s,",
                "# 4 static clutter bodies, a blue and a green intruder looping east of x 17."]
    w.robots = [{"id": i + 1, "start": jitter_pose(rng, p, 0.1, 8)}
                for i, p in enumerate([{"x": 2.5, "y": 6.0}, {"x": 2.5, "y": 7.5}, {"x": 2.5, "y": 9.0}, {"x": 2.5, "y": 10.5}])]
    for k, x in enumerate([6.5, 9.5, 12.5, 15.5]):
        x = round(x + rng.uniform(-0.4, 0.4), 2)
        y0, y1 = 1.5, size[1] - 1.5
        start_y = round(rng.uniform(y0 + 1.0, y1 - 1.0), 2)
        first, second = ([x, y1], [x, y0]) if rng.random() < 0.5 else ([x, y0], [x, y1])
        o = {"name": f"mover_{k}", "pose": {"x": x, "y": start_y}, "height_m": 1.0,
             "color": rng.choice([[150, 120, 90], [185, 155, 115], [120, 80, 45]]),
             "waypoints": [first, second], "loop": True, "speed_m_s": round(rng.uniform(0.15, 0.3), 2)}
        if rng.random() < 0.5:
            o.update({"shape": "cylinder", "radius_m": 0.35})
        else:
            o.update({"shape": "box", "size": [0.7, 0.7]})
        w.obstacles.append(o)
    c1 = (rng.uniform(19.5, 22.5), rng.uniform(10.0, 12.5))
    c2 = (rng.uniform(19.5, 22.5), rng.uniform(3.5, 6.0))
    w.intruders = blue_and_green(rng, c1, c2, (0.8, 1.5), (0.8, 1.2), (0.11, 0.15))
    w.add_clutter(rng, 4, (4.5, 1.0, size[0] - 1.0, size[1] - 1.0))
    return w


def plot_families(path):
    """one picture per family (its first seed): walls, obstacles and paths, robots red, intruders in their paint"""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.patches import Circle, Polygon, Rectangle
    fig, axes = plt.subplots(2, 4, figsize=(20, 9))
    for ax, (family, make) in zip(axes.flat, FAMILIES.items()):
        w = make(SEEDS[0])
        ax.add_patch(Rectangle((0, 0), w.size[0], w.size[1], fill=False))
        for o in w.obstacles:
            x, y, c = o["pose"]["x"], o["pose"]["y"], [v / 255 for v in o["color"]]
            if o.get("shape") == "cylinder":
                ax.add_patch(Circle((x, y), o["radius_m"], facecolor=c, edgecolor="k", linewidth=0.5))
            else:
                sx, sy = o["size"]
                yaw = math.radians(o["pose"].get("yaw_deg", 0))
                corners = [(x + math.cos(yaw) * dx - math.sin(yaw) * dy, y + math.sin(yaw) * dx + math.cos(yaw) * dy)
                           for dx, dy in ((-sx / 2, -sy / 2), (sx / 2, -sy / 2), (sx / 2, sy / 2), (-sx / 2, sy / 2))]
                ax.add_patch(Polygon(corners, facecolor=c, edgecolor="k", linewidth=0.5))
        for pts, _ in w.scripted_paths():
            ax.plot([p[0] for p in pts], [p[1] for p in pts], ":", color="k", linewidth=1)
        for r in w.robots:
            ax.add_patch(Circle((r["start"]["x"], r["start"]["y"]), ROBOT_RADIUS, color=(0.75, 0.12, 0.12)))
        for i in w.intruders:
            ax.add_patch(Rectangle((i["start"]["x"] - 0.22, i["start"]["y"] - 0.19), 0.45, 0.38,
                                   color=[v / 255 for v in i["color"]]))
        ax.set_xlim(0, w.size[0])
        ax.set_ylim(0, w.size[1])
        ax.set_aspect("equal")
        ax.set_title(f"{family} (seed {SEEDS[0]} of {len(SEEDS)})")
    axes.flat[-1].axis("off")
    fig.tight_layout()
    fig.savefig(path, dpi=60)


FAMILIES = {"thesis": family_thesis, "bends": family_bends, "open": family_open, "dim": family_dim,
            "coloured": family_coloured, "crowd": family_crowd, "moving": family_moving}


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--check", action="store_true", help="only say whether the files are up to date (exit 1 if not)")
    ap.add_argument("--plot", metavar="PNG", help="also draw the first seed of every family into PNG (matplotlib)")
    args = ap.parse_args(argv)
    if args.plot:
        plot_families(args.plot)
    stale = []
    for family, make in FAMILIES.items():
        folder = os.path.join(HERE, family)
        os.makedirs(folder, exist_ok=True)
        for seed in SEEDS:
            world = make(seed)
            text = world.to_yaml()
            path = os.path.join(folder, world.name + ".yaml")
            old = open(path).read() if os.path.exists(path) else None
            if old != text:
                stale.append(path)
                if not args.check:
                    with open(path, "w") as f:
                        f.write(text)
    if args.check:
        for p in stale:
            print(f"out of date: {os.path.relpath(p, SCENARIOS)}")
        return 1 if stale else 0
    print(f"{len(stale)} file(s) written")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
