"""The live figure as a new user meets it: four screens, touch, keys, the chapter's scene, bad addresses.

    test_live_layout.py --page live.html --demo transforms_demo --screenshots DIR

At 1280 x 800, 1366 x 768, 1920 x 1080 and a 390 x 844 phone (touch emulated, device
scale 3), each freshly loaded:
  - the figure, the readout and the toggles are inside the window without scrolling;
  - the page lays out at the device's width (a viewport meta), its text is >= 14 px, its
    checkboxes >= 20 px and its move and turn buttons >= 44 px (touch-sized);
  - at the caption's pose, at the chapter code's scene, with every bug on, under xyzw alone
    and with the tee on the pusher: every label's box is inside the drawn view and clear of
    every other label, and every drawn object is inside the view or cut at its edge;
  - the view has axis ticks in metres, a scale bar as long as its grid step, a legend, and
    the tee drawn as a T (an outline of 8 corners);
  - a bug's label gives the length of the dashed line it names (right point to wrong one);
  - screenshots of the window (what the user sees without scrolling).
On the phone: a tap on the turn and move buttons turns and moves the tee by one step.
In a 700 px window: the drawing fills the figure (its viewBox has the figure's shape).
At 1280 x 800: the keys work right after load, after a click on a toggle and after a click
on a button; a drag that starts on the pusher moves nothing; the tee stops at the table's
edge and the page says so; no "-0.000"; no bug table while no bug is on; the chapter-code
button puts the page at the chapter code's scene, where the three errors read the chapter's
0.097 / 0.091 / 0.138 (and transforms_demo --break's), and its text gives those numbers;
hostile addresses are refused with a message naming the value, never a broken page.
Ends with "N passed, N failed".
"""

import argparse
import math
import os
import re
import sys
import time

import chromium
from selenium.webdriver.common.action_chains import ActionChains
from selenium.webdriver.common.by import By
from selenium.webdriver.common.keys import Keys

import test_live_figure as figure

SCREENS = [("1280x800", 1280, 800, False), ("1366x768", 1366, 768, False),
           ("1920x1080", 1920, 1080, False), ("phone-390x844", 390, 844, True)]
# The chapter's text (Break it) quotes the three bugs at its code's scene to 3 decimals.
CHAPTER_ERRORS = {"quat-convention": "0.097", "compose-order": "0.091", "point-vs-frame": "0.138"}
BUGS = ("quat-convention", "compose-order", "point-vs-frame")
# Legible text on a phone, and controls a finger can hit (WCAG's 44 px target).
MIN_TEXT_PX = 14
MIN_CHECKBOX_PX = 20
MIN_TOUCH_PX = 44
# How long a page may take to start; a broken one is given this long before it fails.
READY_SECONDS = 30
# Layout rounding: a box may poke this far past an edge (CSS px).
EDGE_SLACK_PX = 0.5

# Every box the checks need, in CSS px of the viewport, read in one go. The view is the
# figure's drawn area (#view), or the whole figure on a page that has none.
BOXES_JS = """
const rect = (e) => { const r = e.getBoundingClientRect();
  return {left: r.left, top: r.top, right: r.right, bottom: r.bottom, width: r.width, height: r.height}; };
const scene = document.getElementById('scene');
const view = document.getElementById('view') || scene;
const labels = [...scene.querySelectorAll('text')].filter(t => !t.classList.contains('tick') &&
  t.getBBox().width > 0 && getComputedStyle(t).display !== 'none' && !t.closest('[hidden]'))
  .map(t => ({text: t.textContent, box: rect(t)}));
const drawn = [...document.querySelectorAll('#world line, #world circle, #world polygon')]
  .filter(e => !e.closest('#grid') && !e.closest('[hidden]') && !e.closest('defs'))
  .map(e => ({id: e.id || e.parentNode.id, box: rect(e),
               cut: !!e.closest('[clip-path]') && !!e.closest('#bug-markers')}));
return {view: rect(view), scene: rect(scene), labels, drawn};
"""


def wait_ready(driver, seconds=READY_SECONDS):
    deadline = time.time() + seconds
    while time.time() < deadline:
        if driver.execute_script("return document.body.dataset.ready === 'true'"):
            return True
        time.sleep(0.2)
    return False


def load(driver, url):
    driver.get("about:blank")
    driver.get(url)
    return wait_ready(driver)


def exists(driver, element_id):
    return bool(driver.find_elements(By.ID, element_id))


def inside(box, bounds, slack=EDGE_SLACK_PX):
    return (box["left"] >= bounds["left"] - slack and box["right"] <= bounds["right"] + slack and
            box["top"] >= bounds["top"] - slack and box["bottom"] <= bounds["bottom"] + slack)


def overlap(a, b):
    return (min(a["right"], b["right"]) - max(a["left"], b["left"]) > EDGE_SLACK_PX and
            min(a["bottom"], b["bottom"]) - max(a["top"], b["top"]) > EDGE_SLACK_PX)


def set_bugs(driver, on):
    for bug in BUGS:
        toggle = driver.find_element(By.ID, f"toggle-{bug}")
        if toggle.is_selected() != (bug in on):
            driver.execute_script("arguments[0].click()", toggle)


def check_labels_and_objects(checks, driver, name):
    boxes = driver.execute_script(BOXES_JS)
    view = boxes["view"]
    outside = [l["text"] for l in boxes["labels"] if not inside(l["box"], view)]
    checks.check(f"{name}: every label inside the view", not outside and boxes["labels"],
                 f"outside: {outside}" if outside else f"{len(boxes['labels'])} labels")
    labels = boxes["labels"]
    pairs = [(a["text"], b["text"]) for i, a in enumerate(labels) for b in labels[i + 1:]
             if overlap(a["box"], b["box"])]
    checks.check(f"{name}: no label on another", not pairs, f"overlapping: {pairs}")
    # The tee, the frames and the pusher must be whole; a bug's wrong point may lie far
    # away, and is then cut at the view's edge.
    loose = sorted({d["id"] for d in boxes["drawn"] if not d["cut"] and not inside(d["box"], view)})
    checks.check(f"{name}: every drawn object inside the view (a bug's cut at its edge)", not loose,
                 f"outside: {loose}")


def check_screen(checks, driver, url, shots, screen):
    name, width, height, touch = screen
    chromium.console_problems(driver)  # (reading empties the log)
    chromium.set_viewport(driver, width, height, touch)
    checks.check(f"{name}: the page starts", load(driver, url))
    layout = driver.execute_script("""
      const rect = (e) => e ? e.getBoundingClientRect().toJSON() : null;
      const toggles = document.getElementById('toggle-quat-convention');
      return {inner: [innerWidth, innerHeight], client: document.documentElement.clientWidth,
              scrollY: scrollY, scene: rect(document.getElementById('scene')),
              numbers: rect(document.getElementById('numbers')),
              toggles: rect(toggles && toggles.closest('fieldset')),
              fonts: [...document.querySelectorAll('#live p, #live td, #live th, #live label, #live legend, ' +
                       '#live caption, #live button, #live li, h1, .how, #overlay text')]
                     .filter(e => e.getClientRects().length && e.textContent.trim())
                     .map(e => [e.id || e.tagName, parseFloat(getComputedStyle(e).fontSize)]),
              checkboxes: [...document.querySelectorAll('#live input[type=checkbox]')]
                     .map(e => Math.min(e.getBoundingClientRect().width, e.getBoundingClientRect().height)),
              buttons: [...document.querySelectorAll('#controls button')]
                     .map(e => Math.min(e.getBoundingClientRect().width, e.getBoundingClientRect().height))};
    """)
    window = {"left": 0, "top": 0, "right": layout["inner"][0], "bottom": layout["inner"][1]}
    for part in ("scene", "numbers", "toggles"):
        box = layout[part]
        checks.check(f"{name}: the {part} are on the first screen (no scrolling)",
                     box is not None and layout["scrollY"] == 0 and inside(box, window),
                     f"{part} {box and (round(box['left']), round(box['top']), round(box['right']), round(box['bottom']))}"
                     f" in a {layout['inner'][0]} x {layout['inner'][1]} window")
    if touch:  # (a desktop's layout width is the window's less any scroll bar)
        checks.check(f"{name}: laid out at the device's width (a viewport meta)",
                     layout["client"] == width, f"layout width {layout['client']} px for a {width} px screen")
    # A page laid out wider than the screen is shown scaled down by this much.
    scale = width / layout["client"]
    small = [(f[0], round(f[1] * scale, 1)) for f in layout["fonts"] if f[1] * scale < MIN_TEXT_PX]
    checks.check(f"{name}: text >= {MIN_TEXT_PX} px as shown", layout["fonts"] and not small,
                 f"smaller: {small[:6]}" if small else f"{len(layout['fonts'])} elements")
    checks.check(f"{name}: checkboxes >= {MIN_CHECKBOX_PX} px",
                 layout["checkboxes"] and min(layout["checkboxes"]) * scale >= MIN_CHECKBOX_PX,
                 f"{[round(c * scale, 1) for c in layout['checkboxes']]} px")
    checks.check(f"{name}: move and turn buttons >= {MIN_TOUCH_PX} px",
                 len(layout["buttons"]) == 6 and min(layout["buttons"]) * scale >= MIN_TOUCH_PX,
                 f"{[round(b * scale) for b in layout['buttons']]} px")
    chromium.viewport_screenshot(driver, shots, f"layout-{name}-caption")

    # The labels at the poses the issue found them clipped or on each other.
    check_labels_and_objects(checks, driver, f"{name} caption pose")
    set_bugs(driver, BUGS)
    wide = driver.execute_script("return document.documentElement.scrollWidth")
    checks.check(f"{name}: no wider than the screen, every bug on", wide <= width, f"{wide} px wide")
    check_labels_and_objects(checks, driver, f"{name} caption pose, all bugs")
    chromium.viewport_screenshot(driver, shots, f"layout-{name}-caption-all-bugs")
    set_bugs(driver, ("quat-convention",))
    check_labels_and_objects(checks, driver, f"{name} caption pose, xyzw")
    for pose_name, address in (("chapter code", "#pose=%r,%r,%r&pusher=%r,%r" % (*figure.CODE_POSE, *figure.CODE_PUSHER)),
                               ("tee on the pusher", "#pose=0.21,0.11,26&pusher=0.22,0.12")):
        load(driver, url + address)
        check_labels_and_objects(checks, driver, f"{name} {pose_name}")
        set_bugs(driver, BUGS)
        check_labels_and_objects(checks, driver, f"{name} {pose_name}, all bugs")
        chromium.viewport_screenshot(driver, shots, f"layout-{name}-{pose_name.replace(' ', '-')}-all-bugs")
        set_bugs(driver, ("quat-convention",))
        check_labels_and_objects(checks, driver, f"{name} {pose_name}, xyzw")
        chromium.viewport_screenshot(driver, shots, f"layout-{name}-{pose_name.replace(' ', '-')}-xyzw")
    if touch:
        check_touch(checks, driver, url, name)
    problems = chromium.console_problems(driver)
    checks.check(f"{name}: no console errors or warnings", not problems, str(problems[:3]))


def check_touch(checks, driver, url, name):
    load(driver, url)
    page = figure.Page(driver)
    for button, (sx, sy, sturn) in (("turn-ccw", (0, 0, 1)), ("turn-cw", (0, 0, -1)),
                                    ("move-right", (1, 0, 0)), ("move-up", (0, 1, 0))):
        if not exists(driver, button):
            checks.check(f"{name}: a tap on {button}", False, "no such button")
            continue
        before = page.pose()
        at = driver.execute_script("arguments[0].scrollIntoView({block: 'center'});"
                                   "const r = arguments[0].getBoundingClientRect();"
                                   "return [r.left + r.width / 2, r.top + r.height / 2];",
                                   driver.find_element(By.ID, button))
        chromium.tap(driver, *at)
        after = page.pose()
        expected = (before[0] + sx * figure.MOVE_STEP_METRES, before[1] + sy * figure.MOVE_STEP_METRES,
                    before[2] + sturn * figure.TURN_STEP_DEGREES)
        checks.check(f"{name}: a tap on {button} changes the pose by its step",
                     figure.close_to(after, expected, figure.STEP_TOLERANCE), f"{before} -> {after}")


# A narrow desktop window, below the width at which the page stacks.
NARROW = (700, 900)
# The drawing fills the figure when its viewBox has the figure's shape (to layout rounding).
ASPECT_TOLERANCE = 0.01


def check_narrow_window(checks, driver, url, shots):
    chromium.set_viewport(driver, *NARROW)
    load(driver, url)
    shape = driver.execute_script("""
      const scene = document.getElementById('scene'), r = scene.getBoundingClientRect();
      const vb = scene.viewBox.baseVal;
      return [r.width, r.height, vb.width, vb.height, document.documentElement.scrollWidth];""")
    box, drawn = shape[0] / shape[1], shape[2] / shape[3]
    checks.check(f"a {NARROW[0]} px window: the drawing fills the figure (not letterboxed)",
                 abs(box / drawn - 1) <= ASPECT_TOLERANCE,
                 f"figure {shape[0]:.0f} x {shape[1]:.0f} px, drawing {shape[2]:.0f} x {shape[3]:.0f}")
    checks.check(f"a {NARROW[0]} px window: the page is no wider", shape[4] <= NARROW[0], f"{shape[4]} px")
    chromium.viewport_screenshot(driver, shots, f"narrow-{NARROW[0]}x{NARROW[1]}")
    chromium.set_viewport(driver, 1280, 800)


def check_figure_parts(checks, driver, url):
    load(driver, url)
    parts = driver.execute_script("""
      const ticks = [...document.querySelectorAll('#scene text.tick')].map(t => t.textContent);
      const outline = document.getElementById('tee-outline');
      const bar = document.getElementById('scale-bar-path');
      const legend = document.querySelectorAll('#legend li');
      return {ticks, outline: outline ? outline.points.length : 0,
              bar: bar ? bar.getBBox().width : 0, barText: bar ? document.getElementById('scale-bar-text').textContent : '',
              pxPerMetre: parseFloat(document.getElementById('scene').dataset.pxPerMetre || 'NaN'),
              legend: [...legend].map(l => l.textContent.trim())};
    """)
    numeric = [t for t in parts["ticks"] if re.fullmatch(r"-?\d+\.\d+", t)]
    checks.check("the view has axis ticks in metres", len(numeric) >= 8 and
                 any("(m)" in t for t in parts["ticks"]), f"ticks {parts['ticks']}")
    step = float(parts["barText"].split()[0]) if parts["barText"] else math.nan
    px_per_metre = parts["pxPerMetre"] if parts["pxPerMetre"] is not None else math.nan
    length_m = parts["bar"] / px_per_metre if parts["bar"] else math.nan
    # The bar's path spans its length plus one stroke-free pixel at each end cap.
    checks.check("a scale bar as long as the grid step it names",
                 abs(length_m - step) * px_per_metre <= 1.0,
                 f"bar {parts['bar']} px = {length_m:.4f} m, labelled {parts['barText']!r}")
    checks.check("a legend", len(parts["legend"]) >= 6, f"{parts['legend']}")
    checks.check("the tee is drawn as a T (8 corners)", parts["outline"] == 8, f"{parts['outline']} corners")


def check_keys(checks, driver, url):
    page = figure.Page(driver)
    load(driver, url)
    before = page.pose()
    ActionChains(driver).send_keys(Keys.ARROW_RIGHT).perform()
    checks.check("keys work from load (no click): ArrowRight moves the tee",
                 figure.close_to(page.pose(), (before[0] + figure.MOVE_STEP_METRES, *before[1:]),
                                 figure.STEP_TOLERANCE), f"{before} -> {page.pose()}")
    toggle = driver.find_element(By.ID, "toggle-compose-order")
    toggle.click()
    toggle.click()
    before = page.pose()
    ActionChains(driver).send_keys(",").perform()
    checks.check("keys work after clicking a toggle: ',' turns the tee",
                 figure.close_to(page.pose(), (*before[:2], before[2] + figure.TURN_STEP_DEGREES),
                                 figure.STEP_TOLERANCE), f"{before} -> {page.pose()}")
    driver.find_element(By.ID, "reset").click()
    before = page.pose()
    ActionChains(driver).send_keys(".").perform()
    checks.check("keys work after clicking the reset button: '.' turns the tee",
                 figure.close_to(page.pose(), (*before[:2], before[2] - figure.TURN_STEP_DEGREES),
                                 figure.STEP_TOLERANCE), f"{before} -> {page.pose()}")
    instructions = driver.find_element(By.CLASS_NAME, "how").text
    checks.check("the instructions say the keys need no click", "no click" in instructions, instructions)


def check_pusher_drag(checks, driver, url):
    page = figure.Page(driver)
    load(driver, url)
    before = page.pose()
    pusher = driver.find_element(By.ID, "pusher")
    ActionChains(driver).move_to_element(pusher).click_and_hold().move_by_offset(-40, 30) \
        .move_by_offset(-40, 30).release().perform()
    checks.check("a drag that starts on the pusher moves nothing",
                 figure.close_to(page.pose(), before, figure.STEP_TOLERANCE) and
                 figure.close_to(page.pusher_world(), figure.CAPTION_PUSHER, figure.STEP_TOLERANCE),
                 f"tee {before} -> {page.pose()}")


def check_table_edge(checks, driver, url):
    page = figure.Page(driver)
    load(driver, url)
    driver.find_element(By.ID, "scene").click()  # focus, for a page whose keys need it
    for _ in range(40):  # 0.40 m to the right: past any table
        ActionChains(driver).send_keys(Keys.ARROW_RIGHT).perform()
    x = page.value("tee-x")
    boxes = driver.execute_script(BOXES_JS)
    tee = [d for d in boxes["drawn"] if d["id"] == "tee-origin"]
    status = driver.find_element(By.ID, "status").text
    checks.check("the tee stops at the table's edge, inside the view",
                 tee and inside(tee[0]["box"], boxes["view"]), f"x = {x}, tee at {tee and tee[0]['box']}")
    checks.check("the page says the tee is at the table's edge", "edge" in status, f"status {status!r}")


def check_signs_and_header(checks, driver, url):
    load(driver, url + "#pose=0.1,0.1,0&pusher=0.1,0.0999999")
    texts = driver.execute_script(
        "return [...document.querySelectorAll('#live td, #scene text')].map(e => e.textContent)")
    negative_zero = [t for t in texts if re.search(r"-0\.0+(?!\d*[1-9])\b", t)]
    checks.check("no \"-0.000\" (a value that rounds to zero is unsigned)", not negative_zero,
                 f"{negative_zero}")
    header = driver.execute_script(
        "const t = document.getElementById('bugs'); return !!t && t.getClientRects().length > 0")
    checks.check("no bug table (not even its header) while no bug is on", not header)


def check_chapter_scene(checks, driver, url, demo, shots):
    page = figure.Page(driver)
    load(driver, url)
    if not exists(driver, "chapter-code"):
        checks.check("a button for the chapter code's scene", False, "none on the page")
        return
    button = driver.find_element(By.ID, "chapter-code")
    label = button.text
    button.click()
    checks.check("the chapter-code button puts the tee at the chapter code's scene",
                 figure.close_to(page.pose(), figure.CODE_POSE, figure.STEP_TOLERANCE) and
                 figure.close_to(page.pusher_world(), figure.CODE_PUSHER, figure.STEP_TOLERANCE),
                 f"{page.pose()} {page.pusher_world()}")
    set_bugs(driver, BUGS)
    shown = {bug: page.value(f"{bug}-error") for bug in BUGS}
    native = {bug: figure.native(demo, page.pose(), page.pusher_world(), bug)["break_max_err"] for bug in BUGS}
    checks.check("at the chapter code's scene the errors read the chapter's 0.097 / 0.091 / 0.138",
                 all(f"{shown[b]:.3f}" == CHAPTER_ERRORS[b] for b in BUGS), f"page {shown}")
    checks.check("... and are transforms_demo --break's",
                 all(abs(shown[b] - native[b]) <= figure.METRICS_TOLERANCE for b in BUGS), f"native {native}")
    quoted = " / ".join(CHAPTER_ERRORS[b] for b in BUGS)
    checks.check("the button's text gives those numbers", quoted in label, f"{label!r}")
    why = driver.find_element(By.ID, "scenes-why").text if exists(driver, "scenes-why") else ""
    checks.check("a sentence says why the chapter's numbers differ from the caption's", "code" in why, why)
    chromium.viewport_screenshot(driver, shots, "chapter-code-all-bugs")
    reset = driver.find_element(By.ID, "reset")
    reset.click()
    caption = {bug: f"{page.value(f'{bug}-error'):.3f}" for bug in BUGS}
    checks.check("the caption button's text gives the caption pose's errors",
                 " / ".join(caption[b] for b in BUGS) in reset.text, f"{reset.text!r}, page {caption}")
    tee = (page.text("pusher-tee-x"), page.text("pusher-tee-y"))
    rounded = tuple(f"{page.value(c):.3f}" for c in ("pusher-tee-x", "pusher-tee-y"))
    checks.check("the caption's 0.092 is shown against the toolkit's value and its rounding",
                 "0.092" in why and f"({tee[0]}, {tee[1]})" in why and f"({rounded[0]}, {rounded[1]})" in why,
                 f"toolkit ({tee[0]}, {tee[1]}) -> ({rounded[0]}, {rounded[1]})")


def check_bug_labels(checks, driver, url):
    load(driver, url)
    set_bugs(driver, BUGS)
    lines = driver.execute_script("""
      return [...document.querySelectorAll('#bug-markers line')].map(l =>
        [+l.getAttribute('x1'), +l.getAttribute('y1'), +l.getAttribute('x2'), +l.getAttribute('y2')]);""")
    labels = driver.execute_script(
        "return [...document.querySelectorAll('#scene text')].map(t => t.textContent)"
        ".filter(t => t.startsWith('bug #'))")
    for number, line in enumerate(lines, start=1):
        length = math.hypot(line[2] - line[0], line[3] - line[1])
        label = next((l for l in labels if l.startswith(f"bug #{number}")), "")
        numbers = re.findall(r"\d+\.\d+", label)
        checks.check(f"bug #{number}'s label gives the length of its dashed line",
                     numbers and f"{length:.4f}" in numbers, f"label {label!r}, line {length:.4f} m")
    checks.check("three bugs, three lines", len(lines) == 3, f"{len(lines)}")


HOSTILE = [("#pose=1e308,1e308,1e308", "1e308"), ("#pose=1e200,0,0", "1e200"),
           ("#pose=0.1,0.1,1e308", "1e308"), ("#pose=0.1,0,0&pusher=5,0", "5"),
           ("#pose=nan,0,0", "expected"), ("#pose=0.1,0.1", "expected")]


def check_hostile(checks, driver, url):
    page = figure.Page(driver)
    for address, named in HOSTILE:
        chromium.console_problems(driver)
        started = load(driver, url + address)
        status = driver.find_element(By.ID, "status").text
        problems = chromium.console_problems(driver)
        ok = started and page.visible("scene") and figure.close_to(
            page.pose(), figure.CAPTION_POSE, figure.STEP_TOLERANCE)
        checks.check(f"{address}: refused, the caption's pose shown, the value named",
                     ok and named in status and not problems,
                     f"status {status!r}, console {problems}")


def guarded(checks, name, check, *arguments):
    """Runs one group of checks; an element it needs that is missing is its failure."""
    try:
        check(checks, *arguments)
    except Exception as error:  # noqa: BLE001 - a page without the element fails, the rest runs
        checks.check(f"{name}: ran to the end", False, f"{type(error).__name__}: {str(error).splitlines()[0]}")


def run(args):
    checks = chromium.Checks()
    url = "file://" + os.path.abspath(args.page)
    shots = args.screenshots
    driver = chromium.start()
    try:
        only = set(args.only.split(",")) if args.only else None
        for screen in SCREENS:
            if only is None or screen[0] in only:
                guarded(checks, screen[0], check_screen, driver, url, shots, screen)
        chromium.set_viewport(driver, 1280, 800)
        for name, check, extra in (("figure parts", check_figure_parts, ()), ("keys", check_keys, ()),
                                   ("pusher drag", check_pusher_drag, ()),
                                   ("table edge", check_table_edge, ()),
                                   ("signs and header", check_signs_and_header, ()),
                                   ("bug labels", check_bug_labels, ()),
                                   ("chapter scene", check_chapter_scene, (args.demo, shots)),
                                   ("narrow window", check_narrow_window, (shots,)),
                                   ("hostile addresses", check_hostile, ())):
            if only is None or name in only:
                guarded(checks, name, check, driver, url, *extra)
                chromium.viewport_screenshot(driver, shots, "after-" + name.replace(" ", "-"))
    finally:
        chromium.stop(driver)
    print(f"screenshots in {args.screenshots}")
    return checks.close()


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--page", required=True)
    parser.add_argument("--demo", required=True)
    parser.add_argument("--screenshots", required=True)
    parser.add_argument("--only", help="comma-separated screens or check groups (all by default)")
    sys.exit(run(parser.parse_args()))


if __name__ == "__main__":
    main()
