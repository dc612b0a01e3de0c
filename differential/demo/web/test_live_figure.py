"""The live figure in a real browser (headless chromium), checked against the native build.

    test_live_figure.py --page live.html --demo transforms_demo --signatures mutants/catalog/mutation.json
                        --screenshots DIR

Every expected number comes from the native transforms_demo (the same toolkit, compiled
for the host and linked with MuJoCo), run in this test with the pose the page shows:
its metrics.json's pusher_in_tee and break_max_err. The page's numbers are read from its
cells' data-value (full precision) and text (what a person reads).

Checks (one line each, then "N passed, N failed"):
  - the page loads, starts its WebAssembly module, logs nothing to the console;
  - it opens at the chapter's caption pose, and its pusher-in-tee is transforms_demo's;
  - each arrow key moves the frame by the documented step along a world axis, ',' and
    '.' turn it by the documented step; after them the numbers are transforms_demo's
    for the new pose;
  - a scripted drag moves the frame by as much as the pointer moved (and keeps the
    yaw), and the numbers are transforms_demo's for where it ends;
  - each bug toggle shows transforms_demo --break's error for the current pose; xyzw
    turns the arrows to the misread rotation; at the chapter code's scene the xyzw
    error is the one mutants/catalog/mutation.json documents; switching off restores it;
  - with JavaScript disabled the poster is shown, with transforms_demo's numbers;
  - screenshots of each state are saved in DIR.
"""

import argparse
import json
import math
import os
import subprocess
import sys
import tempfile
import time

import chromium
from selenium.webdriver.common.action_chains import ActionChains
from selenium.webdriver.common.by import By
from selenium.webdriver.common.keys import Keys

# The documented input steps (differential/demo/web/README.md).
MOVE_STEP_METRES = 0.01
TURN_STEP_DEGREES = 5.0
# The chapter's caption ("See it work"): the page's documented starting pose.
CAPTION_POSE = (0.100, -0.040, 26.0)
CAPTION_PUSHER = (0.220, 0.120)
# The chapter code's scene, where mutants/catalog/mutation.json measures each bug.
CODE_POSE = (0.12, -0.05, math.degrees(0.9))
CODE_PUSHER = (0.20, 0.10)

# metrics.json rounds to 6 decimals (half a unit), plus a few ulps for the difference
# between the WebAssembly build's libm and the host's (sin/cos of the same double).
METRICS_TOLERANCE = 5e-7 + 1e-12
# A pose after a few key presses: each step is one addition or one composition of
# yaws, a few ulps of values ~0.1 m (or ~30 degrees) at most.
STEP_TOLERANCE = 1e-12
# A drag: the pointer lands on whole CSS pixels (the page's scale, ~1000 px/m, is read
# from live.html's #world); one and a half pixels of slack.
DRAG_TOLERANCE_PX = 1.5
# How long the page may take to start its module on a loaded machine.
READY_SECONDS = 90


def native(demo, pose, pusher, mode="none"):
    """transforms_demo's metrics.json for a pose (degrees) and pusher."""
    with tempfile.TemporaryDirectory(prefix="live-figure-native-") as out:
        command = [demo, f"--tee-pose={pose[0]!r},{pose[1]!r},{pose[2]!r}",
                   f"--pusher={pusher[0]!r},{pusher[1]!r}", "--break", mode, "--samples", "1",
                   "--no-svg", "--out", out]
        done = subprocess.run(command, capture_output=True, text=True)
        if done.returncode != 0:
            raise RuntimeError(f"{' '.join(command)} exited {done.returncode}: {done.stderr}")
        return chromium.read_json(os.path.join(out, "metrics.json"))


class Page:
    def __init__(self, driver):
        self.driver = driver

    def value(self, cell_id):
        return float(self.driver.find_element(By.ID, cell_id).get_attribute("data-value"))

    def text(self, cell_id):
        return self.driver.find_element(By.ID, cell_id).text

    def pose(self):
        return (self.value("tee-x"), self.value("tee-y"), self.value("tee-yaw"))

    def pusher_world(self):
        return (self.value("pusher-world-x"), self.value("pusher-world-y"))

    def pusher_tee(self):
        return (self.value("pusher-tee-x"), self.value("pusher-tee-y"))

    def line_end(self, line_id):
        line = self.driver.find_element(By.ID, line_id)
        return (float(line.get_attribute("x2")), float(line.get_attribute("y2")))

    def visible(self, element_id):
        return self.driver.find_element(By.ID, element_id).is_displayed()


def wait_ready(driver):
    deadline = time.time() + READY_SECONDS
    while time.time() < deadline:
        if driver.execute_script("return document.body.dataset.ready === 'true'"):
            return True
        time.sleep(0.2)
    return False


def close_to(a, b, tolerance):
    return all(abs(x - y) <= tolerance for x, y in zip(a, b, strict=True))


def check_matches_native(checks, page, demo, name):
    """The page's pusher-in-tee (numbers and text) against transforms_demo at its pose."""
    pose, pusher = page.pose(), page.pusher_world()
    metrics = native(demo, pose, pusher)
    expected = metrics["pusher_in_tee"][:2]
    shown = page.pusher_tee()
    checks.check(f"{name}: pusher in tee = transforms_demo's", close_to(shown, expected,
                 METRICS_TOLERANCE), f"page {shown}, transforms_demo {expected} at pose {pose}")
    texts = (page.text("pusher-tee-x"), page.text("pusher-tee-y"))
    checks.check(f"{name}: the text shows it to 4 decimals",
                 texts == (f"{expected[0]:.4f}", f"{expected[1]:.4f}"), f"page {texts}")


def run(args):
    checks = chromium.Checks()
    page_url = "file://" + os.path.abspath(args.page)
    if not os.path.exists(args.page):
        checks.check("the page exists", False, args.page)
        return checks.close()

    driver = chromium.start()
    try:
        page = Page(driver)
        driver.get(page_url)
        checks.check("the page starts its WebAssembly module", wait_ready(driver))
        problems = chromium.console_problems(driver)  # read once: reading empties the log
        checks.check("no console errors or warnings on load", not problems, str(problems))
        checks.check("the live figure is shown, the poster hidden",
                     page.visible("scene") and not page.visible("poster"))
        steps = driver.find_element(By.ID, "scene")
        checks.check("the page's steps are the documented ones",
                     float(steps.get_attribute("data-move-metres")) == MOVE_STEP_METRES and
                     float(steps.get_attribute("data-turn-degrees")) == TURN_STEP_DEGREES)

        # --- the chapter's caption pose ------------------------------------------------
        checks.check("opens at the caption's pose", close_to(page.pose(), CAPTION_POSE,
                     STEP_TOLERANCE), f"page {page.pose()}")
        checks.check("the pusher is at the caption's world position",
                     close_to(page.pusher_world(), CAPTION_PUSHER, STEP_TOLERANCE))
        check_matches_native(checks, page, args.demo, "caption pose")
        metrics = native(args.demo, CAPTION_POSE, CAPTION_PUSHER)
        # The caption prints (0.178, 0.092); say which the math gives.
        y3 = f"{metrics['pusher_in_tee'][1]:.3f}"
        print(f"NOTE the caption reads the pusher in tee as (0.178, 0.092); the toolkit gives "
              f"({page.text('pusher-tee-x')}, {page.text('pusher-tee-y')}), to 3 decimals "
              f"({metrics['pusher_in_tee'][0]:.3f}, {y3}): the caption's y "
              f"{'agrees' if y3 == '0.092' else 'does not: it is not the rounding of the exact value'}")
        chromium.screenshot(driver, args.screenshots, "live-caption-pose")

        # --- keys: each one step --------------------------------------------------------
        scene = driver.find_element(By.ID, "scene")
        scene.click()  # focus (a click is a drag of zero length: it must not move anything)
        checks.check("a click does not move the frame", close_to(page.pose(), CAPTION_POSE,
                     STEP_TOLERANCE), f"page {page.pose()}")
        keys = [(Keys.ARROW_RIGHT, (1, 0, 0)), (Keys.ARROW_RIGHT, (1, 0, 0)),
                (Keys.ARROW_UP, (0, 1, 0)), (Keys.ARROW_LEFT, (-1, 0, 0)),
                (Keys.ARROW_DOWN, (0, -1, 0)), (Keys.ARROW_DOWN, (0, -1, 0)),
                (",", (0, 0, 1)), (",", (0, 0, 1)), (".", (0, 0, -1)), (",", (0, 0, 1))]
        names = {Keys.ARROW_RIGHT: "ArrowRight", Keys.ARROW_LEFT: "ArrowLeft",
                 Keys.ARROW_UP: "ArrowUp", Keys.ARROW_DOWN: "ArrowDown", ",": "','", ".": "'.'"}
        for key, (sx, sy, sturn) in keys:
            before = page.pose()
            ActionChains(driver).send_keys_to_element(scene, key).perform()
            after = page.pose()
            expected = (before[0] + sx * MOVE_STEP_METRES, before[1] + sy * MOVE_STEP_METRES,
                        before[2] + sturn * TURN_STEP_DEGREES)
            checks.check(f"{names[key]} changes the pose by its step",
                         close_to(after, expected, STEP_TOLERANCE), f"{before} -> {after}")
        check_matches_native(checks, page, args.demo, "after the keys")
        checks.check("the pusher did not move in the world",
                     close_to(page.pusher_world(), CAPTION_PUSHER, STEP_TOLERANCE))

        # --- a drag ---------------------------------------------------------------------
        before = page.pose()
        world_group = driver.find_element(By.ID, "world")
        # CSS pixels per metre: the group's screen matrix (x scale).
        px_per_m = driver.execute_script("return arguments[0].getScreenCTM().a", world_group)
        drag_px = (-120, -60)  # left and up on the screen (the table's edge is below)
        ActionChains(driver).move_to_element_with_offset(scene, 40, 40).click_and_hold() \
            .move_by_offset(drag_px[0] // 2, drag_px[1] // 2) \
            .move_by_offset(drag_px[0] - drag_px[0] // 2, drag_px[1] - drag_px[1] // 2) \
            .release().perform()
        after = page.pose()
        moved = ((after[0] - before[0]) * px_per_m, (after[1] - before[1]) * px_per_m)
        checks.check("a drag moves the frame with the pointer (y up)",
                     close_to(moved, (drag_px[0], -drag_px[1]), DRAG_TOLERANCE_PX),
                     f"moved {moved} px for a drag of {drag_px} px ({px_per_m:.1f} px/m)")
        checks.check("a drag keeps the yaw", abs(after[2] - before[2]) <= STEP_TOLERANCE,
                     f"{before[2]} -> {after[2]}")
        check_matches_native(checks, page, args.demo, "after the drag")
        chromium.screenshot(driver, args.screenshots, "live-after-keys-and-drag")

        # --- the bug toggles at the current pose ----------------------------------------
        pose, pusher = page.pose(), page.pusher_world()
        right_tips = (page.line_end("tee-x-axis"), page.line_end("tee-y-axis"))
        for bug in ("quat-convention", "compose-order", "point-vs-frame"):
            toggle = driver.find_element(By.ID, f"toggle-{bug}")
            checks.check(f"{bug}: its row is hidden while off", not page.visible(f"row-{bug}"))
            toggle.click()
            expected = native(args.demo, pose, pusher, bug)["break_max_err"]
            shown = page.value(f"{bug}-error")
            checks.check(f"{bug} on: shows transforms_demo --break's error",
                         page.visible(f"row-{bug}") and abs(shown - expected) <= METRICS_TOLERANCE,
                         f"page {shown}, transforms_demo {expected}")
            if bug == "quat-convention":
                wrong_tips = (page.line_end("tee-x-axis"), page.line_end("tee-y-axis"))
                checks.check("xyzw on: the tee's arrows swing away from the right ones",
                             not close_to(wrong_tips[0], right_tips[0], 0.01),
                             f"x tip {right_tips[0]} -> {wrong_tips[0]}")
                checks.check("xyzw on: the right arrows stay as a ghost", page.visible("tee-ghost-x"))
                chromium.screenshot(driver, args.screenshots, "live-xyzw-on")
            toggle.click()
            checks.check(f"{bug} off: its row is hidden again", not page.visible(f"row-{bug}"))
            checks.check(f"{bug} off: the arrows are the right ones again",
                         (page.line_end("tee-x-axis"), page.line_end("tee-y-axis")) == right_tips)
        check_matches_native(checks, page, args.demo, "after the toggles")

        # --- xyzw at the scene the signature documents ----------------------------------
        signatures = chromium.read_json(args.signatures)
        magnitude = next(m["magnitude"] for m in signatures["mutants"]
                         if m["id"] == "quat-convention")
        driver.get(page_url + "#pose=%r,%r,%r&pusher=%r,%r" % (*CODE_POSE, *CODE_PUSHER))
        driver.refresh()  # a new hash alone does not reload the page
        wait_ready(driver)
        checks.check("the address's pose is the chapter code's scene",
                     close_to(page.pose(), CODE_POSE, STEP_TOLERANCE), f"{page.pose()}")
        driver.find_element(By.ID, "toggle-quat-convention").click()
        shown = page.value("quat-convention-error")
        checks.check("xyzw at the chapter code's scene: the signature's magnitude",
                     abs(shown - magnitude["value"]) <= magnitude["tolerance"],
                     f"page {shown}, the mutant catalog {magnitude['value']} +- {magnitude['tolerance']}")
        chromium.screenshot(driver, args.screenshots, "live-xyzw-at-signature-scene")
        driver.find_element(By.ID, "toggle-quat-convention").click()
        checks.check("xyzw off: the row is gone", not page.visible("row-quat-convention"))

        problems = chromium.console_problems(driver)
        checks.check("no console errors or warnings after all the input", not problems, str(problems))
    finally:
        chromium.stop(driver)

    # --- JavaScript off: the poster ----------------------------------------------------
    driver = chromium.start(javascript=False)
    try:
        page = Page(driver)
        driver.get(page_url)
        checks.check("JavaScript off: the poster is shown, the live figure not",
                     page.visible("poster") and not page.visible("scene"))
        checks.check("JavaScript off: the poster has the demo's picture",
                     page.visible("poster-tee-x") and page.visible("poster-pusher"))
        poster_pose = (page.value("poster-tee-x"), page.value("poster-tee-y"),
                       page.value("poster-tee-yaw"))
        checks.check("JavaScript off: the poster is at the caption's pose",
                     close_to(poster_pose, CAPTION_POSE, STEP_TOLERANCE), f"{poster_pose}")
        expected = native(args.demo, CAPTION_POSE, CAPTION_PUSHER)["pusher_in_tee"][:2]
        shown = (page.value("poster-pusher-tee-x"), page.value("poster-pusher-tee-y"))
        texts = (page.text("poster-pusher-tee-x"), page.text("poster-pusher-tee-y"))
        checks.check("JavaScript off: the poster's pusher in tee is transforms_demo's",
                     close_to(shown, expected, METRICS_TOLERANCE) and
                     texts == (f"{expected[0]:.4f}", f"{expected[1]:.4f}"),
                     f"poster {texts}, transforms_demo {expected}")
        chromium.screenshot(driver, args.screenshots, "live-poster-javascript-off")
    finally:
        chromium.stop(driver)
    print(f"screenshots in {args.screenshots}")
    return checks.close()


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--page", required=True)
    parser.add_argument("--demo", required=True)
    parser.add_argument("--signatures", required=True)
    parser.add_argument("--screenshots", required=True)
    sys.exit(run(parser.parse_args()))


if __name__ == "__main__":
    main()
