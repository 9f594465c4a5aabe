#!/usr/bin/env python3
"""Checks pages written by `mrmp render` in headless Chromium, over the DevTools protocol on a
pipe (no network port). Python 3 standard library only.

  browser-check.py check PAGE.html --plan PLAN.json [--expect-obstacles]
                         [--expect-conflict A,B,T0,T1 ...] [--no-conflicts]
      Opens the page, steps the animation (seek to many times, the step button, playback) and
      fails on any script error, console error or network request, an empty drawing (no agents,
      agents of zero size or not on screen, a blank screenshot), or a frame where the drawn
      agent positions (read back from the DOM) differ from the positions computed here from the
      plan JSON. --expect-conflict: the page must report a conflict of agents A and B from T0
      to T1, ring it and mark both agents while it happens.
  browser-check.py probe
      Starts and stops Chromium: exit code 0, or 77 where it is missing or does not start.
  browser-check.py load PAGE.html
      Opens a page (a roadmap picture, any page) and fails on script errors or network requests.
  browser-check.py bench PAGE.html [--seconds S] [--speed X] [--max-load-s L] [--min-fps F]
      Measures the load time (navigation to the first frame drawn) and the frame rate while
      playing (requestAnimationFrame timing in the page), prints them as JSON and fails when
      they miss the given bounds.

Exit codes: 0 passed, 1 failed (one line per failure), 77 skipped: Chromium is not installed
or does not start (one line says which).
"""

import argparse
import json
import math
import os
import pathlib
import select
import shutil
import struct
import subprocess
import sys
import tempfile
import time
import zlib

SKIP = 77


class Skip(Exception):
    pass


class Failure(Exception):
    pass


def find_chromium():
    for name in [os.environ.get("CHROMIUM", ""), "chromium", "chromium-browser",
                 "google-chrome"]:
        if name and shutil.which(name):
            return shutil.which(name)
    return None


class Browser:
    """One headless Chromium, driven through --remote-debugging-pipe (fds 3 and 4)."""

    def __init__(self, width=1200, height=900):
        exe = find_chromium()
        if exe is None:
            raise Skip("chromium not found (Debian: apt-get install chromium; or set CHROMIUM)")
        self.profile = tempfile.mkdtemp(prefix="mrmp-chromium-")
        to_chrome_r, self._to_chrome = os.pipe()
        self._from_chrome, from_chrome_w = os.pipe()

        def child_fds():
            a, b = os.dup(to_chrome_r), os.dup(from_chrome_w)
            os.dup2(a, 3)
            os.dup2(b, 4)

        args = [exe, "--headless", "--no-sandbox", "--disable-gpu", "--remote-debugging-pipe",
                "--user-data-dir=" + self.profile, "--no-first-run", "--no-default-browser-check",
                "--disable-extensions", "--disable-background-networking", "--mute-audio",
                "--disable-background-timer-throttling", "--disable-renderer-backgrounding",
                "--disable-backgrounding-occluded-windows",
                "--window-size=%d,%d" % (width, height), "about:blank"]
        self.log = open(os.path.join(self.profile, "chromium.log"), "wb")
        try:
            self.proc = subprocess.Popen(args, pass_fds=(3, 4), preexec_fn=child_fds,
                                         stdin=subprocess.DEVNULL, stdout=self.log,
                                         stderr=self.log)
        except OSError as e:
            raise Skip("chromium does not start: %s" % e)
        os.close(to_chrome_r)
        os.close(from_chrome_w)
        self._buf = b""
        self._next_id = 0
        self.events = []
        self.session = None
        try:
            target = self.call("Target.createTarget", {"url": "about:blank"}, timeout=30)
        except (Failure, OSError) as e:
            self.close()
            raise Skip("chromium does not start: %s" % e)
        attached = self.call("Target.attachToTarget",
                             {"targetId": target["targetId"], "flatten": True})
        self.session = attached["sessionId"]
        for domain in ("Page", "Runtime", "Log", "Network"):
            self.call(domain + ".enable")
        self.call("Emulation.setDeviceMetricsOverride",
                  {"width": width, "height": height, "deviceScaleFactor": 1, "mobile": False})

    def _send(self, message):
        data = json.dumps(message).encode() + b"\0"
        while data:
            data = data[os.write(self._to_chrome, data):]

    def _receive(self, deadline):
        while b"\0" not in self._buf:
            left = deadline - time.monotonic()
            if left <= 0:
                raise Failure("chromium did not answer in time")
            ready, _, _ = select.select([self._from_chrome], [], [], left)
            if not ready:
                continue
            chunk = os.read(self._from_chrome, 1 << 20)
            if not chunk:
                try:
                    code = self.proc.wait(timeout=5)
                except subprocess.TimeoutExpired:
                    code = "none yet"
                raise Failure("chromium closed the pipe (exit code %s)" % code)
            self._buf += chunk
        message, self._buf = self._buf.split(b"\0", 1)
        return json.loads(message)

    def call(self, method, params=None, timeout=60):
        self._next_id += 1
        message = {"id": self._next_id, "method": method, "params": params or {}}
        if self.session is not None and not method.startswith(("Target.", "Browser.")):
            message["sessionId"] = self.session
        self._send(message)
        deadline = time.monotonic() + timeout
        while True:
            reply = self._receive(deadline)
            if reply.get("id") == self._next_id:
                if "error" in reply:
                    raise Failure("%s: %s" % (method, reply["error"].get("message")))
                return reply.get("result", {})
            if "method" in reply:
                self.events.append(reply)

    def wait_event(self, method, timeout=60):
        deadline = time.monotonic() + timeout
        for i, e in enumerate(self.events):
            if e["method"] == method:
                return self.events.pop(i)
        while True:
            reply = self._receive(deadline)
            if reply.get("method") == method:
                return reply
            if "method" in reply:
                self.events.append(reply)

    def evaluate(self, expression, timeout=60):
        result = self.call("Runtime.evaluate", {"expression": expression, "returnByValue": True,
                                                "awaitPromise": True}, timeout=timeout)
        if "exceptionDetails" in result:
            d = result["exceptionDetails"]
            text = d.get("exception", {}).get("description") or d.get("text")
            raise Failure("script error while testing: %s" % text)
        return result["result"].get("value")

    def open(self, path, timeout=60):
        """Navigates to a local file; returns the seconds until its load event."""
        url = pathlib.Path(path).resolve().as_uri()
        start = time.monotonic()
        self.call("Page.navigate", {"url": url})
        self.wait_event("Page.loadEventFired", timeout)
        return time.monotonic() - start

    def problems(self):
        """Script errors, console errors and network requests seen so far, one line each."""
        out = []
        for e in self.events:
            m, p = e["method"], e.get("params", {})
            if m == "Runtime.exceptionThrown":
                d = p.get("exceptionDetails", {})
                out.append("script error: %s" %
                           (d.get("exception", {}).get("description") or d.get("text")))
            elif m == "Runtime.consoleAPICalled" and p.get("type") in ("error", "assert"):
                args = " ".join(str(a.get("value", a.get("description", ""))) for a in
                                p.get("args", []))
                out.append("console error: %s" % args)
            elif m == "Log.entryAdded" and p.get("entry", {}).get("level") == "error":
                out.append("browser error: %s" % p["entry"].get("text"))
            elif m == "Network.requestWillBeSent":
                url = p.get("request", {}).get("url", "")
                if not url.startswith(("file:", "data:", "about:")):
                    out.append("network request: %s" % url)
        return out

    def screenshot(self):
        import base64
        data = self.call("Page.captureScreenshot", {"format": "png"})["data"]
        return decode_png(base64.b64decode(data))

    def close(self):
        try:
            if self.proc.poll() is None:
                self.session = None
                try:
                    self.call("Browser.close", timeout=5)
                except Exception:
                    pass
                try:
                    self.proc.wait(timeout=10)
                except subprocess.TimeoutExpired:
                    self.proc.kill()
                    self.proc.wait()
        finally:
            for fd in (self._to_chrome, self._from_chrome):
                try:
                    os.close(fd)
                except OSError:
                    pass
            self.log.close()
            shutil.rmtree(self.profile, ignore_errors=True)


def decode_png(data):
    """(width, height, rows of (r, g, b) tuples) of an 8-bit RGB or RGBA PNG."""
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise Failure("the screenshot is not a PNG")
    pos, idat, width, height, channels = 8, b"", 0, 0, 0
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            width, height, depth, colour = struct.unpack(">IIBB", body[:10])
            if depth != 8 or colour not in (2, 6):
                raise Failure("unexpected screenshot format")
            channels = 3 if colour == 2 else 4
        elif kind == b"IDAT":
            idat += body
        pos += 12 + length
    raw = zlib.decompress(idat)
    stride = width * channels
    rows, prev = [], bytearray(stride)
    for y in range(height):
        f = raw[y * (stride + 1)]
        line = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - channels] if i >= channels else 0
            b = prev[i]
            c = prev[i - channels] if i >= channels else 0
            if f == 1:
                line[i] = (line[i] + a) & 255
            elif f == 2:
                line[i] = (line[i] + b) & 255
            elif f == 3:
                line[i] = (line[i] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append([tuple(line[x * channels:x * channels + 3]) for x in range(width)])
        prev = line
    return width, height, rows


# The plan, read independently of the page: positions at any time from the plan's own x, y, yaw.

def load_plan(path):
    with open(path) as f:
        doc = json.load(f)
    agents = []
    for a in doc["agents"]:
        steps = sorted(a["steps"], key=lambda s: s["t"])
        agents.append([(s["t"], s["x"], s["y"], s.get("yaw", 0.0)) for s in steps])
    return agents


def plan_position(steps, t):
    if t <= steps[0][0]:
        return steps[0][1:]
    for (t0, x0, y0, w0), (t1, x1, y1, w1) in zip(steps, steps[1:]):
        if t0 <= t < t1:
            s = (t - t0) / (t1 - t0)
            dw = math.remainder(w1 - w0, 2 * math.pi)
            return (x0 + s * (x1 - x0), y0 + s * (y1 - y0), w0 + s * dw)
    return steps[-1][1:]


def world(frame, x, y):
    return (x + frame["minX"], frame["maxY"] - y if frame["yUp"] else y + frame["minY"])


def compare_frame(drawn, plan, frame, failures, label):
    t = drawn["t"]
    if len(drawn["agents"]) != len(plan):
        failures.append("%s: %d agents drawn, the plan has %d" %
                        (label, len(drawn["agents"]), len(plan)))
        return
    for i, (d, steps) in enumerate(zip(drawn["agents"], plan)):
        wx, wy = world(frame, d["x"], d["y"])
        px, py, pyaw = plan_position(steps, t)
        yaw = math.radians(-d["deg"] if frame["yUp"] else d["deg"])
        dyaw = abs(math.remainder(yaw - pyaw, 2 * math.pi))
        if math.hypot(wx - px, wy - py) > 2e-3 or dyaw > 2e-3:
            failures.append("%s: agent %d drawn at (%.4f, %.4f, yaw %.4f) at time %.3f, the "
                            "plan has (%.4f, %.4f, yaw %.4f)" %
                            (label, i, wx, wy, yaw, t, px, py, pyaw))


def check_drawing(b, args, failures):
    """The drawing is not empty: agents of non-zero size on screen, obstacles and roadmap drawn,
    the screenshot shows each agent in its colour."""
    info = b.evaluate("""(() => {
      const out = {agents: [], layers: {}};
      document.getElementById('show-labels').checked = false;
      document.getElementById('show-labels').dispatchEvent(new Event('change'));
      for (const g of document.querySelectorAll('#agents > g')) {
        const box = g.getBoundingClientRect();
        const m = g.getScreenCTM();
        const hitEl = document.elementFromPoint(m.e, m.f);
        out.agents.push({w: box.width, h: box.height, sx: m.e, sy: m.f,
                         colour: g.querySelector('polygon').getAttribute('fill'),
                         top: hitEl ? hitEl.closest('#agents > g') === g : false});
      }
      for (const id of ['obstacles', 'roadmaps', 'goals']) {
        const e = document.getElementById(id);
        const box = e ? e.getBoundingClientRect() : {width: 0, height: 0};
        out.layers[id] = {w: box.width, h: box.height, children: e ? e.childElementCount : 0};
      }
      const stage = document.getElementById('stage').getBoundingClientRect();
      out.stage = [stage.left, stage.top, stage.width, stage.height];
      return out;
    })()""")
    if not info["agents"]:
        failures.append("no agents drawn")
    if info["stage"][2] < 100 or info["stage"][3] < 100:
        failures.append("the drawing is %gx%g px" % (info["stage"][2], info["stage"][3]))
    for name in ["roadmaps", "goals"] + (["obstacles"] if args.expect_obstacles else []):
        layer = info["layers"][name]
        # A roadmap of one row is a line: its box has no height.
        if max(layer["w"], layer["h"]) <= 1 or (name == "obstacles" and min(layer["w"],
                                                                          layer["h"]) <= 0):
            failures.append("the %s layer is empty" % name)
    width, height, rows = b.screenshot()
    for i, a in enumerate(info["agents"]):
        if a["w"] <= 1 or a["h"] <= 1:
            failures.append("agent %d is drawn %gx%g px" % (i, a["w"], a["h"]))
            continue
        if not a["top"]:
            failures.append("agent %d is not the topmost element at its position" % i)
        x, y = int(round(a["sx"])), int(round(a["sy"]))
        if not (0 <= x < width and 0 <= y < height):
            failures.append("agent %d is off screen at (%d, %d)" % (i, x, y))
            continue
        want = tuple(int(a["colour"][k:k + 2], 16) for k in (1, 3, 5))
        # Filled at 85% opacity over the white page (and a roadmap line or dot).
        expect = tuple(0.85 * c + 0.15 * 255 for c in want)
        got = rows[y][x]
        if max(abs(g - e) for g, e in zip(got, expect)) > 50:
            failures.append("agent %d: the screenshot shows %s at its centre, not its colour %s" %
                            (i, got, a["colour"]))
    colours = set()
    left, top, w, h = (int(v) for v in info["stage"])
    for y in range(max(top, 0), min(top + h, height), 4):
        for x in range(max(left, 0), min(left + w, width), 4):
            colours.add(rows[y][x])
    if len(colours) < 3:
        failures.append("the screenshot of the drawing is blank (%d colours)" % len(colours))


def run_check(args):
    plan = load_plan(args.plan)
    b = Browser()
    failures = []
    try:
        b.open(args.page)
        b.evaluate("new Promise(r => { const f = () => window.mrmp && mrmp.ready() ? r() : "
                   "requestAnimationFrame(f); f(); })", timeout=30)
        frame = b.evaluate("mrmp.frame")
        horizon = b.evaluate("mrmp.horizon")
        plan_end = max(s[-1][0] for s in plan)
        if horizon != plan_end:
            failures.append("the page's horizon is %s, the plan ends at %s" % (horizon, plan_end))
        check_drawing(b, args, failures)
        # Seek to every quarter timestep and a little beyond the end.
        times = [k / 4 for k in range(0, 4 * horizon + 9)]
        frames = b.evaluate("(%s).map(t => { mrmp.seek(t); return mrmp.drawn(); })" %
                            json.dumps(times))
        for f in frames:
            compare_frame(f, plan, frame, failures, "seek(%g)" % f["t"])
        # The step buttons.
        stepped = b.evaluate("""(() => { mrmp.seek(0); const out = [];
            for (let i = 0; i < 3; ++i) { document.getElementById('fwd').click();
                                          out.push(mrmp.drawn()); }
            document.getElementById('back').click(); out.push(mrmp.drawn()); return out; })()""")
        want = [min(1, horizon), min(2, horizon), min(3, horizon), max(min(3, horizon) - 1, 0)]
        for f, w in zip(stepped, want):
            if abs(f["t"] - w) > 1e-9:
                failures.append("the step buttons went to time %s, not %s" % (f["t"], w))
            compare_frame(f, plan, frame, failures, "step to %g" % w)
        # Playback: time advances and every frame drawn on the way matches the plan.
        played = b.evaluate("""new Promise(r => { mrmp.seek(0); mrmp.setSpeed(8);
            document.getElementById('play').click(); const out = [];
            const f = () => { out.push(mrmp.drawn());
              if (out.length < 40 && mrmp.playing()) requestAnimationFrame(f);
              else { mrmp.pause(); r(out); } };
            requestAnimationFrame(f); })""")
        if not any(f["t"] > 0 for f in played):
            failures.append("playing did not advance the time")
        for f in played:
            compare_frame(f, plan, frame, failures, "playing at %g" % f["t"])
        # Trails: painted up to the end, none left after going back to the start.
        painted = b.evaluate("""(() => { const count = () => {
              const c = document.getElementById('trail-canvas');
              const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
              let k = 0;
              for (let i = 3; i < d.length; i += 4) if (d[i]) ++k;
              return k; };
            mrmp.seek(mrmp.horizon); const end = count(); mrmp.seek(0);
            return [end, count()]; })()""")
        moves = any(s[0][1:3] != s[-1][1:3] for s in plan)
        if moves and painted[0] == 0:
            failures.append("no trail painted at the end of the plan")
        if painted[1] != 0:
            failures.append("trails left on the canvas after going back to time 0 (%d pixels)" %
                            painted[1])
        check_conflicts(b, args, failures)
        errors = b.evaluate("mrmp.errors()")
        failures += ["page error: %s" % e for e in errors]
        failures += b.problems()
    finally:
        b.close()
    return report(failures, "%s: %d agents, %d frames compared with the plan" %
                  (args.page, len(plan), len(frames) + len(stepped) + len(played)))


def check_conflicts(b, args, failures):
    conflicts = b.evaluate("mrmp.conflicts()")
    if args.no_conflicts and conflicts:
        failures.append("the page reports conflicts in a plan without any: %s" %
                        conflicts[0]["text"])
    for spec in args.expect_conflict:
        a, bb, t0, t1 = (float(v) for v in spec.split(","))
        found = [i for i, c in enumerate(conflicts)
                 if c["a"] == a and c["b"] == bb and c["t0"] == t0 and c["t1"] == t1]
        if not found:
            failures.append("the page does not report agents %g and %g colliding from %g to %g "
                            "(it reports: %s)" % (a, bb, t0, t1,
                                                  "; ".join(c["text"] for c in conflicts) or
                                                  "none"))
            continue
        mid = (t0 + t1) / 2
        shown = b.evaluate("(() => { mrmp.seek(%r); return mrmp.drawn(); })()" % mid)
        if found[0] not in shown["markers"]:
            failures.append("the conflict of agents %g and %g is not ringed at time %g" %
                            (a, bb, mid))
        for agent in (int(a), int(bb)):
            if not shown["agents"][agent]["hit"]:
                failures.append("agent %d is not marked as colliding at time %g" % (agent, mid))
        listed = b.evaluate("document.getElementById('conflict-list').textContent")
        if conflicts[found[0]]["text"] not in listed:
            failures.append("the conflict list does not name the conflict of agents %g and %g" %
                            (a, bb))
        far = b.evaluate("(() => { mrmp.seek(%r); return mrmp.drawn(); })()" %
                         (t1 + 2 if t1 + 2 <= b.evaluate("mrmp.horizon") else max(t0 - 2, 0)))
        if abs(far["t"] - mid) > 1 and found[0] in far["markers"]:
            failures.append("the conflict of agents %g and %g is still ringed at time %g" %
                            (a, bb, far["t"]))


def run_probe(args):
    Browser().close()
    print("ok: chromium starts (%s)" % find_chromium())
    return 0


def run_load(args):
    b = Browser()
    failures = []
    try:
        b.open(args.page)
        b.evaluate("new Promise(r => requestAnimationFrame(() => requestAnimationFrame(r)))")
        failures += ["page error: %s" % e for e in b.evaluate("window.mrmpErrors || []")]
        failures += b.problems()
        _, _, rows = b.screenshot()
        if len({px for row in rows[::8] for px in row[::8]}) < 3:
            failures.append("the page is blank")
    finally:
        b.close()
    return report(failures, "%s: loaded without errors" % args.page)


def run_bench(args):
    b = Browser()
    failures = []
    try:
        start = time.monotonic()
        load_s = b.open(args.page, timeout=120)
        b.evaluate("new Promise(r => { const f = () => window.mrmp && mrmp.ready() ? r() : "
                   "requestAnimationFrame(f); f(); })", timeout=120)
        first_frame_s = time.monotonic() - start
        page_ready_ms = b.evaluate("mrmp.readyMs()")
        info = b.evaluate("({agents: mrmp.agents, horizon: mrmp.horizon, bytes: "
                          "document.documentElement.outerHTML.length})")
        speed = args.speed or max(1.0, info["horizon"] / 10.0)
        fps = b.evaluate("mrmp.benchmark(%r, %r)" % (args.seconds, speed),
                         timeout=args.seconds + 60)
        failures += ["page error: %s" % e for e in b.evaluate("mrmp.errors()")]
        failures += b.problems()
    finally:
        b.close()
    result = {"page": args.page, "page_bytes": os.path.getsize(args.page),
              "agents": info["agents"], "horizon": info["horizon"],
              "load_event_s": round(load_s, 3), "first_frame_s": round(first_frame_s, 3),
              "page_ready_ms": round(page_ready_ms, 1), "speed_steps_per_s": speed,
              "fps_mean": round(fps["fps"], 1), "fps_min_1s": fps["min_fps_1s"],
              "worst_frame_ms": round(fps["worst_frame_ms"], 1), "frames": fps["frames"],
              "seconds": round(fps["seconds"], 2)}
    print(json.dumps(result))
    if args.max_load_s is not None and first_frame_s > args.max_load_s:
        failures.append("first frame after %.2f s, over %.2f s" % (first_frame_s, args.max_load_s))
    if args.min_fps is not None and (fps["min_fps_1s"] or 0) < args.min_fps:
        failures.append("%s frames in the slowest second, under %g" %
                        (fps["min_fps_1s"], args.min_fps))
    return report(failures, "%s: %.1f fps" % (args.page, fps["fps"]))


def report(failures, ok_line):
    if failures:
        shown = failures[:20]
        for f in shown:
            print("FAIL: " + f)
        if len(failures) > len(shown):
            print("FAIL: ... and %d more" % (len(failures) - len(shown)))
        return 1
    print("ok: " + ok_line)
    return 0


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    sub = p.add_subparsers(dest="command", required=True)
    c = sub.add_parser("check")
    c.add_argument("page")
    c.add_argument("--plan", required=True)
    c.add_argument("--expect-obstacles", action="store_true")
    c.add_argument("--expect-conflict", action="append", default=[], metavar="A,B,T0,T1")
    c.add_argument("--no-conflicts", action="store_true")
    c.set_defaults(run=run_check)
    pr = sub.add_parser("probe")
    pr.set_defaults(run=run_probe)
    lo = sub.add_parser("load")
    lo.add_argument("page")
    lo.set_defaults(run=run_load)
    be = sub.add_parser("bench")
    be.add_argument("page")
    be.add_argument("--seconds", type=float, default=5.0)
    be.add_argument("--speed", type=float, default=0.0)
    be.add_argument("--max-load-s", type=float)
    be.add_argument("--min-fps", type=float)
    be.set_defaults(run=run_bench)
    args = p.parse_args()
    try:
        return args.run(args)
    except Skip as e:
        print("SKIP: " + str(e))
        return SKIP
    except Failure as e:
        print("FAIL: " + str(e))
        return 1


if __name__ == "__main__":
    sys.exit(main())
