"""The web view's speed, in Debian's headless Chromium: the time from a key
to its new frame on the page, and the bytes a frame costs on the wire, for
the view's binary frames beside the base64 state path (JPEG frames as data
URLs in trame's state), at 960x600 on the built-in building.

Both servers run at once and the presses alternate between them, so that
the machine's load falls on both alike. A press's latency: from the
keydown's own time in the page (event.timeStamp) to the load of the first
frame that follows it (the image decoded, ready to be painted). Bytes: what
the page's websocket received while the camera moved, over the frames shown.

    PYTHONPATH=... python bench_web.py --presses 30 --json web.json
(run under an X display: the servers render off screen through X)
"""
import argparse
import json
import os
import statistics
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "Web"))

from playwright.sync_api import sync_playwright  # noqa: E402

import webpage  # noqa: E402

LISTEN = r"""
window.physcamKeys = [];
window.physcamLoads = [];
document.addEventListener('keydown', (e) => { if (!e.repeat) window.physcamKeys.push(e.timeStamp); }, true);
// Every image's load, caught on the document (load does not bubble: capture).
document.addEventListener('load', (e) => {
  if (e.target && e.target.id === 'physcam-image') window.physcamLoads.push(performance.now());
}, true);
"""


def percentile(values, p):
    ordered = sorted(values)
    k = (len(ordered) - 1) * p / 100.0
    lo = int(k)
    hi = min(lo + 1, len(ordered) - 1)
    return ordered[lo] + (ordered[hi] - ordered[lo]) * (k - lo)


class Side:
    def __init__(self, browser, mode, folder):
        self.mode = mode
        self.server = webpage.Server(["--frames", mode], folder=os.path.join(folder, mode), trace=False)
        context = browser.new_context(viewport={"width": 960, "height": 600})
        context.add_init_script(LISTEN)
        self.page = context.new_page()
        self.received = 0
        self.page.on("websocket", lambda ws: ws.on("framereceived", self._count))
        self.page.goto(self.server.url)
        self.page.wait_for_function("window.physcamPage && window.physcamPage.frames > 0", timeout=120000)
        self.page.focus("#physcam-view")
        self.latencies = []
        self.bytes = 0
        self.frames = 0

    def _count(self, payload):
        self.received += len(payload) if isinstance(payload, (bytes, str)) else 0

    def press(self, key, hold):
        page = self.page
        loads = page.evaluate("window.physcamLoads.length")
        received = self.received
        frames = page.evaluate("window.physcamPage.frames")
        page.keyboard.down(key)
        time.sleep(hold)
        page.keyboard.up(key)
        webpage.wait_at_rest(page, timeout=60)
        time.sleep(0.2)
        pressed = page.evaluate("window.physcamKeys[window.physcamKeys.length - 1]")
        after = page.evaluate("(n) => window.physcamLoads.slice(n)", loads)
        later = [t for t in after if t >= pressed]
        if later:
            self.latencies.append(later[0] - pressed)
        self.frames += page.evaluate("window.physcamPage.frames") - frames
        self.bytes += self.received - received

    def result(self):
        if not self.latencies:
            raise RuntimeError("%s: no frame followed a key (%d frames)" % (self.mode, self.frames))
        return {
            "presses": len(self.latencies),
            "median_ms": statistics.median(self.latencies),
            "p95_ms": percentile(self.latencies, 95.0),
            "min_ms": min(self.latencies),
            "frames": self.frames,
            "bytes_per_frame": self.bytes / max(1, self.frames),
        }

    def close(self):
        self.page.context.close()
        self.server.stop()


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--presses", type=int, default=30)
    parser.add_argument("--json", required=True)
    args = parser.parse_args()
    import tempfile
    folder = tempfile.mkdtemp(prefix="physcam-bench-web-")
    results = {}
    with sync_playwright() as p:
        browser = webpage.launch(p)
        sides = [Side(browser, "binary", folder), Side(browser, "base64", folder)]
        try:
            keys = ["w", "s"]  # forward and back again: the walk stays in the corridor
            for i in range(args.presses):
                for side in sides:
                    side.press(keys[i % 2], 0.25)
            for side in sides:
                results[side.mode] = side.result()
        finally:
            for side in sides:
                side.close()
            browser.close()
    with open(args.json, "w") as f:
        json.dump({"web": results, "size": [960, 600]}, f, indent=1)
    for mode, r in results.items():
        print("%s: key to frame median %.1f ms, 95th percentile %.1f ms, %.0f bytes a frame (%d frames)"
              % (mode, r["median_ms"], r["p95_ms"], r["bytes_per_frame"], r["frames"]))


if __name__ == "__main__":
    main()
