#!/usr/bin/env python3
"""The directory diff's HTML report in a real browser: makes two folders of PNGs, runs
`vkphong diff EXPECTED ACTUAL --report --junit --json`, opens the report in headless Chromium with
no network, and checks from the DOM Chromium built and from its screenshot that the failures come
first with their three images loaded and the metrics shown, and the passes below as thumbnails.

usage: report_in_browser.py VKPHONG CHROMIUM WORK_DIR
The screenshot stays in WORK_DIR/screenshot.png for a person to look at."""
import json
import shutil
import struct
import subprocess
import sys
import xml.etree.ElementTree as ElementTree
import zlib
from html.parser import HTMLParser
from pathlib import Path

import png_pixels

WIDTH, HEIGHT = 64, 48
FAILURE_BORDER = (204, 51, 51)  # .failure's border colour in the report's style
PASS_BORDER = (102, 170, 102)  # .pass img's border colour


def fail(message):
    print("FAIL: " + message)
    sys.exit(1)


def write_png(path, pixels):
    raw = b"".join(b"\x00" + bytes(v for p in pixels[y * WIDTH:(y + 1) * WIDTH] for v in p)
                   for y in range(HEIGHT))

    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))

    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_bytes(b"\x89PNG\r\n\x1a\n" +
                     chunk(b"IHDR", struct.pack(">IIBBBBB", WIDTH, HEIGHT, 8, 6, 0, 0, 0)) +
                     chunk(b"IDAT", zlib.compress(raw)) + chunk(b"IEND", b""))


def read_png(path):
    """Rows of (r, g, b) tuples: what the screenshot checks look at."""
    width, height, channels, pixels = png_pixels.decode(path)
    stride = width * channels
    return [[tuple(pixels[y * stride + x * channels:y * stride + x * channels + 3]) for x in range(width)]
            for y in range(height)]


class ReportDom(HTMLParser):
    """The elements the checks need, in document order."""

    def __init__(self):
        super().__init__()
        self.events = []  # ("failure", path) | ("passes",) | ("img", class, loaded) | ("metric", text)
        self.in_metrics = 0

    def handle_starttag(self, tag, attrs):
        attrs = dict(attrs)
        classes = (attrs.get("class") or "").split()
        if "failure" in classes:
            self.events.append(("failure", attrs.get("data-path")))
        if attrs.get("id") == "passes":
            self.events.append(("passes",))
        if tag == "img":
            self.events.append(("img", attrs.get("class"), attrs.get("data-loaded")))
        if tag == "table" and "metrics" in classes:
            self.in_metrics += 1

    def handle_endtag(self, tag):
        if tag == "table" and self.in_metrics:
            self.in_metrics -= 1

    def handle_data(self, data):
        if self.in_metrics and data.strip():
            self.events.append(("metric", data.strip()))


def chromium(binary, work, *arguments):
    # No network: every host name resolves to nothing, and the background services that phone
    # home (updates, sync, metrics, safe browsing lists) are off. --no-sandbox: tests run as root.
    command = [binary, "--headless", "--no-sandbox", "--disable-gpu", "--no-first-run",
               "--no-default-browser-check", "--disable-background-networking", "--disable-component-update",
               "--disable-sync", "--disable-default-apps", "--disable-extensions", "--disable-breakpad",
               "--disable-domain-reliability", "--metrics-recording-only", "--safebrowsing-disable-auto-update",
               "--host-resolver-rules=MAP * ~NOTFOUND", "--user-data-dir=" + str(work / "profile"),
               "--virtual-time-budget=10000", "--window-size=1000,1400", "--hide-scrollbars", *arguments]
    result = subprocess.run(command, capture_output=True, text=True, timeout=120)
    if result.returncode != 0:
        fail(f"chromium exited {result.returncode}: {result.stderr}")
    return result.stdout


def main():
    vkphong, browser, work = sys.argv[1], sys.argv[2], Path(sys.argv[3])
    shutil.rmtree(work, ignore_errors=True)
    expected, actual, out = work / "expected", work / "actual", work / "out"
    gradient = [(x * 255 // (WIDTH - 1), y * 255 // (HEIGHT - 1), 128, 255)
                for y in range(HEIGHT) for x in range(WIDTH)]
    changed = [(255, 0, 0, 255) if 20 <= x < 36 and 12 <= y < 28 else p
               for i, p in enumerate(gradient) for x, y in [(i % WIDTH, i // WIDTH)]]
    for name in ["a_same.png", "b_same.png", "nested/c_same.png"]:
        write_png(expected / name, gradient)
        write_png(actual / name, gradient)
    write_png(expected / "lit/changed.png", gradient)
    write_png(actual / "lit/changed.png", changed)
    write_png(expected / "gone.png", gradient)

    result = subprocess.run([vkphong, "diff", str(expected), str(actual), "--report", str(out / "report.html"),
                             "--junit", str(out / "results.xml"), "--json"], capture_output=True, text=True)
    if result.returncode != 1:
        fail(f"diff exited {result.returncode}, expected 1\n{result.stdout}{result.stderr}")
    summary = json.loads(result.stdout)
    if summary["summary"] != {"total": 5, "passed": 3, "failed": 1, "missing": 1, "extra": 0, "errors": 0}:
        fail(f"JSON summary: {summary['summary']}")
    suite = ElementTree.parse(out / "results.xml").getroot().find("testsuite")
    cases = {case.get("name"): case for case in suite.findall("testcase")}
    if len(cases) != 5 or suite.get("failures") != "2" or cases["lit/changed.png"].find("failure") is None:
        fail("JUnit XML: " + (out / "results.xml").read_text())

    dom = ReportDom()
    dom.feed(chromium(browser, work, "--dump-dom", (out / "report.html").as_uri()))
    events = dom.events
    kinds = [e[0] for e in events if e[0] in ("failure", "passes")]
    if kinds != ["failure", "failure", "passes"]:
        fail(f"expected two failures, then the passes: {kinds}")
    first_failure = next(i for i, e in enumerate(events) if e == ("failure", "lit/changed.png"))
    images = [e for e in events[first_failure:] if e[0] == "img"][:3]
    if images != [("img", "expected", "true"), ("img", "actual", "true"), ("img", "heatmap", "true")]:
        fail(f"the failure's three images are not all loaded: {images}")
    metrics = [e[1] for e in events if e[0] == "metric"]
    for label, value in [("max channel diff", "175"), ("size", "64x48"), ("bad pixels", "256 (8.33333%)")]:
        if label not in metrics or metrics[metrics.index(label) + 1] != value:
            fail(f"metric {label} is not shown as {value}: {metrics}")
    thumbnails = [e for e in events if e[0] == "img" and e[1] == "thumbnail"]
    if thumbnails != [("img", "thumbnail", "true")] * 3:
        fail(f"thumbnails: {thumbnails}")

    screenshot = work / "screenshot.png"
    chromium(browser, work, "--screenshot=" + str(screenshot), (out / "report.html").as_uri())
    rows = read_png(screenshot)
    failure_rows = [y for y, row in enumerate(rows) if row.count(FAILURE_BORDER) > 300]
    pass_rows = [y for y, row in enumerate(rows) if row.count(PASS_BORDER) > 300]
    heatmap_red = sum(row.count((255, 0, 0)) for row in rows)
    if not failure_rows or not pass_rows or max(failure_rows) >= min(pass_rows):
        fail(f"screenshot: failure boxes (rows {failure_rows[:1]}..) are not above the thumbnails ({pass_rows[:1]}..)")
    if heatmap_red < 1000:
        fail(f"screenshot: the changed square and its heatmap are not visible ({heatmap_red} red pixels)")
    print(f"PASS: report checked in the DOM and in {screenshot}")


if __name__ == "__main__":
    main()
