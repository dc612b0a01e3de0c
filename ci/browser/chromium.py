"""Headless chromium for the browser tests (label browser), through chromedriver.

Used by differential/demo/web/test_live_figure.py and ci/report/test_report_page.py.
Runs as root inside a chroot too (CI): --no-sandbox (chromium's sandbox needs user
namespaces and refuses root), --disable-dev-shm-usage (a small /dev/shm), --headless=new.

A test prints one line per check and ends with "N passed, N failed"; it exits 0 when
every check passed, 1 otherwise, and 77 (skipped) when a tool is missing -- except
under CI=true, where a missing tool is a failure.
"""

import base64
import json
import os
import shutil
import sys
import tempfile

SKIP = 77


def missing_tool(what):
    """A tool is missing: skip on a developer's machine, fail under CI."""
    if os.environ.get("CI") == "true":
        print(f"FAIL: {what} is missing, and CI must run the browser tests")
        sys.exit(1)
    print(f"SKIPPED: {what} is missing (ci/install-deps.sh installs it)")
    sys.exit(SKIP)


try:
    from selenium import webdriver
    from selenium.webdriver.chrome.service import Service
except ImportError:  # pragma: no cover - depends on the machine
    missing_tool("python3-selenium")


def start(javascript=True, width=1400, height=1000):
    """A headless chromium with the browser console captured."""
    binary = os.environ.get("TRANSFORMS_CHROMIUM") or shutil.which("chromium")
    driver_path = os.environ.get("TRANSFORMS_CHROMEDRIVER") or shutil.which("chromedriver")
    if not binary or not os.path.exists(binary):
        missing_tool("chromium")
    if not driver_path or not os.path.exists(driver_path):
        missing_tool("chromedriver (chromium-driver)")
    options = webdriver.ChromeOptions()
    options.binary_location = binary
    for flag in ("--headless=new", "--no-sandbox", "--disable-dev-shm-usage", "--disable-gpu",
                 f"--window-size={width},{height}", "--allow-file-access-from-files",
                 "--no-first-run", "--disable-extensions"):
        options.add_argument(flag)
    # Its own profile: nothing shared with another run.
    profile = tempfile.mkdtemp(prefix="transforms-chromium-")
    options.add_argument(f"--user-data-dir={profile}")
    if not javascript:
        options.add_experimental_option(
            "prefs", {"profile.managed_default_content_settings.javascript": 2})
    options.set_capability("goog:loggingPrefs", {"browser": "ALL"})
    driver = webdriver.Chrome(service=Service(executable_path=driver_path), options=options)
    driver._transforms_profile = profile
    return driver


def stop(driver):
    profile = getattr(driver, "_transforms_profile", None)
    driver.quit()
    if profile:
        shutil.rmtree(profile, ignore_errors=True)


def console_problems(driver):
    """Console entries at level WARNING or above since the last call."""
    return [entry for entry in driver.get_log("browser")
            if entry.get("level") in ("SEVERE", "WARNING")]


def screenshot(driver, folder, name):
    """The whole page, beyond the window, as folder/name.png; returns the path."""
    os.makedirs(folder, exist_ok=True)
    size = driver.execute_cdp_cmd("Page.getLayoutMetrics", {})["cssContentSize"]
    shot = driver.execute_cdp_cmd("Page.captureScreenshot", {
        "format": "png", "captureBeyondViewport": True,
        "clip": {"x": 0, "y": 0, "width": size["width"], "height": size["height"], "scale": 1}})
    path = os.path.join(folder, name + ".png")
    with open(path, "wb") as f:
        f.write(base64.b64decode(shot["data"]))
    return path


class Checks:
    """Named checks: each prints PASS or FAIL with the values compared."""

    def __init__(self):
        self.passed = 0
        self.failed = 0

    def check(self, name, ok, detail=""):
        if ok:
            self.passed += 1
            print(f"PASS {name}" + (f": {detail}" if detail else ""))
        else:
            self.failed += 1
            print(f"FAIL {name}" + (f": {detail}" if detail else ""))
        return ok

    def close(self, close=0.0, *_):
        print(f"{self.passed} passed, {self.failed} failed")
        return 0 if self.failed == 0 and self.passed > 0 else 1


def read_json(path):
    with open(path, encoding="utf-8") as f:
        return json.load(f)


def set_viewport(driver, width, height, touch=False):
    """The page's viewport: width x height CSS px; touch=True emulates a phone
    (a mobile viewport that honours <meta name="viewport">, device scale 3, touch
    events). Load the page after this."""
    driver.execute_cdp_cmd("Emulation.setDeviceMetricsOverride", {
        "width": width, "height": height, "deviceScaleFactor": 3 if touch else 1,
        "mobile": touch})
    driver.execute_cdp_cmd("Emulation.setTouchEmulationEnabled",
                           {"enabled": touch, "maxTouchPoints": 5} if touch else {"enabled": False})


def viewport_screenshot(driver, folder, name):
    """What the window shows, without scrolling, as folder/name.png."""
    os.makedirs(folder, exist_ok=True)
    shot = driver.execute_cdp_cmd("Page.captureScreenshot", {"format": "png"})
    path = os.path.join(folder, name + ".png")
    with open(path, "wb") as f:
        f.write(base64.b64decode(shot["data"]))
    return path


def tap(driver, x, y):
    """A touch tap at (x, y) CSS px of the viewport."""
    point = [{"x": x, "y": y, "id": 1}]
    driver.execute_cdp_cmd("Input.dispatchTouchEvent", {"type": "touchStart", "touchPoints": point})
    driver.execute_cdp_cmd("Input.dispatchTouchEvent", {"type": "touchEnd", "touchPoints": []})
