// The live figure's page script. It draws what the WebAssembly module
// (live_api.cc: the toolkit and the demo's scene code) returns and turns input
// into calls of that module; it computes no rotation, frame or point itself.
// Positions arrive in world metres and go straight into SVG attributes inside
// the #world group; the script only fits that group to the figure's size and
// places the text labels (in pixels) where they fit.
"use strict";

(function () {
  const BUGS = ["quat-convention", "compose-order", "point-vs-frame"];
  const BUG_NUMBER = {"quat-convention": 1, "compose-order": 2, "point-vs-frame": 3};
  const SVG_NS = "http://www.w3.org/2000/svg";
  // The figure's margins (CSS px) around the view: the y ticks on the left,
  // the x ticks below.
  const MARGIN = {left: 44, right: 6, top: 6, bottom: 24};
  // Ticks every other grid line (0.1 m).
  const TICK_EVERY_GRID_LINES = 2;

  const byId = (id) => document.getElementById(id);

  // "0.0000", never "-0.0000": a value that rounds to zero is shown unsigned.
  function format(value, digits) {
    const text = value.toFixed(digits);
    return /^-0\.?0*$/.test(text) ? text.slice(1) : text;
  }

  // A number cell: the rounded text a person reads, the full value for tests.
  function show(id, value, digits) {
    const cell = byId(id);
    cell.textContent = format(value, digits);
    cell.dataset.value = String(value);
  }

  function setLine(line, from, to) {
    line.setAttribute("x1", from[0]);
    line.setAttribute("y1", from[1]);
    line.setAttribute("x2", to[0]);
    line.setAttribute("y2", to[1]);
  }

  function setAt(element, at) {
    element.setAttribute("cx", at[0]);
    element.setAttribute("cy", at[1]);
  }

  function setPolygon(polygon, corners) {
    polygon.setAttribute("points", corners.map((c) => `${c[0]},${c[1]}`).join(" "));
  }

  function svgElement(name, attributes) {
    const element = document.createElementNS(SVG_NS, name);
    for (const [key, value] of Object.entries(attributes)) element.setAttribute(key, value);
    return element;
  }

  // --- the view: world metres to the figure's pixels -------------------------
  // The #world group gets translate(ox, oy) scale(s, -s): the view (the table
  // and its margin) as large as the figure allows, centred.
  function fitView(scene, world, table) {
    // (A figure not laid out yet, or hidden, has no size: fitted to a nominal
    // one until the ResizeObserver reports its real size.)
    const width = scene.clientWidth || 720, height = scene.clientHeight || 560;
    scene.setAttribute("viewBox", `0 0 ${width} ${height}`);
    const margin = table.view_margin;
    const min = [table.min[0] - margin, table.min[1] - margin];
    const max = [table.max[0] + margin, table.max[1] + margin];
    const plotWidth = width - MARGIN.left - MARGIN.right;
    const plotHeight = height - MARGIN.top - MARGIN.bottom;
    const s = Math.min(plotWidth / (max[0] - min[0]), plotHeight / (max[1] - min[1]));
    const ox = MARGIN.left + 0.5 * (plotWidth - s * (max[0] - min[0])) - s * min[0];
    const oy = MARGIN.top + 0.5 * (plotHeight - s * (max[1] - min[1])) + s * max[1];
    world.setAttribute("transform", `translate(${ox},${oy}) scale(${s},${-s})`);
    const view = {s, ox, oy, min, max,
                  toPx: (p) => [ox + s * p[0], oy - s * p[1]]};
    // The drawn view in pixels: every label stays inside it.
    const [left, top] = view.toPx([min[0], max[1]]);
    const [right, bottom] = view.toPx([max[0], min[1]]);
    view.box = {left, top, right, bottom};
    drawTicks(view, table.grid_step);
    const bar = byId("scale-bar-svg");
    const barPx = table.grid_step * s;
    bar.setAttribute("width", barPx + 2);
    byId("scale-bar-path").setAttribute("d", `M1,2 V10 M1,6 H${barPx + 1} M${barPx + 1},2 V10`);
    scene.dataset.pxPerMetre = String(s);
    return view;
  }

  // Tick labels in metres below and left of the view, every other grid line.
  function drawTicks(view, step) {
    const ticks = byId("ticks");
    ticks.replaceChildren();
    const every = step * TICK_EVERY_GRID_LINES;
    const add = (x, y, text, anchor) => {
      const t = svgElement("text", {x, y, "text-anchor": anchor, class: "tick"});
      t.textContent = text;
      ticks.append(t);
      return t;
    };
    for (let i = Math.ceil(view.min[0] / every - 1e-9); i * every <= view.max[0] + 1e-9; ++i) {
      const [x] = view.toPx([i * every, 0]);
      add(x, view.box.bottom + 16, format(i * every, 1), "middle");
    }
    for (let i = Math.ceil(view.min[1] / every - 1e-9); i * every <= view.max[1] + 1e-9; ++i) {
      const [, y] = view.toPx([0, i * every]);
      add(view.box.left - 4, y + 5, format(i * every, 1), "end");
    }
    // The axis titles, and no tick label under them.
    const titles = [add(view.box.right - 2, view.box.bottom + 16, "x (m)", "end"),
                    add(view.box.left - 4, view.box.top + 12, "y (m)", "end")].map((t) => t.getBBox());
    for (const tick of [...ticks.children].slice(0, -2)) {
      const box = tick.getBBox();
      const b = {left: box.x, right: box.x + box.width, top: box.y, bottom: box.y + box.height};
      if (titles.some((t) => overlapArea(b, {left: t.x, right: t.x + t.width, top: t.y,
                                             bottom: t.y + t.height}) > 0)) tick.remove();
    }
  }

  // --- labels: each placed where it fits -------------------------------------
  // Candidate offsets (px) from a label's anchor point; the cheapest wins:
  // inside the view, clear of the labels already placed, covering as little of
  // the dots and lines as it can, near its anchor.
  const DIRECTIONS = [[1, -1], [1, 1], [-1, -1], [-1, 1], [0, -1], [0, 1], [1, 0], [-1, 0]];
  const DISTANCES = [10, 22, 38, 58, 84];

  function overlapArea(a, b) {
    const w = Math.min(a.right, b.right) - Math.max(a.left, b.left);
    const h = Math.min(a.bottom, b.bottom) - Math.max(a.top, b.top);
    return w > 0 && h > 0 ? w * h : 0;
  }

  function inside(box, bounds) {
    return box.left >= bounds.left + 2 && box.right <= bounds.right - 2 &&
           box.top >= bounds.top + 2 && box.bottom <= bounds.bottom - 2;
  }

  // Per px² covered: another label costs LABEL_ON_LABEL, a line or a dot
  // ON_LINE_OR_DOT; each px away from the anchor costs DISTANCE_COST, so a
  // label stays near what it names unless that spot covers too much.
  const LABEL_ON_LABEL = 1000;
  const ON_LINE_OR_DOT = 1.5;
  // A label this far (px) from what it names gets a thin leader line to it.
  const LEADER_FROM_PX = 30;
  const DISTANCE_COST = 2;

  function placeLabels(view, items, obstacles) {
    const placed = [];
    const leaders = byId("leaders");
    leaders.replaceChildren();
    const cost = (box) => ON_LINE_OR_DOT * obstacles.reduce((sum, other) => sum + overlapArea(box, other), 0) +
                          LABEL_ON_LABEL * placed.reduce((sum, other) => sum + overlapArea(box, other), 0);
    for (const item of items) {
      const text = item.element;
      text.setAttribute("x", 0);
      text.setAttribute("y", 0);
      const size = text.getBBox();  // at (0, 0): width, and the baseline's offset
      const anchor = view.toPx(item.at);
      let best = null;
      for (const d of DISTANCES) {
        for (const [dx, dy] of DIRECTIONS) {
          // Box beside the anchor in the direction (dx, dy).
          const cx = anchor[0] + dx * d, cy = anchor[1] + dy * d;
          const left = dx > 0 ? cx : dx < 0 ? cx - size.width : cx - 0.5 * size.width;
          const top = dy > 0 ? cy : dy < 0 ? cy - size.height : cy - 0.5 * size.height;
          let box = {left, top, right: left + size.width, bottom: top + size.height};
          let extra = 0;
          if (!inside(box, view.box)) {
            // Pushed back inside; a little worse than a spot that needs no push.
            const shiftX = Math.max(view.box.left + 2 - box.left, 0) + Math.min(view.box.right - 2 - box.right, 0);
            const shiftY = Math.max(view.box.top + 2 - box.top, 0) + Math.min(view.box.bottom - 2 - box.bottom, 0);
            box = {left: box.left + shiftX, right: box.right + shiftX,
                   top: box.top + shiftY, bottom: box.bottom + shiftY};
            extra = 1e-3;
          }
          const c = cost(box) + extra + DISTANCE_COST * d;
          if (!best || c < best.cost) best = {box, cost: c, d};
        }
      }
      text.setAttribute("x", best.box.left - size.x);
      text.setAttribute("y", best.box.top - size.y);
      placed.push(best.box);
      if (best.d >= LEADER_FROM_PX) {
        // From the anchor to the nearest point of the label's box.
        const clamp = (v, lo, hi) => Math.min(Math.max(v, lo), hi);
        const to = [clamp(anchor[0], best.box.left, best.box.right),
                    clamp(anchor[1], best.box.top, best.box.bottom)];
        leaders.append(svgElement("line", {x1: anchor[0], y1: anchor[1], x2: to[0], y2: to[1],
                                           stroke: "#999", "stroke-width": 1}));
      }
    }
  }

  // A box of `radius` px around a point in metres: a dot a label must not cover.
  function dotBox(view, at, radius) {
    const [x, y] = view.toPx(at);
    return {left: x - radius, right: x + radius, top: y - radius, bottom: y + radius};
  }

  // A drawn line from `from` to `to` (metres) as small boxes every few pixels
  // along it, so that a label avoids covering it where it can.
  const LINE_SAMPLE_PX = 6;
  function lineBoxes(view, from, to) {
    const a = view.toPx(from), b = view.toPx(to);
    const steps = Math.max(1, Math.ceil(Math.hypot(b[0] - a[0], b[1] - a[1]) / LINE_SAMPLE_PX));
    const boxes = [];
    for (let i = 0; i <= steps; ++i) {
      const x = a[0] + (b[0] - a[0]) * i / steps, y = a[1] + (b[1] - a[1]) * i / steps;
      boxes.push({left: x - 2, right: x + 2, top: y - 2, bottom: y + 2});
    }
    return boxes;
  }

  function start(module) {
    const scene = byId("scene");
    const world = byId("world");
    const status = byId("status");
    let view = null;
    let message = "";  // a refused address or a stopped move, until the next input

    function readout() {
      const text = module.UTF8ToString(module._live_readout());
      const r = JSON.parse(text);
      if (!r.finite) throw new Error("the toolkit returned a number that is not finite");
      return r;
    }

    function render() {
      let r;
      try {
        r = readout();
      } catch (error) {
        // Never a broken page: back to the caption, saying why.
        module._live_reset();
        r = readout();
        message = `${error.message}; back to the caption's pose`;
        console.warn("live figure:", error.message);
      }
      if (!view) view = fitView(scene, world, r.table);
      const tee = r.tee;
      const origin = tee.translation;
      const xyzw = byId("toggle-quat-convention").checked;
      // Under bug #1 the tee is drawn with the misread quaternion, as the
      // chapter's recording does; the right one stays as a grey ghost.
      const shown = xyzw ? r.bugs["quat-convention"] : tee;
      setLine(byId("tee-x-axis"), origin, shown.arrow_tips[0]);
      setLine(byId("tee-y-axis"), origin, shown.arrow_tips[1]);
      setLine(byId("tee-z-axis"), origin, shown.arrow_tips[2]);  // end-on (zero length) unless tilted
      setPolygon(byId("tee-outline"), shown.outline);
      byId("tee-ghost").toggleAttribute("hidden", !xyzw);
      setLine(byId("tee-ghost-x"), origin, tee.arrow_tips[0]);
      setLine(byId("tee-ghost-y"), origin, tee.arrow_tips[1]);
      setPolygon(byId("tee-ghost-outline"), tee.outline);
      setAt(byId("tee-z-ring"), origin);
      setAt(byId("tee-origin"), origin);
      byId("tee-label").textContent = xyzw ? "tee (arrows wrong: xyzw)" : "tee";
      setAt(byId("pusher"), r.pusher_world);
      byId("pusher-label").textContent =
          `pusher: (${format(r.pusher_tee[0], 3)}, ${format(r.pusher_tee[1], 3)}) in tee`;
      byId("table-edge").classList.toggle("at-edge", tee.at_edge);

      show("tee-x", origin[0], 3);
      show("tee-y", origin[1], 3);
      show("tee-yaw", tee.yaw_degrees, 1);
      show("pusher-world-x", r.pusher_world[0], 3);
      show("pusher-world-y", r.pusher_world[1], 3);
      show("pusher-tee-x", r.pusher_tee[0], 4);
      show("pusher-tee-y", r.pusher_tee[1], 4);

      const markers = byId("bug-markers");
      markers.replaceChildren();
      const labels = byId("labels");
      for (const old of labels.querySelectorAll(".bug-label")) old.remove();
      const items = [{element: byId("tee-label"), at: origin},
                     {element: byId("pusher-label"), at: r.pusher_world},
                     {element: byId("world-label"), at: [0, 0]}];
      const obstacles = [dotBox(view, origin, 8), dotBox(view, r.pusher_world, 9),
                         dotBox(view, [0, 0], 7)];
      const segments = [[[0, 0], [0.1, 0]], [[0, 0], [0, 0.1]],
                        [origin, shown.arrow_tips[0]], [origin, shown.arrow_tips[1]]];
      if (xyzw) segments.push([origin, tee.arrow_tips[0]], [origin, tee.arrow_tips[1]]);
      const [t0, t1] = [r.table.min, r.table.max];  // the table's dashed edge
      segments.push([t0, [t1[0], t0[1]]], [[t1[0], t0[1]], t1], [t1, [t0[0], t1[1]]], [[t0[0], t1[1]], t0]);
      shown.outline.forEach((corner, i) => segments.push([corner, shown.outline[(i + 1) % shown.outline.length]]));
      let anyOn = false;
      for (const bug of BUGS) {
        const on = byId(`toggle-${bug}`).checked;
        anyOn = anyOn || on;
        const row = byId(`row-${bug}`);
        row.toggleAttribute("hidden", !on);
        const b = r.bugs[bug];
        show(`${bug}-right-x`, b.correct[0], 4);
        show(`${bug}-right-y`, b.correct[1], 4);
        show(`${bug}-wrong-x`, b.buggy[0], 4);
        show(`${bug}-wrong-y`, b.buggy[1], 4);
        show(`${bug}-error`, b.error, 4);
        if (!on) continue;
        // Where the bug puts the corrupted quantity, joined to where it belongs;
        // the label gives that line's length.
        const link = svgElement("line", {"id": `link-${bug}`, "stroke": "#e65100", "stroke-width": 1.5,
                                         "stroke-dasharray": "5 3", "vector-effect": "non-scaling-stroke"});
        setLine(link, b.correct_world, b.buggy_world);
        const ring = svgElement("circle", {"id": `marker-${bug}`, "r": 0.007, "fill": "none",
                                           "stroke": "#e65100", "stroke-width": 2,
                                           "vector-effect": "non-scaling-stroke"});
        setAt(ring, b.buggy_world);
        markers.append(link, ring);
        const label = svgElement("text", {"id": `label-${bug}`, "class": "label bug-label",
                                          "fill": "#b35900", "data-distance": String(b.distance)});
        const seen = inside(dotBox(view, b.buggy_world, 0), view.box);
        label.textContent = `bug #${BUG_NUMBER[bug]}: ${format(b.distance, 4)} m apart` +
                            (seen ? "" : " (off the figure)");
        labels.append(label);
        const clamp = (v, lo, hi) => Math.min(Math.max(v, lo), hi);
        items.push({element: label, at: [clamp(b.buggy_world[0], view.min[0], view.max[0]),
                                         clamp(b.buggy_world[1], view.min[1], view.max[1])]});
        obstacles.push(dotBox(view, b.buggy_world, 9));
        segments.push([b.correct_world, b.buggy_world]);
      }
      byId("bugs").toggleAttribute("hidden", !anyOn);
      for (const [from, to] of segments) obstacles.push(...lineBoxes(view, from, to));
      placeLabels(view, items, obstacles);

      const edge = `the tee stopped at the table's edge (x from ${format(r.table.min[0], 2)} to ` +
                   `${format(r.table.max[0], 2)} m, y from ${format(r.table.min[1], 2)} to ` +
                   `${format(r.table.max[1], 2)} m)`;
      status.textContent = message || (tee.at_edge ? edge : "");
      scene.dataset.moveMetres = String(r.steps.move_metres);
      scene.dataset.turnDegrees = String(r.steps.turn_degrees);
      return r;
    }

    // Input: each starts with no message, so that one stays until the next.
    function act(action) {
      message = "";
      action();
      render();
    }

    // The pointer in world metres, through the browser's own screen matrix.
    function pointerInWorld(event) {
      const point = new DOMPoint(event.clientX, event.clientY);
      return point.matrixTransform(world.getScreenCTM().inverse());
    }

    let dragging = null;
    scene.addEventListener("pointerdown", (event) => {
      event.preventDefault();  // no text selection while dragging
      scene.focus();
      if (event.target === byId("pusher")) {
        // The pusher is fixed in the world: a drag on it must not move the tee.
        message = "the pusher is fixed in the world: drag the tee (anywhere else on the table)";
        render();
        return;
      }
      message = "";
      const at = pointerInWorld(event);
      module._live_drag_start(at.x, at.y);
      dragging = event.pointerId;
      scene.setPointerCapture(event.pointerId);
      scene.style.cursor = "grabbing";
    });
    scene.addEventListener("pointermove", (event) => {
      if (dragging !== event.pointerId) return;
      const at = pointerInWorld(event);
      module._live_drag_to(at.x, at.y);
      render();
    });
    const endDrag = (event) => {
      if (dragging !== event.pointerId) return;
      dragging = null;
      scene.style.cursor = "";
    };
    scene.addEventListener("pointerup", endDrag);
    scene.addEventListener("pointercancel", endDrag);

    const ACTIONS = {
      "move-left": () => module._live_move(-1, 0),
      "move-right": () => module._live_move(1, 0),
      "move-up": () => module._live_move(0, 1),
      "move-down": () => module._live_move(0, -1),
      "turn-ccw": () => module._live_turn(1),
      "turn-cw": () => module._live_turn(-1),
    };
    const KEYS = {ArrowLeft: "move-left", ArrowRight: "move-right", ArrowUp: "move-up",
                  ArrowDown: "move-down", ",": "turn-ccw", ".": "turn-cw"};
    // On the whole page, from load on and after a click on any of its buttons
    // or toggles; not while typing in a text field (the page has none, but a
    // browser extension may add one).
    const typing = (target) => target instanceof HTMLElement &&
        (target.isContentEditable || target.matches("textarea, select, " +
         "input:not([type=checkbox]):not([type=radio]):not([type=button]):not([type=reset])"));
    document.addEventListener("keydown", (event) => {
      const name = KEYS[event.key];
      if (!name || event.ctrlKey || event.metaKey || event.altKey || typing(event.target)) return;
      event.preventDefault();  // arrows would scroll the page
      act(ACTIONS[name]);
    });
    for (const [name, action] of Object.entries(ACTIONS)) {
      byId(name).addEventListener("click", () => act(action));
    }

    for (const bug of BUGS) byId(`toggle-${bug}`).addEventListener("change", () => act(() => {}));
    byId("reset").addEventListener("click", () => act(() => module._live_reset()));
    byId("chapter-code").addEventListener("click", () => act(() => module._live_chapter_code()));
    new ResizeObserver(() => {
      view = null;
      render();
    }).observe(scene);

    // A pose in the address, e.g. live.html#pose=0.12,-0.05,51.566&pusher=0.2,0.1
    // (metres, degrees); the module refuses a value off the table, and the
    // page names it.
    const hash = new URLSearchParams(window.location.hash.slice(1));
    if (hash.has("pose") || hash.has("pusher")) {
      const numbers = (text, count) => {
        const values = (text || "").split(",").map((part) => part.trim() === "" ? NaN : Number(part));
        return values.length === count && values.every(Number.isFinite) ? values : null;
      };
      const first = readout();
      const pose = hash.has("pose") ? numbers(hash.get("pose"), 3)
                                    : [first.tee.translation[0], first.tee.translation[1], first.tee.yaw_degrees];
      const pusher = hash.has("pusher") ? numbers(hash.get("pusher"), 2) : first.pusher_world.slice(0, 2);
      if (pose && pusher) {
        const refused = module._live_place(pose[0], pose[1], pose[2], pusher[0], pusher[1]);
        if (refused !== 0) {
          // Named as the address wrote it.
          const written = [...(hash.get("pose") || ",,").split(","), ...(hash.get("pusher") || ",").split(",")];
          const t = first.table;
          const xs = `x from ${format(t.min[0], 2)} to ${format(t.max[0], 2)} m`;
          const ys = `y from ${format(t.min[1], 2)} to ${format(t.max[1], 2)} m`;
          const [name, range] = [["pose x", `off the table: ${xs}`], ["pose y", `off the table: ${ys}`],
                                 ["pose yaw", `beyond -${t.max_yaw_degrees} to ${t.max_yaw_degrees}°`],
                                 ["pusher x", `off the table: ${xs}`],
                                 ["pusher y", `off the table: ${ys}`]][refused - 1];
          message = `refused the address: ${name} = ${written[refused - 1].trim()} is ${range}; ` +
                    "showing the caption's pose";
        }
      } else {
        message = "ignored the address's pose: expected #pose=X,Y,DEG&pusher=X,Y (finite numbers)";
      }
    }

    byId("poster").hidden = true;
    byId("live").hidden = false;
    render();
    document.body.dataset.ready = "true";
  }

  createLiveModule().then((module) => {
    try {
      start(module);
    } catch (error) {
      byId("status").textContent = `the live figure failed: ${error}`;
      console.error("live figure:", error);
    }
  }, (error) => {
    byId("status").textContent = `the WebAssembly module did not start: ${error}`;
    console.error("live figure:", error);
  });
})();
