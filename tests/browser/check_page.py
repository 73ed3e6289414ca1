#!/usr/bin/env python3
"""Open an HTML page of depict (the gallery's index.html) in headless Chromium and check it as a
reader's browser shows it: every image and every frame of every animation loads with a non-zero
natural size, every link to a local file leads to one that exists, and the page logs no error
(console, exception, failed load). A full-page screenshot is saved beside the page.

Chromium is driven through the DevTools protocol over a pipe (--remote-debugging-pipe: JSON
messages separated by NUL bytes on file descriptors 3 and 4), so nothing listens on a port and
nothing beyond Debian's chromium and the standard library is needed.

usage: check_page.py PAGE.html [--screenshot OUT.png]
Exit codes: 0 the page is whole, 1 a check failed, 77 Chromium is missing or cannot start
(CTest reports a skip).
"""
import argparse
import base64
import fcntl
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time
import urllib.parse
import urllib.request

SKIP = 77

# Runs in the page once it has loaded: images, animation frames and links.
PAGE_CHECK = r"""
(async () => {
  const imgs = Array.from(document.images);
  await Promise.all(imgs.map(im => im.complete ? null :
      new Promise(r => { im.onload = im.onerror = r; })));
  const broken = imgs.filter(im => !(im.naturalWidth > 0 && im.naturalHeight > 0))
                     .map(im => im.getAttribute('src'));
  const frames = [];
  document.querySelectorAll('img.anim').forEach(im =>
      im.dataset.frames.split('|').forEach(f => frames.push(f)));
  const frameResults = await Promise.all(frames.map(f => new Promise(r => {
      const i = new Image(); i.onload = () => r(i.naturalWidth > 0 ? null : f);
      i.onerror = () => r(f); i.src = f; })));
  // Videos (the gallery's sequences): each decodes its first frame at a size.
  const videos = Array.from(document.querySelectorAll('video'));
  const videoResults = await Promise.all(videos.map(v => new Promise(r => {
      const ok = () => r(v.videoWidth > 0 && v.videoHeight > 0 ? null : v.getAttribute('src'));
      if (v.readyState >= 2) return ok();
      v.addEventListener('loadeddata', ok);
      v.addEventListener('error', () => r(v.getAttribute('src')));
      setTimeout(() => r(v.getAttribute('src') + ' (timed out)'), 15000); })));
  return JSON.stringify({
    videos: videos.length, broken_videos: videoResults.filter(x => x),
    images: imgs.length, broken: broken, frames: frames.length,
    broken_frames: frameResults.filter(x => x),
    links: Array.from(document.querySelectorAll('a[href]')).map(a => a.href),
    copy_buttons: document.querySelectorAll('button.copy').length,
    commands: document.querySelectorAll('.cmd code').length,
    width: document.documentElement.scrollWidth,
    height: document.documentElement.scrollHeight });
})()
"""


class Browser:
    def __init__(self, chromium, profile):
        r_cmd, self.w_cmd = os.pipe()  # we write commands, Chromium reads fd 3
        self.r_out, w_out = os.pipe()  # Chromium writes fd 4, we read
        # Chromium's ends moved above 3 and 4, so that the shell's redirections cannot clash.
        r_cmd, w_out = (self._high(r_cmd), self._high(w_out))
        args = [chromium, "--headless=new", "--no-sandbox", "--disable-gpu",
                "--remote-debugging-pipe", "--no-first-run", "--no-default-browser-check",
                "--hide-scrollbars", "--user-data-dir=" + profile, "about:blank"]
        # The shell puts the pipes on descriptors 3 and 4, where Chromium expects them.
        self.proc = subprocess.Popen(
            ["sh", "-c", f'exec "$0" "$@" 3<&{r_cmd} 4>&{w_out} {r_cmd}<&- {w_out}>&-'] + args,
            pass_fds=(r_cmd, w_out), stdin=subprocess.DEVNULL,
            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL if not os.environ.get("CHECK_PAGE_DEBUG") else None)
        os.close(r_cmd)
        os.close(w_out)
        self.next_id = 0
        self.buffer = b""
        self.events = []

    @staticmethod
    def _high(fd):
        high = fcntl.fcntl(fd, fcntl.F_DUPFD, 5)  # dash takes one-digit descriptors
        os.close(fd)
        return high

    def _read_message(self, deadline):
        while b"\0" not in self.buffer:
            if time.time() > deadline:
                raise TimeoutError("Chromium did not answer")
            chunk = os.read(self.r_out, 1 << 20)
            if not chunk:
                raise ConnectionError("Chromium closed its pipe")
            self.buffer += chunk
        msg, self.buffer = self.buffer.split(b"\0", 1)
        return json.loads(msg)

    def send(self, method, params=None, session=None, timeout=60):
        self.next_id += 1
        msg = {"id": self.next_id, "method": method, "params": params or {}}
        if session:
            msg["sessionId"] = session
        os.write(self.w_cmd, json.dumps(msg).encode() + b"\0")
        deadline = time.time() + timeout
        while True:
            m = self._read_message(deadline)
            if m.get("id") == self.next_id:
                if "error" in m:
                    raise RuntimeError(f"{method}: {m['error']}")
                return m.get("result", {})
            self.events.append(m)

    def wait_event(self, method, timeout=60):
        deadline = time.time() + timeout
        for i, e in enumerate(self.events):
            if e.get("method") == method:
                return self.events.pop(i)
        while True:
            m = self._read_message(deadline)
            if m.get("method") == method:
                return m
            self.events.append(m)

    def close(self):
        try:
            self.send("Browser.close", timeout=10)
        except Exception:
            pass
        try:
            self.proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            self.proc.kill()


def errors_of(events):
    """The page's errors among the DevTools events: console errors, exceptions, failed loads."""
    out = []
    for e in events:
        m, p = e.get("method"), e.get("params", {})
        if m == "Runtime.exceptionThrown":
            d = p.get("exceptionDetails", {})
            out.append("exception: " + d.get("exception", {}).get("description", d.get("text", "")))
        elif m == "Runtime.consoleAPICalled" and p.get("type") in ("error", "assert"):
            out.append("console: " + " ".join(str(a.get("value", a.get("description", "")))
                                             for a in p.get("args", [])))
        elif m == "Log.entryAdded" and p.get("entry", {}).get("level") == "error":
            out.append("log: " + p["entry"].get("text", "") + " " + p["entry"].get("url", ""))
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("page")
    ap.add_argument("--screenshot", help="full-page PNG (default: PAGE's folder/screenshot.png)")
    a = ap.parse_args()
    page = os.path.abspath(a.page)
    if not os.path.isfile(page):
        print(f"check_page: {page}: no such page", file=sys.stderr)
        return 2
    shot = a.screenshot or os.path.join(os.path.dirname(page), "screenshot.png")
    chromium = shutil.which("chromium") or shutil.which("chromium-browser")
    if not chromium:
        print("SKIP: chromium is not installed (scripts/install-deps.sh installs it)")
        return SKIP
    with tempfile.TemporaryDirectory() as profile:
        try:
            b = Browser(chromium, profile)
            target = b.send("Target.createTarget", {"url": "about:blank"})["targetId"]
            session = b.send("Target.attachToTarget",
                             {"targetId": target, "flatten": True})["sessionId"]
        except (OSError, ConnectionError, TimeoutError, RuntimeError) as e:
            print(f"SKIP: chromium cannot start here ({e})")
            return SKIP
        try:
            for domain in ("Page", "Runtime", "Log"):
                b.send(domain + ".enable", session=session)
            b.send("Emulation.setDeviceMetricsOverride",
                   {"width": 1400, "height": 900, "deviceScaleFactor": 1, "mobile": False},
                   session=session)
            b.send("Page.navigate", {"url": "file://" + urllib.parse.quote(page)}, session=session)
            b.wait_event("Page.loadEventFired", timeout=120)
            r = b.send("Runtime.evaluate", {"expression": PAGE_CHECK, "awaitPromise": True,
                                            "returnByValue": True}, session=session, timeout=120)
            if "exceptionDetails" in r:
                print("check_page: the page check failed:", r["exceptionDetails"], file=sys.stderr)
                return 1
            report = json.loads(r["result"]["value"])
            height = min(int(report["height"]), 60000)
            b.send("Emulation.setDeviceMetricsOverride",
                   {"width": 1400, "height": height, "deviceScaleFactor": 1, "mobile": False},
                   session=session)
            png = b.send("Page.captureScreenshot",
                         {"format": "png", "captureBeyondViewport": True}, session=session,
                         timeout=180)["data"]
            tmp = shot + ".part"
            with open(tmp, "wb") as f:
                f.write(base64.b64decode(png))
            os.replace(tmp, shot)
            errors = errors_of(b.events)
        finally:
            b.close()
    dead_links = []
    for href in report["links"]:
        u = urllib.parse.urlparse(href)
        if u.scheme == "file" and not os.path.exists(urllib.request.url2pathname(u.path)):
            dead_links.append(href)
    print(f"{page}: {report['images']} images, {report['videos']} videos, "
          f"{report['frames']} animation frames, "
          f"{len(report['links'])} links, {report['commands']} commands with "
          f"{report['copy_buttons']} copy buttons; screenshot {shot} "
          f"({report['width']}x{height})")
    problems = ([f"image does not load: {s}" for s in report["broken"]] +
                [f"animation frame does not load: {s}" for s in report["broken_frames"]] +
                [f"video does not play: {s}" for s in report["broken_videos"]] +
                [f"link to a missing file: {s}" for s in dead_links] + errors)
    if report["images"] == 0:
        problems.append("the page shows no image")
    for p in problems:
        print("check_page: " + p, file=sys.stderr)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
