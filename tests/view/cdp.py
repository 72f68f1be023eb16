"""Headless Chromium driven over its DevTools protocol (CDP) on --remote-debugging-pipe, with
Python's standard library only: no driver binary, no websocket, no network port.

The browser reads NUL-terminated JSON messages on its fd 3 and writes them on fd 4. Every
network request is refused: the host resolver maps every name to nothing and the proxy is a
closed port, and the test also fails on any request other than the page's own file.
"""

import base64
import json
import os
import select
import shutil
import subprocess
import tempfile
import time

CHROMIUM = "/usr/bin/chromium"
# Debian's flags for a quiet headless run, and software WebGL (SwiftShader, no GPU).
FLAGS = ("--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
         "--disable-background-networking", "--disable-component-update", "--disable-sync",
         "--disable-default-apps", "--disable-extensions", "--mute-audio", "--hide-scrollbars",
         "--use-angle=swiftshader", "--enable-unsafe-swiftshader",
         "--host-resolver-rules=MAP * ~NOTFOUND", "--proxy-server=127.0.0.1:9", "--proxy-bypass-list=<-loopback>")


class BrowserError(Exception):
    pass


def find_chromium():
    """The browser, or None (the test then reports itself skipped)."""
    return CHROMIUM if os.path.exists(CHROMIUM) else shutil.which("chromium")


class Browser:
    """One headless Chromium with a fresh profile; use as a context manager."""

    def __init__(self, executable, width=1400, height=1000, timeout_s=60.0):
        self.timeout_s = timeout_s
        self.profile = tempfile.mkdtemp(prefix="auvlos_chromium_")
        to_r, self._to_w = os.pipe()
        self._from_r, from_w = os.pipe()

        def pipes():  # in the child: the protocol's fds 3 and 4
            a, b = os.dup(to_r), os.dup(from_w)
            os.dup2(a, 3)
            os.dup2(b, 4)
            os.set_inheritable(3, True)
            os.set_inheritable(4, True)

        self.log_path = os.path.join(self.profile, "chromium.log")
        self._log = open(self.log_path, "w")
        self.proc = subprocess.Popen(
            [executable, *FLAGS, "--remote-debugging-pipe", f"--user-data-dir={self.profile}",
             f"--window-size={width},{height}", "about:blank"],
            preexec_fn=pipes, close_fds=False, stdin=subprocess.DEVNULL, stdout=self._log, stderr=self._log)
        os.close(to_r)
        os.close(from_w)
        self._buf = b""
        self._id = 0
        self.events = []
        self.session = None

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def close(self):
        try:
            if self.proc.poll() is None:
                self.call("Browser.close", timeout_s=5)
        except (BrowserError, OSError):
            pass
        try:
            self.proc.wait(10)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            self.proc.wait(10)
        for fd in (self._to_w, self._from_r):
            try:
                os.close(fd)
            except OSError:
                pass
        self._log.close()
        shutil.rmtree(self.profile, ignore_errors=True)

    def cpu_seconds(self):
        """CPU time (user + system) used so far by each of the browser's processes:
        {pid: (type, seconds)}, the type "renderer", "gpu-process", "browser", ... What a page
        costs, whatever else the machine is doing."""
        tick = os.sysconf("SC_CLK_TCK")
        parent, cpu, kind = {}, {}, {}
        for pid in os.listdir("/proc"):
            if not pid.isdigit():
                continue
            try:
                with open(f"/proc/{pid}/stat", encoding="utf-8", errors="replace") as f:
                    fields = f.read().rsplit(")", 1)[1].split()
                with open(f"/proc/{pid}/cmdline", encoding="utf-8", errors="replace") as f:
                    args = f.read().replace("\0", " ").split()  # chromium rewrites its title
            except OSError:
                continue
            parent[int(pid)] = int(fields[1])
            cpu[int(pid)] = (int(fields[11]) + int(fields[12])) / tick
            kind[int(pid)] = next((a[7:] for a in args if a.startswith("--type=")), "browser")
        mine = {}
        for pid, t in cpu.items():
            p = pid
            while p > 1 and p != self.proc.pid:
                p = parent.get(p, 0)
            if p == self.proc.pid:
                mine[pid] = (kind[pid], t)
        return mine

    @staticmethod
    def cpu_spent(before, after):
        """CPU time between two cpu_seconds(): the busiest renderer (the page's; the others are
        idle tabs and spares), the GPU process, the browser and the rest [s]."""
        spent = {}
        for pid, (k, t) in after.items():
            d = t - before.get(pid, (k, 0.0))[1]
            if k == "renderer":
                spent[k] = max(spent.get(k, 0.0), d)
            else:
                spent[k] = spent.get(k, 0.0) + d
        return {k: round(v, 2) for k, v in spent.items() if v > 0}

    def send(self, method, params=None, session=True):
        self._id += 1
        msg = {"id": self._id, "method": method, "params": params or {}}
        if session and self.session:
            msg["sessionId"] = self.session
        try:
            os.write(self._to_w, json.dumps(msg).encode() + b"\0")
        except OSError as exc:
            raise BrowserError(f"chromium has gone ({exc}); its log: {self.log_tail()}") from None
        return self._id

    def log_tail(self):
        try:
            with open(self.log_path, encoding="utf-8", errors="replace") as f:
                return f.read()[-2000:]
        except OSError:
            return ""

    def _read(self, deadline):
        while b"\0" not in self._buf:
            left = deadline - time.monotonic()
            if left <= 0:
                raise BrowserError("no answer from chromium in time")
            ready, _, _ = select.select([self._from_r], [], [], left)
            if ready:
                chunk = os.read(self._from_r, 1 << 20)
                if not chunk:
                    raise BrowserError(f"chromium closed the pipe; its log: {self.log_tail()}")
                self._buf += chunk
        msg, self._buf = self._buf.split(b"\0", 1)
        return json.loads(msg)

    def call(self, method, params=None, session=True, timeout_s=None):
        want = self.send(method, params, session)
        deadline = time.monotonic() + (timeout_s or self.timeout_s)
        while True:
            msg = self._read(deadline)
            if msg.get("id") == want:
                if "error" in msg:
                    raise BrowserError(f"{method}: {msg['error']}")
                return msg.get("result", {})
            self.events.append(msg)

    def pump(self, seconds):
        """Collect events for a while."""
        deadline = time.monotonic() + seconds
        try:
            while True:
                self.events.append(self._read(deadline))
        except BrowserError as exc:
            if "in time" not in str(exc):
                raise

    def open_page(self, width, height):
        """A new tab, attached, with the console, log, network and page domains on."""
        target = self.call("Target.createTarget", {"url": "about:blank"}, session=False)["targetId"]
        self.session = self.call("Target.attachToTarget", {"targetId": target, "flatten": True},
                                 session=False)["sessionId"]
        for domain in ("Runtime", "Log", "Network", "Page"):
            self.call(f"{domain}.enable")
        self.call("Emulation.setDeviceMetricsOverride",
                  {"width": width, "height": height, "deviceScaleFactor": 1, "mobile": False})

    def navigate(self, url, timeout_s=30.0):
        self.call("Page.navigate", {"url": url})
        deadline = time.monotonic() + timeout_s
        while not any(e.get("method") == "Page.loadEventFired" for e in self.events):
            self.events.append(self._read(deadline))

    def evaluate(self, expression, await_promise=False):
        r = self.call("Runtime.evaluate", {"expression": expression, "returnByValue": True,
                                            "awaitPromise": await_promise})
        if "exceptionDetails" in r:
            raise BrowserError(f"{expression[:80]}...: {r['exceptionDetails'].get('exception', {}).get('description')}")
        return r["result"].get("value")

    def wait_for(self, expression, timeout_s=30.0):
        deadline = time.monotonic() + timeout_s
        while time.monotonic() < deadline:
            if self.evaluate(expression):
                return True
            self.pump(0.1)
        return False

    def screenshot(self, path, width, height):
        self.call("Emulation.setDeviceMetricsOverride",
                  {"width": width, "height": height, "deviceScaleFactor": 1, "mobile": False})
        self.pump(0.5)
        png = base64.b64decode(self.call("Page.captureScreenshot", {"format": "png"})["data"])
        with open(path, "wb") as f:
            f.write(png)
        return png

    def problems(self, page_url):
        """Console errors, uncaught exceptions, log errors, and requests other than the page's
        own file (each a line of text)."""
        out = []
        for e in self.events:
            m, p = e.get("method"), e.get("params", {})
            if m == "Runtime.exceptionThrown":
                d = p.get("exceptionDetails", {})
                out.append(f"exception: {d.get('exception', {}).get('description') or d.get('text')}")
            elif m == "Runtime.consoleAPICalled" and p.get("type") in ("error", "assert"):
                out.append("console.error: " + " ".join(str(a.get("value", a.get("description"))) for a in p.get("args", [])))
            elif m == "Log.entryAdded" and p.get("entry", {}).get("level") == "error":
                out.append(f"log error: {p['entry'].get('text')} ({p['entry'].get('url', '')})")
            elif m == "Network.requestWillBeSent":
                url = p.get("request", {}).get("url", "")
                if url != page_url and not url.startswith("data:"):
                    out.append(f"request: {url}")
            elif m == "Network.loadingFailed":
                out.append(f"failed request: {p.get('errorText')} ({p.get('type')})")
        return out
