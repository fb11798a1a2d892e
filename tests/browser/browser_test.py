#!/usr/bin/python3
"""Browser tests of the replay page and of report.html in headless Chromium (docs/replay.md).

Usage:  browser_test.py replay RTPLAN PROBE WORKDIR
        browser_test.py report RTPLAN WORKDIR

One Chromium per run, driven through the DevTools protocol over a pipe (--remote-debugging-pipe:
commands on fd 3, answers on fd 4, each a JSON text ended by a NUL byte), so that the browser
starts once (seconds on a loaded machine) and every check is one protocol call.

replay: `rtplan run --scenario maze --planner rt_fmt --samples 4500 --seed 1 --experiment 3
        --replay r.html --json`; the page loads with no console error or exception; its frame
        count equals the record's ticks; after scrubbing to tick k the robot's drawn position
        (read back through the page's view) equals the position an independent TrialSimulation
        run (PROBE) gives at tick k; a screenshot is not blank (PNG decoded here).
report: `rtplan experiment report_suite.json`; report.html loads with no error, every figure
        is decoded, every link resolves (anchors in the page, files beside it), and each linked
        replay page loads without error and has as many frames as its trial has ticks.

Exit status 77 (ctest SKIP_RETURN_CODE) when chromium is not installed.
"""

from __future__ import annotations

import base64
import fcntl
import json
import os
import select
import shutil
import struct
import subprocess
import sys
import time
import zlib
from pathlib import Path
from urllib.parse import urldefrag, urlparse
from urllib.request import url2pathname

HERE = Path(__file__).resolve().parent
SKIP = 77
MAX_REPLAY_BYTES = 2 * 1024 * 1024
WIDTH, HEIGHT = 1200, 800


class Failure(Exception):
    pass


START = time.monotonic()


def check(condition: bool, message: str) -> None:
    if not condition:
        raise Failure(message)
    print(f"ok ({time.monotonic() - START:.1f} s): {message}")


# ---- The browser, over the DevTools protocol ----


class Browser:
    def __init__(self, chromium: str, profile: Path, log: Path):
        to_browser_r, self._to_browser = os.pipe()
        self._from_browser, from_browser_w = os.pipe()
        # The child's ends above 4 first, so that moving them onto 3 and 4 cannot clobber one.
        to_browser_r = fcntl.fcntl(to_browser_r, fcntl.F_DUPFD, 10)
        from_browser_w = fcntl.fcntl(from_browser_w, fcntl.F_DUPFD, 10)

        def plumb() -> None:  # in the child: the protocol's fds 3 and 4
            os.dup2(to_browser_r, 3)
            os.dup2(from_browser_w, 4)

        argv = [chromium, "--headless=new", "--no-sandbox", "--disable-gpu",
                f"--user-data-dir={profile}", "--remote-debugging-pipe", "--no-first-run",
                "--disable-dev-shm-usage",  # a container's small /dev/shm
                "--disable-extensions", "--mute-audio", f"--window-size={WIDTH},{HEIGHT}",
                "about:blank"]
        self.log = log
        with open(log, "wb") as stderr:
            self.process = subprocess.Popen(argv, preexec_fn=plumb, stdout=subprocess.DEVNULL,
                                            stderr=stderr, close_fds=True, pass_fds=(3, 4))
        for fd in (to_browser_r, from_browser_w):
            os.close(fd)
        self._buffer = b""
        self._next_id = 0
        self.events: list[dict] = []
        target = self.call("Target.createTarget", {"url": "about:blank"})["targetId"]
        self.session = self.call("Target.attachToTarget",
                                 {"targetId": target, "flatten": True})["sessionId"]
        for domain in ("Page", "Runtime", "Log"):
            self.call(f"{domain}.enable", session=True)
        self.call("Emulation.setDeviceMetricsOverride",
                  {"width": WIDTH, "height": HEIGHT, "deviceScaleFactor": 1, "mobile": False},
                  session=True)

    def _read_message(self, deadline: float) -> dict:
        while b"\0" not in self._buffer:
            left = deadline - time.monotonic()
            if left <= 0 or not select.select([self._from_browser], [], [], left)[0]:
                raise Failure("chromium did not answer in time")
            chunk = os.read(self._from_browser, 1 << 20)
            if not chunk:
                raise Failure("chromium closed the protocol pipe")
            self._buffer += chunk
        text, self._buffer = self._buffer.split(b"\0", 1)
        return json.loads(text)

    def call(self, method: str, params: dict | None = None, session: bool = False,
             timeout: float = 60.0) -> dict:
        self._next_id += 1
        message = {"id": self._next_id, "method": method, "params": params or {}}
        if session:
            message["sessionId"] = self.session
        os.write(self._to_browser, json.dumps(message).encode() + b"\0")
        deadline = time.monotonic() + timeout
        while True:
            answer = self._read_message(deadline)
            if answer.get("id") == self._next_id:
                if "error" in answer:
                    raise Failure(f"{method}: {answer['error']}")
                return answer.get("result", {})
            self.events.append(answer)

    def wait_for(self, method: str, timeout: float = 60.0) -> dict:
        deadline = time.monotonic() + timeout
        for i, event in enumerate(self.events):
            if event.get("method") == method:
                return self.events.pop(i)
        while True:
            event = self._read_message(deadline)
            if event.get("method") == method:
                return event
            self.events.append(event)

    def load(self, url: str) -> None:
        self.events.clear()
        self.call("Page.navigate", {"url": url}, session=True)
        self.wait_for("Page.loadEventFired")

    def evaluate(self, expression: str):
        result = self.call("Runtime.evaluate", {"expression": expression, "returnByValue": True},
                           session=True)
        if "exceptionDetails" in result:
            raise Failure(f"evaluating {expression[:60]}...: {result['exceptionDetails']}")
        return result["result"].get("value")

    def errors(self) -> list[str]:
        """Console errors, uncaught exceptions and failed loads since the last load()."""
        found = []
        for event in self.events:
            method, params = event.get("method"), event.get("params", {})
            if method == "Runtime.exceptionThrown":
                found.append(f"exception: {params['exceptionDetails'].get('text')}")
            elif method == "Runtime.consoleAPICalled" and params.get("type") == "error":
                found.append("console.error: " + " ".join(
                    str(a.get("value", a.get("description"))) for a in params.get("args", [])))
            elif method == "Log.entryAdded" and params["entry"].get("level") == "error":
                found.append(f"log: {params['entry'].get('text')} {params['entry'].get('url', '')}")
        return found

    def screenshot(self) -> bytes:
        # At half scale: the pure-Python PNG decoding below stays well under a second.
        clip = {"x": 0, "y": 0, "width": WIDTH, "height": HEIGHT, "scale": 0.5}
        return base64.b64decode(self.call("Page.captureScreenshot",
                                          {"format": "png", "clip": clip}, session=True)["data"])

    def close(self) -> None:
        try:
            self.call("Browser.close", timeout=5.0)
        except Failure:
            pass
        try:
            self.process.wait(timeout=10)
        except subprocess.TimeoutExpired:
            self.process.kill()
            self.process.wait()
        os.close(self._to_browser)
        os.close(self._from_browser)


# ---- PNG (8-bit RGB or RGBA, non-interlaced: what Chromium writes), decoded with zlib ----


def png_pixels(png: bytes) -> tuple[int, int, int, list[bytes]]:
    """Width, height, bytes per pixel and the rows, after undoing the scanline filters."""
    if png[:8] != b"\x89PNG\r\n\x1a\n":
        raise Failure("the screenshot is not a PNG")
    pos, idat, header = 8, b"", None
    while pos < len(png):
        length, kind = struct.unpack(">I4s", png[pos:pos + 8])
        body = png[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            header = struct.unpack(">IIBBBBB", body)
        elif kind == b"IDAT":
            idat += body
        pos += 12 + length
    width, height, depth, colour, _, _, interlace = header
    if depth != 8 or colour not in (2, 6) or interlace != 0:
        raise Failure(f"unexpected PNG format: depth {depth}, colour type {colour}")
    bpp = 3 if colour == 2 else 4
    raw = zlib.decompress(idat)
    stride = width * bpp
    rows, previous = [], bytearray(stride)
    for y in range(height):
        kind = raw[y * (stride + 1)]
        line = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - bpp] if i >= bpp else 0
            b = previous[i]
            c = previous[i - bpp] if i >= bpp else 0
            if kind == 1:
                line[i] = (line[i] + a) & 255
            elif kind == 2:
                line[i] = (line[i] + b) & 255
            elif kind == 3:
                line[i] = (line[i] + (a + b) // 2) & 255
            elif kind == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(bytes(line))
        previous = line
    return width, height, bpp, rows


def screenshot_stats(png: bytes) -> tuple[int, float]:
    """Distinct colours, and the share of pixels that are not the most common colour."""
    width, height, bpp, rows = png_pixels(png)
    counts: dict[bytes, int] = {}
    for row in rows:
        for i in range(0, len(row), bpp):
            key = row[i:i + 3]
            counts[key] = counts.get(key, 0) + 1
    background = max(counts.values())
    return len(counts), 1.0 - background / (width * height)


# ---- The tests ----


def start(argv: list[str]) -> subprocess.Popen:
    """A program run while the browser starts (which takes seconds on a loaded machine)."""
    return subprocess.Popen(argv, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)


def finish(process: subprocess.Popen) -> str:
    out, err = process.communicate()
    if process.returncode != 0:
        raise Failure(f"{' '.join(process.args)} failed ({process.returncode}): {err.strip()}")
    return out


def start_replay(rtplan: str, probe: str, work: Path) -> list[subprocess.Popen]:
    trial = ["--scenario", "maze", "--planner", "rt_fmt", "--samples", "4500", "--seed", "1",
             "--experiment", "3"]
    return [start([rtplan, "run", *trial, "--replay", str(work / "r.html"), "--json"]),
            start([probe, "maze", "rt_fmt", "4500", "1", "3"])]


def test_replay(browser: Browser, processes: list[subprocess.Popen], work: Path) -> None:
    page = work / "r.html"
    record = json.loads(finish(processes[0]))
    truth = json.loads(finish(processes[1]))
    size = page.stat().st_size
    check(size <= MAX_REPLAY_BYTES, f"replay of the 4500-sample maze Exp 3 trial: {size} bytes "
          f"<= {MAX_REPLAY_BYTES}")
    ticks = record["ticks"]
    wanted = sorted({1, 2, 100, ticks // 2, ticks - 1, ticks})
    check(truth["ticks"] == ticks, f"the probe's trial has the record's {ticks} ticks")

    browser.load(page.as_uri() + "#test=" + ",".join(map(str, wanted)))
    errors = browser.errors()
    result = json.loads(browser.evaluate("document.getElementById('replay-test').textContent"))
    dom_errors = browser.evaluate("document.getElementById('replay-errors').textContent")
    check(not errors and not result["errors"] and not dom_errors,
          f"the replay page loads with no console error ({errors + result['errors']})")
    check(result["frames"] == ticks, f"frames {result['frames']} == record ticks {ticks}")
    for item in result["checks"]:
        k = item["tick"]
        x, y = truth["positions"][k - 1]
        dx, dy = item["drawn"][0] - x, item["drawn"][1] - y
        # The page stores the robot to 1 mm.
        check(abs(dx) <= 6e-4 and abs(dy) <= 6e-4,
              f"tick {k}: robot drawn at ({item['drawn'][0]:.4f}, {item['drawn'][1]:.4f}), "
              f"simulated at ({x:.4f}, {y:.4f})")
    last = result["checks"][-1]
    nodes = record["tree_nodes"]
    check(last["tree_edges"] == nodes - 1,
          f"the last tick draws {last['tree_edges']} tree edges: the record's {nodes} nodes but "
          "the root")

    controls = browser.evaluate("""(() => {
      const key = (k, extra) => document.dispatchEvent(
          new KeyboardEvent("keydown", Object.assign({key: k, bubbles: true}, extra || {})));
      const scrubber = document.getElementById("scrubber");
      scrubber.value = "50";
      scrubber.dispatchEvent(new Event("input"));
      const out = {scrubbed: replay.tick()};
      key("ArrowRight"); out.right = replay.tick();
      key("ArrowLeft", {shiftKey: true}); out.shiftLeft = replay.tick();
      key("End"); out.end = replay.tick();
      key("2"); out.treeOff = replay.drawn.treeEdges;
      key("2"); out.treeOn = replay.drawn.treeEdges;
      key(" "); out.playing = document.getElementById("play").textContent;
      key(" "); out.paused = document.getElementById("play").textContent;
      return out;
    })()""")
    check(controls["scrubbed"] == 50 and controls["right"] == 51 and controls["shiftLeft"] == 41
          and controls["end"] == ticks, f"scrubber and keys move the tick: {controls}")
    check(controls["treeOff"] == 0 and controls["treeOn"] == nodes - 1,
          "key 2 hides the tree layer and shows it again")
    check("pause" in controls["playing"] and "play" in controls["paused"],
          "space starts and stops playing")
    browser.evaluate(f"replay.setTick({ticks // 2})")  # the page's own scrubbing entry point
    png = browser.screenshot()
    (work / "replay.png").write_bytes(png)
    colours, covered = screenshot_stats(png)
    check(colours >= 16 and covered >= 0.05,
          f"the screenshot is not blank: {colours} distinct colours, {100 * covered:.1f} % of "
          "the pixels not the background")


def start_report(rtplan: str, work: Path) -> list[subprocess.Popen]:
    return [start([rtplan, "experiment", str(HERE / "report_suite.json"), "--out",
                   str(work / "experiment"), "--jobs", "2", "--quiet"])]


def test_report(browser: Browser, processes: list[subprocess.Popen], work: Path) -> None:
    out = work / "experiment"
    finish(processes[0])
    report = out / "report.html"
    check(report.is_file(), "rtplan experiment wrote report.html")
    browser.load(report.as_uri())
    errors = browser.errors()
    check(not errors, f"report.html loads with no console error ({errors})")
    images = browser.evaluate(
        "Array.from(document.images).map(i => [i.complete && i.naturalWidth > 0, i.alt])")
    check(len(images) > 0 and all(ok for ok, _ in images),
          f"all {len(images)} figures of report.html are decoded")
    links = browser.evaluate("Array.from(document.querySelectorAll('a[href]'))"
                             ".map(a => a.getAttribute('href'))")
    ids = set(browser.evaluate("Array.from(document.querySelectorAll('[id]')).map(e => e.id)"))
    replays = []
    for href in links:
        target, fragment = urldefrag(href)
        if not target:
            check(fragment in ids, f"link #{fragment} has its anchor")
            continue
        check(not urlparse(href).scheme and not href.startswith("/"),
              f"link {href} is relative (the report works offline)")
        path = out / url2pathname(target)
        check(path.is_file(), f"link {href} resolves to a file")
        if target.startswith("replays/"):
            replays.append(target)
    check(len(replays) > 0, f"report.html links {len(replays)} replays")
    keys = {}
    for line in (out / "trials.jsonl").read_text().splitlines():
        t = json.loads(line)
        keys[t["key"]] = t
    index = json.loads((out / "replays" / "index.json").read_text())
    for entry in index["replays"]:
        check(entry["file"] in replays, f"the replay of {entry['key']} is linked")
        browser.load((out / entry["file"]).as_uri() + "#test=1")
        errors = browser.errors()
        result = json.loads(browser.evaluate(
            "document.getElementById('replay-test').textContent"))
        ticks = keys[entry["key"]]["ticks"]
        check(not errors and not result["errors"] and result["frames"] == ticks,
              f"{entry['file']} loads with no error and has {ticks} frames")


def main(argv: list[str]) -> int:
    chromium = shutil.which("chromium")
    if chromium is None:
        print("SKIPPED: chromium is not installed (scripts/install-deps.sh installs it)")
        return SKIP
    mode = argv[0]
    work = Path(argv[-1])
    shutil.rmtree(work, ignore_errors=True)
    work.mkdir(parents=True)
    processes = (start_replay(argv[1], argv[2], work) if mode == "replay"
                 else start_report(argv[1], work))
    browser = None
    try:
        browser = Browser(chromium, work / "profile", work / "chromium.log")
        (test_replay if mode == "replay" else test_report)(browser, processes, work)
    except Failure as exc:
        print(f"FAILED: {exc}")
        log = work / "chromium.log"
        if log.is_file():  # what the browser said, for a failure seen only under load
            print("chromium's stderr (last lines):\n" + "\n".join(
                log.read_text(errors="replace").splitlines()[-15:]))
        return 1
    finally:
        for process in processes:
            if process.poll() is None:
                process.kill()
                process.wait()
        if browser is not None:
            browser.close()
        print(f"browser test '{mode}': {time.monotonic() - START:.1f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
