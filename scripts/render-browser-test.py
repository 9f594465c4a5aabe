#!/usr/bin/env python3
"""The browser test of `mrmp render` (ctest viz_browser): renders small instances and checks
the pages in headless Chromium with browser-check.py.

  render-browser-test.py --mrmp build/mrmp [--source .] [--workdir DIR]

- a generated grid map at r = 2 with 6 agents, solved by CBS (`solve --render`): every drawn
  frame matches the plan, obstacles and roadmap are drawn, no conflicts;
- a PRM problem with URDF robots (a car turning, a disc) in a mesh workspace, whose edges last
  several timesteps: the drawn poses (position and yaw) match the plan between timesteps too;
- a hand-edited plan in which two agents pass through each other in a corridor: the page
  reports, rings and lists the collision (agents 0 and 1, between times 2 and 3);
- the roadmap pictures (`--roadmap-only`, HTML and SVG) load without errors.

Exit codes: 0 passed, 1 failed, 77 skipped (Chromium not installed or not starting).
"""

import argparse
import json
import os
import pathlib
import subprocess
import sys

SKIP = 77
HERE = pathlib.Path(__file__).resolve().parent


def run(cmd, **kw):
    print("+ " + " ".join(str(c) for c in cmd), flush=True)
    r = subprocess.run([str(c) for c in cmd], capture_output=True, text=True, **kw)
    sys.stdout.write(r.stdout)
    sys.stdout.write(r.stderr)
    return r


class Suite:
    def __init__(self, args):
        self.mrmp = pathlib.Path(args.mrmp).resolve()
        self.source = pathlib.Path(args.source).resolve()
        self.work = pathlib.Path(args.workdir).resolve()
        self.work.mkdir(parents=True, exist_ok=True)
        self.failures = []
        self.skipped = None

    def path(self, name):
        return self.work / name

    def mrmp_ok(self, *args):
        r = run([self.mrmp, *args])
        if r.returncode != 0:
            self.failures.append("mrmp %s exited %d" % (args[0], r.returncode))
        return r

    def browser(self, *args):
        r = run([sys.executable, HERE / "browser-check.py", *args])
        if r.returncode == SKIP:
            self.skipped = r.stdout.strip().splitlines()[-1] if r.stdout.strip() else "skipped"
        elif r.returncode != 0:
            self.failures.append("browser-check %s %s failed" % (args[0], args[1]))
        return r

    def grid(self):
        m, s = self.path("grid.map"), self.path("grid.scen")
        self.mrmp_ok("generate", "map", "--kind", "random", "--width", "12", "--height", "12",
                     "--obstacles", "15", "--seed", "3", "--out", m)
        self.mrmp_ok("generate", "scen", "--map", m, "--agents", "6", "--seed", "3", "--out", s)
        plan, page = self.path("grid-plan.json"), self.path("grid.html")
        self.mrmp_ok("solve", "-m", m, "-a", s, "-k", "6", "-r", "2", "-s", "cbs", "-t", "120",
                     "-o", plan, "--render", page)
        if self.failures:
            return
        self.browser("check", page, "--plan", plan, "--expect-obstacles", "--no-conflicts")
        if self.skipped:
            return
        svg = self.path("grid-t3.svg")
        self.mrmp_ok("render", "-m", m, "-a", s, "-k", "6", "-r", "2", "--plan", plan, "--svg",
                     svg, "--time", "3")
        self.browser("load", svg)
        rm_page, rm_svg = self.path("roadmap-r4.html"), self.path("roadmap-r4.svg")
        self.mrmp_ok("render", "-m", m, "-r", "4", "--roadmap-only", "--out", rm_page, "--svg",
                     rm_svg)
        self.browser("load", rm_page)
        self.browser("load", rm_svg)

    def prm(self):
        data, models = self.source / "tests" / "data", self.source / "robots" / "models"
        problem = self.path("prm.yaml")
        problem.write_text("""name: render-prm
workspace:
  meshes:
    - {file: %s}
  bounds: [0, 0, 6, 3]
robots:
  - {name: car, urdf: %s, start: [1.0, 0.5, 0.0], goal: [5.0, 2.5, 1.57]}
  - {name: disc, urdf: %s, start: [5.0, 0.5, 0.0], goal: [1.0, 2.5, 0.0]}
rotation: true
roadmap: {kind: prm, vertices: 30, k: 6, seed: 3, speed: 0.5, angular_speed: 0.8}
edge_check: midpoint
""" % (data / "wall.obj", models / "car.urdf", models / "disc.urdf"))
        plan, page = self.path("prm-plan.json"), self.path("prm.html")
        self.mrmp_ok("solve", "--problem", problem, "-s", "cbs", "-t", "120", "-o", plan,
                     "--render", page)
        if not plan.exists():
            return
        doc = json.loads(plan.read_text())
        inside = sum(1 for a in doc["agents"] for st in a["steps"] if st["v"] == -1)
        turns = sum(1 for a in doc["agents"] for st in a["steps"] if abs(st.get("yaw", 0)) > 0.1)
        if inside == 0 or turns == 0:
            self.failures.append("the PRM plan has %d steps inside edges and %d turned poses: "
                                 "it does not test smooth motion" % (inside, turns))
        self.browser("check", page, "--plan", plan, "--expect-obstacles", "--no-conflicts")

    def collision(self):
        data = self.source / "tests" / "data"
        plan, page = self.path("collide-plan.json"), self.path("collide.html")
        # corridor-1x6 at r = 1: vertex i is cell (i, 0). Both agents walk straight through
        # each other: their footprints overlap half way through [2, 3].
        agents = []
        for a, cells in enumerate([range(6), range(5, -1, -1)]):
            steps = [{"t": t, "v": c, "x": c + 0.5, "y": 0.5} for t, c in enumerate(cells)]
            agents.append({"id": a, "start": steps[0]["v"], "goal": steps[-1]["v"], "cost": 5,
                           "steps": steps})
        plan.write_text(json.dumps({"agents": agents}))
        r = self.mrmp_ok("render", "-m", data / "corridor-1x6.map", "-a", data / "swap.scen",
                         "-k", "2", "--plan", plan, "--out", page)
        want = "conflict: agent 0 and agent 1 collide between times 2 and 3 at (3, 0.5)"
        if want not in r.stdout:
            self.failures.append("render did not print '%s'" % want)
        self.browser("check", page, "--plan", plan, "--expect-conflict", "0,1,2,3")


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--mrmp", required=True)
    p.add_argument("--source", default=str(HERE.parent))
    p.add_argument("--workdir", default="out/render-browser-test")
    suite = Suite(p.parse_args())
    probe = run([sys.executable, HERE / "browser-check.py", "probe"])
    if probe.returncode == SKIP:
        return SKIP  # browser-check printed the reason
    if probe.returncode != 0:
        print("FAIL: chromium probe failed")
        return 1
    for part in (suite.grid, suite.prm, suite.collision):
        part()
        if suite.skipped:
            return SKIP  # browser-check printed the reason
    if suite.failures:
        for f in suite.failures:
            print("FAIL: " + f)
        return 1
    print("render browser test: all pages passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
