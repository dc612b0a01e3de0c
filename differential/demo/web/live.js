// The live figure's page script. It draws what the WebAssembly module
// (live_api.cc: the toolkit and the demo's scene code) returns and turns input
// into calls of that module; it computes no rotation, frame or point itself.
// Positions arrive in world metres and go straight into SVG attributes inside
// the #world group, whose transform the browser applies.
"use strict";

(function () {
  const BUGS = ["quat-convention", "compose-order", "point-vs-frame"];
  const BUG_NUMBER = {"quat-convention": 1, "compose-order": 2, "point-vs-frame": 3};
  const SVG_NS = "http://www.w3.org/2000/svg";

  const byId = (id) => document.getElementById(id);

  // A number cell: the rounded text a person reads, the full value for tests.
  function show(id, value, digits) {
    const cell = byId(id);
    cell.textContent = value.toFixed(digits);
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

  // Text inside the y-up #world group is flipped back upright at its anchor.
  function setText(element, at, dx, dy) {
    element.setAttribute("transform", `translate(${at[0]},${at[1]}) scale(1,-1)`);
    element.setAttribute("dx", dx);
    element.setAttribute("dy", dy);
  }

  function svgElement(name, attributes) {
    const element = document.createElementNS(SVG_NS, name);
    for (const [key, value] of Object.entries(attributes)) element.setAttribute(key, value);
    return element;
  }

  function start(module) {
    const readout = () => JSON.parse(module.UTF8ToString(module._live_readout()));
    const scene = byId("scene");
    const world = byId("world");

    function render() {
      const r = readout();
      const tee = r.tee;
      const origin = tee.translation;
      const xyzw = byId("toggle-quat-convention").checked;
      // Under bug #1 the tee's arrows are drawn with the misread quaternion,
      // as the chapter's recording does; the right ones stay as a grey ghost.
      const tips = xyzw ? r.bugs["quat-convention"].arrow_tips : tee.arrow_tips;
      setLine(byId("tee-x-axis"), origin, tips[0]);
      setLine(byId("tee-y-axis"), origin, tips[1]);
      setLine(byId("tee-z-axis"), origin, tips[2]);  // end-on (zero length) unless tilted
      byId("tee-ghost").toggleAttribute("hidden", !xyzw);
      setLine(byId("tee-ghost-x"), origin, tee.arrow_tips[0]);
      setLine(byId("tee-ghost-y"), origin, tee.arrow_tips[1]);
      setAt(byId("tee-z-ring"), origin);
      setAt(byId("tee-origin"), origin);
      setText(byId("tee-label"), origin, "0.006", "0.016");
      byId("tee-label").textContent = xyzw ? "tee (arrows wrong: xyzw)" : "tee";
      setAt(byId("pusher"), r.pusher_world);
      setText(byId("pusher-label"), r.pusher_world, "0", "0.022");  // under the dot
      byId("pusher-label").textContent =
          `pusher: (${r.pusher_tee[0].toFixed(3)}, ${r.pusher_tee[1].toFixed(3)}) in tee`;

      show("tee-x", origin[0], 3);
      show("tee-y", origin[1], 3);
      show("tee-yaw", tee.yaw_degrees, 1);
      show("pusher-world-x", r.pusher_world[0], 3);
      show("pusher-world-y", r.pusher_world[1], 3);
      show("pusher-tee-x", r.pusher_tee[0], 4);
      show("pusher-tee-y", r.pusher_tee[1], 4);

      const markers = byId("bug-markers");
      markers.replaceChildren();
      for (const bug of BUGS) {
        const on = byId(`toggle-${bug}`).checked;
        const row = byId(`row-${bug}`);
        row.toggleAttribute("hidden", !on);
        const b = r.bugs[bug];
        show(`${bug}-right-x`, b.correct[0], 4);
        show(`${bug}-right-y`, b.correct[1], 4);
        show(`${bug}-wrong-x`, b.buggy[0], 4);
        show(`${bug}-wrong-y`, b.buggy[1], 4);
        show(`${bug}-error`, b.error, 4);
        if (!on) continue;
        // Where the bug puts the corrupted quantity, joined to where it belongs.
        const link = svgElement("line", {"stroke": "#e65100", "stroke-width": 1.5,
                                         "stroke-dasharray": "5 3", "vector-effect": "non-scaling-stroke"});
        setLine(link, b.correct_world, b.buggy_world);
        const ring = svgElement("circle", {"id": `marker-${bug}`, "r": 0.007, "fill": "none",
                                           "stroke": "#e65100", "stroke-width": 2,
                                           "vector-effect": "non-scaling-stroke"});
        setAt(ring, b.buggy_world);
        const label = svgElement("text", {"font-size": 0.010, "fill": "#b35900"});
        setText(label, b.buggy_world, "0.010", "-0.010");
        label.textContent = `bug #${BUG_NUMBER[bug]}: ${b.error.toFixed(4)} m off`;
        markers.append(link, ring, label);
      }
      scene.dataset.moveMetres = String(r.steps.move_metres);
      scene.dataset.turnDegrees = String(r.steps.turn_degrees);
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

    const KEYS = {
      ArrowLeft: () => module._live_move(-1, 0),
      ArrowRight: () => module._live_move(1, 0),
      ArrowUp: () => module._live_move(0, 1),
      ArrowDown: () => module._live_move(0, -1),
      ",": () => module._live_turn(1),
      ".": () => module._live_turn(-1),
    };
    scene.addEventListener("keydown", (event) => {
      const action = KEYS[event.key];
      if (!action) return;
      event.preventDefault();  // arrows would scroll the page
      action();
      render();
    });

    for (const bug of BUGS) byId(`toggle-${bug}`).addEventListener("change", render);
    byId("reset").addEventListener("click", () => {
      module._live_reset();
      render();
    });

    // A pose in the address, e.g. live.html#pose=0.12,-0.05,51.566&pusher=0.2,0.1
    // (metres, degrees): handed to the module as it is.
    const hash = new URLSearchParams(window.location.hash.slice(1));
    if (hash.has("pose") || hash.has("pusher")) {
      const numbers = (text, count) => {
        const values = (text || "").split(",").map(Number);
        return values.length === count && values.every(Number.isFinite) ? values : null;
      };
      const first = readout();
      const pose = hash.has("pose") ? numbers(hash.get("pose"), 3)
                                    : [first.tee.translation[0], first.tee.translation[1], first.tee.yaw_degrees];
      const pusher = hash.has("pusher") ? numbers(hash.get("pusher"), 2) : first.pusher_world.slice(0, 2);
      if (pose && pusher) {
        module._live_place(pose[0], pose[1], pose[2], pusher[0], pusher[1]);
      } else {
        byId("status").textContent =
            "ignored the address's pose: expected #pose=X,Y,DEG&pusher=X,Y (finite numbers)";
      }
    }

    byId("poster").hidden = true;
    byId("live").hidden = false;
    render();
    document.body.dataset.ready = "true";
  }

  createLiveModule().then(start).catch((error) => {
    byId("status").textContent = `the WebAssembly module did not start: ${error}`;
    console.error("live figure:", error);
  });
})();
