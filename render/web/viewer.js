// The vomcts replay viewer (docs/viewer.md). Reads the page's one JSON block
// (written by `vomcts view`, render/web/viewer_data.cpp) and draws one or two
// episodes on canvases with one timeline, a step panel and uPlot charts.
// Frame f is the state at t = f dt (0 = the initial state, f = after step
// f - 1) with the decision taken from it (step f), as in the GIF replays.
"use strict";
(function () {
  const DATA = JSON.parse(document.getElementById("vomcts-data").textContent);
  const EPISODES = DATA.episodes;
  /// A scenario preview (`vomcts view SCENARIO.yaml`): scripted motion, no planner.
  const PREVIEW = DATA.kind === "preview";

  /// Obstacle colours by behaviour type (docs/viewer.md lists them; the
  /// browser test checks drawn pixels against this table's documentation).
  const KIND_COLOURS = {
    intention: [0, 0, 0],
    intention_text: [85, 85, 85],
    static: [150, 150, 150],
    linear: [0, 150, 136],
    trefoil: [156, 39, 176],
    waypoints: [121, 85, 72],
    playback: [233, 30, 99],
    orca: [255, 152, 0],
    social_force: [130, 150, 0],
    recorded: [0, 172, 212],
    unknown: [96, 125, 139],
  };
  const COLOURS = {
    wall: "rgb(48,48,48)",
    robot: "rgb(30,90,220)",
    robot_tick: "rgb(255,255,255)",
    robot_trail: "rgb(130,165,235)",
    goal: "rgb(220,30,30)",
    trail: "rgba(120,120,120,0.45)",
    velocity: "rgb(220,60,0)",
    r2_fill: "rgba(255,232,150,0.55)",
    r2_edge: "rgb(225,185,40)",
    r1_edge: "rgb(90,190,255)",
    vo_safe: "rgb(40,170,70)",
    vo_forbidden: "rgb(225,45,45)",
    contact: "rgb(235,0,200)",
    collided: "rgb(255,140,0)",
    removed: "rgb(200,0,0)",
    ids: "rgb(20,20,20)",
  };
  /// Timeline marker colours, one per event kind.
  const EVENT_COLOURS = {
    collision: "#d00000",
    contact: "#eb00c8",
    removal: "#2060ff",
    near_miss: "#ff9800",
    clamped: "#7b1fa2",
    warning: "#795548",
  };
  const SPEEDS = [0.25, 0.5, 1, 2, 4, 8, 16, 32];
  const TRAIL_FRAMES = 15;   // frames of obstacle trail
  const ARROW_S = 1;         // s: a velocity arrow reaches where the obstacle would be this much later
  const VIEW_PX = EPISODES.length > 1 ? 440 : 600;  // canvas width, CSS px
  const MARGIN_PX = 10;

  const TOGGLES = [
    ["ids", "ids", PREVIEW],
    ["velocity", "velocity arrows", true],
    ["trails", "trails", true],
    ["radii", "inflated radii", false],
    ["vo", "VO arcs", true],
    ["tree", "tree (root actions)", false],
    ["contacts", "contacts", true],
  ];
  const show = {};
  for (const [key, , on] of TOGGLES) show[key] = on;

  const frameCount = Math.max(...EPISODES.map((e) => e.frames.length));
  let frame = 0;
  let playing = false;
  let speedIndex = SPEEDS.indexOf(1);
  let hover = null;  // {view, id}

  // ---- geometry -------------------------------------------------------
  function makeView(ep, index) {
    const [x0, y0, x1, y1] = ep.world.map;
    const scale = (VIEW_PX - 2 * MARGIN_PX) / Math.max(x1 - x0, (y1 - y0) * 0.01);
    const heightPx = Math.round(2 * MARGIN_PX + (y1 - y0) * scale);
    const wrap = document.createElement("div");
    wrap.className = "view";
    const label = document.createElement("div");
    label.className = "view-label";
    label.textContent = PREVIEW ? ep.label
      : (EPISODES.length > 1 ? "ABCD"[index] + ": " : "") + ep.planner + " (" + ep.label + ")";
    label.title = paramText(ep.params);
    const canvas = document.createElement("canvas");
    canvas.className = "scene";
    const dpr = window.devicePixelRatio || 1;
    canvas.style.width = VIEW_PX + "px";
    canvas.style.height = heightPx + "px";
    canvas.width = Math.round(VIEW_PX * dpr);
    canvas.height = Math.round(heightPx * dpr);
    canvas.dataset.view = String(index);
    wrap.append(label, canvas);
    document.getElementById("views").append(wrap);
    const ctx = canvas.getContext("2d", { willReadFrequently: false });
    const view = {
      ep, canvas, ctx, dpr, scale, heightPx,
      /// World (m) to canvas CSS pixels.
      toPx(x, y) { return [MARGIN_PX + (x - x0) * scale, heightPx - MARGIN_PX - (y - y0) * scale]; },
    };
    canvas.addEventListener("mousemove", (ev) => onHover(view, ev));
    canvas.addEventListener("mouseleave", () => { hover = null; tooltip.hidden = true; drawAll(); });
    return view;
  }

  function paramText(params) {
    const keys = Object.keys(params || {});
    if (!keys.length) return "";
    return "{" + keys.map((k) => k + "=" + params[k]).join(", ") + "}";
  }

  function rgb(c) { return "rgb(" + c[0] + "," + c[1] + "," + c[2] + ")"; }
  function kindOf(ep, id) {
    const row = ep.obstacles[String(id)];
    return row ? row.kind : "unknown";
  }
  function kindColour(kind) { return KIND_COLOURS[kind] || KIND_COLOURS.unknown; }

  const MM = 1000;  // the frames' positions are in mm, velocities in mm/s
  /// The obstacles of frame f: [{id, x, y, vx, vy, r}] (m, m/s).
  function obstaclesAt(ep, f) {
    const fr = ep.frames[f];
    const out = [];
    const o = fr.o;
    for (let i = 0, n = 0; i < o.length; i += 5, ++n) {
      const id = o[i];
      const row = ep.obstacles[String(id)];
      out.push({ id, x: o[i + 1] / MM, y: o[i + 2] / MM, vx: o[i + 3] / MM, vy: o[i + 4] / MM,
                 r: fr.r ? fr.r[n] : row.r, vmax: row.vmax, kind: row.kind });
    }
    return out;
  }

  // ---- drawing --------------------------------------------------------
  function disc(ctx, x, y, r, fill, stroke, width) {
    ctx.beginPath();
    ctx.arc(x, y, r, 0, 2 * Math.PI);
    if (fill) { ctx.fillStyle = fill; ctx.fill(); }
    if (stroke) { ctx.strokeStyle = stroke; ctx.lineWidth = width || 1; ctx.stroke(); }
  }
  function line(ctx, a, b, colour, width) {
    ctx.beginPath();
    ctx.moveTo(a[0], a[1]);
    ctx.lineTo(b[0], b[1]);
    ctx.strokeStyle = colour;
    ctx.lineWidth = width;
    ctx.stroke();
  }
  function arrow(ctx, a, b, colour) {
    const dx = b[0] - a[0], dy = b[1] - a[1];
    const len = Math.hypot(dx, dy);
    if (len < 1) return;
    line(ctx, a, b, colour, 1.6);
    const ux = dx / len, uy = dy / len, head = Math.min(6, len * 0.5);
    ctx.beginPath();
    ctx.moveTo(b[0], b[1]);
    ctx.lineTo(b[0] - ux * head - uy * head * 0.5, b[1] - uy * head + ux * head * 0.5);
    ctx.lineTo(b[0] - ux * head + uy * head * 0.5, b[1] - uy * head - ux * head * 0.5);
    ctx.closePath();
    ctx.fillStyle = colour;
    ctx.fill();
  }

  function draw(view, f) {
    const { ep, ctx, dpr, scale } = view;
    const w = ep.world;
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    ctx.fillStyle = "#fff";
    ctx.fillRect(0, 0, VIEW_PX, view.heightPx);
    const last = ep.frames.length - 1;
    const fi = Math.min(f, last);
    const ended = f > last;
    const obstacles = obstaclesAt(ep, fi);
    const robot = ep.frames[fi].robot;
    const step = fi < ep.steps.length ? ep.steps[fi] : null;  // the decision taken from this state
    const dt = w.dt;

    // Inflated radii r2 = r_i + r_R + v_max,i t_s (Algorithm 1) and the robot's r1 = v_max t_s.
    if (show.radii) {
      for (const o of obstacles) {
        const [px, py] = view.toPx(o.x, o.y);
        disc(ctx, px, py, (o.r + w.robot_radius + o.vmax * dt) * scale, COLOURS.r2_fill, COLOURS.r2_edge, 1);
      }
    }
    // Trails: the last TRAIL_FRAMES positions of each obstacle and of the robot.
    if (show.trails) {
      const from = Math.max(0, fi - TRAIL_FRAMES);
      const paths = new Map();
      for (let g = from; g <= fi; ++g)
        for (const o of obstaclesAt(ep, g)) {
          if (!paths.has(o.id)) paths.set(o.id, []);
          paths.get(o.id).push(view.toPx(o.x, o.y));
        }
      ctx.lineWidth = 2;
      ctx.strokeStyle = COLOURS.trail;
      for (const pts of paths.values()) {
        if (pts.length < 2) continue;
        ctx.beginPath();
        ctx.moveTo(pts[0][0], pts[0][1]);
        for (const p of pts) ctx.lineTo(p[0], p[1]);
        ctx.stroke();
      }
    }
    // The robot's whole path so far.
    ctx.beginPath();
    for (let g = 0; g <= fi; ++g) {
      const p = view.toPx(ep.frames[g].robot[0], ep.frames[g].robot[1]);
      if (g === 0) ctx.moveTo(p[0], p[1]); else ctx.lineTo(p[0], p[1]);
    }
    ctx.strokeStyle = COLOURS.robot_trail;
    ctx.lineWidth = 2;
    ctx.stroke();
    // Walls (borders first) and the goal with its tolerance.
    for (let i = 0; i < w.walls.length; ++i) {
      const s = w.walls[i];
      line(ctx, view.toPx(s[0], s[1]), view.toPx(s[2], s[3]), COLOURS.wall, i < w.border_walls ? 4 : 3);
    }
    const g = view.toPx(w.goal[0], w.goal[1]);
    disc(ctx, g[0], g[1], w.goal_tolerance * scale, null, COLOURS.goal, 1);
    line(ctx, [g[0] - 7, g[1] - 7], [g[0] + 7, g[1] + 7], COLOURS.goal, 2.5);
    line(ctx, [g[0] - 7, g[1] + 7], [g[0] + 7, g[1] - 7], COLOURS.goal, 2.5);

    // Obstacles, coloured by kind; an obstacle the robot touched has an orange ring.
    const touched = new Set();
    const arriving = fi > 0 ? ep.steps[fi - 1] : null;  // the step that led here
    if (arriving) for (const c of arriving.contacts) if (c.body === "obstacle") touched.add(c.id);
    for (const o of obstacles) {
      const [px, py] = view.toPx(o.x, o.y);
      disc(ctx, px, py, o.r * scale, rgb(kindColour(o.kind)), null);
      if (show.contacts && touched.has(o.id)) disc(ctx, px, py, o.r * scale + 2, null, COLOURS.collided, 3);
      if (hover && hover.view === view && hover.id === o.id) disc(ctx, px, py, o.r * scale + 3, null, "#000", 1.5);
    }
    // Obstacles removed at the end of the step that led here: a red cross where they left.
    if (arriving) for (const [, x, y] of arriving.removed) {
      const p = view.toPx(x, y);
      line(ctx, [p[0] - 5, p[1] - 5], [p[0] + 5, p[1] + 5], COLOURS.removed, 2);
      line(ctx, [p[0] - 5, p[1] + 5], [p[0] + 5, p[1] - 5], COLOURS.removed, 2);
    }
    // True velocities (the world's, never shown to planners), from the disc's edge, ARROW_S long.
    if (show.velocity) {
      for (const o of obstacles) {
        const v = Math.hypot(o.vx, o.vy);
        if (v < 1e-6) continue;
        const ux = o.vx / v, uy = o.vy / v;
        const a = view.toPx(o.x + ux * o.r, o.y + uy * o.r);
        const b = view.toPx(o.x + ux * o.r + o.vx * ARROW_S, o.y + uy * o.r + o.vy * ARROW_S);
        arrow(ctx, a, b, COLOURS.velocity);
      }
    }

    // The robot: disc, heading tick from off-centre, r1 ring with the radii overlay.
    const [rx, ry] = view.toPx(robot[0], robot[1]);
    const rr = w.robot_radius * scale;
    if (show.radii) disc(ctx, rx, ry, ep.robot_limits.max_speed * dt * scale + rr, null, COLOURS.r1_edge, 1.5);
    disc(ctx, rx, ry, rr, COLOURS.robot, null);
    const h = robot[2];
    line(ctx, [rx + Math.cos(h) * rr * 0.25, ry - Math.sin(h) * rr * 0.25],
         [rx + Math.cos(h) * rr, ry - Math.sin(h) * rr], COLOURS.robot_tick, 2);

    if (step && !ended) {
      // VO arcs: rings at r_R + |v| t_s, safe intervals green over a red turning window.
      if (show.vo && step.safe_forward) {
        const lim = ep.robot_limits;
        const turn = Math.min(Math.PI, lim.max_turn_rate * dt);
        const ring = (speed, offset, safe, radiusPx) => {
          ctx.lineWidth = 3;
          ctx.strokeStyle = COLOURS.vo_forbidden;
          ctx.beginPath();
          ctx.arc(rx, ry, radiusPx, -(h + offset + turn), -(h + offset - turn));
          ctx.stroke();
          ctx.strokeStyle = COLOURS.vo_safe;
          for (const [lo, hi] of safe) {
            ctx.beginPath();
            ctx.arc(rx, ry, radiusPx, -(hi + offset), -(lo + offset));
            ctx.stroke();
          }
        };
        ring(lim.max_speed, 0, step.safe_forward, rr + lim.max_speed * dt * scale + 5);
        ring(Math.abs(lim.min_speed), Math.PI, step.safe_backward || [], rr + Math.abs(lim.min_speed) * dt * scale + 5);
      }
      // Root actions of the planner's tree: rays |v| t_s long, red (worst Q) to green (best).
      if (show.tree && step.root_actions && step.root_model === "heading_jump") {
        const qs = step.root_actions.map((a) => a[2]).filter((q) => q !== null);
        const lo = Math.min(...qs), hi = Math.max(...qs);
        for (const [speed, heading, q, visits] of step.root_actions) {
          const t = q === null || hi === lo ? 0.5 : (q - lo) / (hi - lo);
          const colour = visits > 0 ? "rgb(" + Math.round(230 * (1 - t)) + "," + Math.round(60 + 140 * t) + ",40)" : "#bbb";
          const dir = speed < 0 ? heading + Math.PI : heading;
          const len = Math.abs(speed) * dt * scale;
          line(ctx, [rx + Math.cos(dir) * rr, ry - Math.sin(dir) * rr],
               [rx + Math.cos(dir) * (rr + len * 4), ry - Math.sin(dir) * (rr + len * 4)], colour, 1.5);
        }
      }
    }
    // Contacts of the step that led here: points with their normals.
    if (show.contacts && arriving) {
      for (const c of arriving.contacts) {
        const p = view.toPx(c.point[0], c.point[1]);
        disc(ctx, p[0], p[1], 4, COLOURS.contact, "#fff", 1);
      }
    }
    if (show.ids) {
      ctx.font = "11px sans-serif";
      ctx.fillStyle = COLOURS.ids;
      for (const o of obstacles) {
        const [px, py] = view.toPx(o.x, o.y);
        ctx.fillText(String(o.id), px + o.r * scale * 0.75 + 1, py - o.r * scale * 0.75 - 1);
      }
    }
    if (ended) {
      ctx.fillStyle = "rgba(255,255,255,0.6)";
      ctx.fillRect(0, 0, VIEW_PX, 22);
      ctx.fillStyle = "#000";
      ctx.font = "13px sans-serif";
      ctx.fillText("ended at frame " + last + " (" + ep.summary.outcome + ")", 8, 15);
    }
  }

  // ---- events -----------------------------------------------------------
  /// Events shown at frame f of an episode: what happened in the step that
  /// led there (contacts, removals, a near miss at its end) and what was
  /// decided from it (a clamped command, warnings).
  function eventsAt(ep, f) {
    const out = [];
    const arriving = f > 0 && f - 1 < ep.steps.length ? ep.steps[f - 1] : null;
    if (arriving) {
      if (arriving.contacts.length) {
        const ended = f === ep.frames.length - 1 && ep.summary.collision;
        out.push(ended ? "collision" : "contact");
      }
      if (arriving.removed.length) out.push("removal");
      const cl = ep.frames[f].clearance;
      if (cl !== null && cl >= 0 && cl < ep.near_miss) out.push("near_miss");
    }
    const step = f < ep.steps.length ? ep.steps[f] : null;
    if (step) {
      if (step.requested) out.push("clamped");
      if (step.warnings.length) out.push("warning");
    }
    if (f === ep.frames.length - 1 && ep.summary.outcome === "collision" && !out.includes("collision"))
      out.push("collision");
    return out;
  }

  function buildMarkers() {
    const box = document.getElementById("markers");
    const span = Math.max(1, frameCount - 1);
    const seen = new Set();
    EPISODES.forEach((ep) => {
      for (let f = 0; f < ep.frames.length; ++f)
        for (const kind of eventsAt(ep, f)) {
          const key = f + kind;
          if (seen.has(key)) continue;
          seen.add(key);
          const m = document.createElement("div");
          m.className = "marker event-" + kind;
          m.style.left = (100 * f / span) + "%";
          m.style.background = EVENT_COLOURS[kind];
          m.title = kind.replace("_", " ") + " at frame " + f;
          m.dataset.frame = String(f);
          m.addEventListener("click", () => setFrame(f));
          box.append(m);
        }
    });
    if (DATA.first_difference !== undefined && DATA.first_difference !== null) {
      const m = document.createElement("div");
      m.className = "marker difference";
      m.id = "difference-marker";
      m.style.left = (100 * DATA.first_difference / span) + "%";
      m.title = "first difference at frame " + DATA.first_difference;
      m.dataset.frame = String(DATA.first_difference);
      m.addEventListener("click", () => setFrame(DATA.first_difference));
      box.append(m);
      const button = document.getElementById("goto-difference");
      button.hidden = false;
      button.textContent = "first difference: frame " + DATA.first_difference;
      button.addEventListener("click", () => setFrame(DATA.first_difference));
    }
    const legend = document.getElementById("legend");
    for (const [kind, colour] of Object.entries(EVENT_COLOURS)) {
      const s = document.createElement("span");
      s.innerHTML = '<span class="swatch tick" style="background:' + colour + '"></span>' + kind.replace("_", " ");
      legend.append(s);
    }
    const kinds = new Set();
    EPISODES.forEach((ep) => Object.values(ep.obstacles).forEach((o) => kinds.add(o.kind)));
    for (const kind of kinds) {
      const s = document.createElement("span");
      s.innerHTML = '<span class="swatch" style="background:' + rgb(kindColour(kind)) + '"></span>' + kind;
      legend.append(s);
    }
  }

  // ---- panel ------------------------------------------------------------
  function esc(s) {
    return String(s).replace(/[&<>"]/g, (c) => ({ "&": "&amp;", "<": "&lt;", ">": "&gt;", '"': "&quot;" })[c]);
  }
  function num(v, digits) {
    if (v === null || v === undefined) return "–";
    if (digits === "auto") return Number.isInteger(v) ? String(v) : Number(v).toFixed(4);
    return Number(v).toFixed(digits === undefined ? 3 : digits);
  }
  const COMMAND_NAMES = { heading_jump: ["speed", "heading"], unicycle: ["v", "omega"], diff_drive: ["left", "right"] };
  function actionText(a) {
    const names = COMMAND_NAMES[a.model] || ["u0", "u1"];
    return names[0] + " " + num(a.u[0]) + ", " + names[1] + " " + num(a.u[1]);
  }
  function row(name, value, cls) {
    return "<tr" + (cls ? ' class="' + cls + '"' : "") + "><td>" + esc(name) + "</td><td>" + value + "</td></tr>";
  }

  function panelHtml(ep, f, index) {
    const last = ep.frames.length - 1;
    const fi = Math.min(f, last);
    const fr = ep.frames[fi];
    const step = fi < ep.steps.length ? ep.steps[fi] : null;
    const arriving = fi > 0 ? ep.steps[fi - 1] : null;
    let h = "<h2>" + (PREVIEW ? "scripted motion" : (EPISODES.length > 1 ? "ABCD"[index] + ": " : "") + esc(ep.planner)) +
      "</h2><table>";
    h += row("time", num(fi * ep.world.dt, 2) + " s (frame " + fi + " of " + last + ")");
    if (!PREVIEW) {
      h += row("outcome", esc(ep.summary.outcome) + " in " + ep.summary.steps + " steps");
      h += row("settings", esc(paramText(ep.params)));
    }
    h += row("robot", "(" + num(fr.robot[0]) + ", " + num(fr.robot[1]) + "), heading " + num(fr.robot[2]) +
             " rad, speed " + num(fr.robot[3]) + " m/s");
    h += row("to goal", num(fr.goal_distance) + " m");
    h += row("clearance", num(fr.clearance) + " m to obstacles, " + num(fr.wall_clearance) + " m to walls");
    h += "</table>";
    if (arriving) {
      h += "<h3>step " + (fi - 1) + " (led here)</h3><table>";
      if (!PREVIEW) h += row("reward", num(arriving.reward, 4) + ", return " + num(arriving.return, 4));
      for (const c of arriving.contacts)
        h += row("contact", esc(c.body) + " " + c.id + " at sub-step " + c.substep + ", closing " +
                 num(c.closing_speed) + " m/s, fault: " + esc(c.fault), "warning");
      for (const [id] of arriving.removed) h += row("removed", "obstacle " + id);
      h += "</table>";
    }
    if (step && !PREVIEW) {
      h += "<h3>step " + fi + " (decided here)</h3><table>";
      if (step.requested) h += row("requested", actionText(step.requested), "warning");
      h += row(step.requested ? "executed" : "action", actionText(step.action));
      h += row("planning", num(step.planning_time * 1000, 2) + " ms");
      for (const [k, v] of Object.entries(step.scalars)) h += row(k, num(v, "auto"));
      if (step.safe_forward) h += row("VO safe", step.safe_forward.length + " forward, " +
                                     (step.safe_backward || []).length + " backward intervals");
      if (step.root_actions) h += row("root actions", String(step.root_actions.length));
      for (const w of step.warnings) h += row("warning", esc(w), "warning");
      h += "</table>";
    }
    return h;
  }

  // ---- charts -----------------------------------------------------------
  const charts = [];
  function buildCharts() {
    if (typeof uPlot === "undefined") return;
    const xs = Array.from({ length: frameCount }, (_, i) => i);
    const perFrame = (ep, pick) => xs.map((f) => (f < ep.frames.length ? pick(ep.frames[f]) : null));
    const perStep = (ep, pick) => xs.map((f) => (f < ep.steps.length ? pick(ep.steps[f]) : null));
    const series = [
      ["robot speed (m/s)", (ep) => perFrame(ep, (fr) => fr.robot[3])],
      ["obstacle clearance (m)", (ep) => perFrame(ep, (fr) => fr.clearance)],
      ["planning time (ms)", (ep) => perStep(ep, (s) => (s.planning_time === null ? null : s.planning_time * 1000))],
      ["reward per step", (ep) => perStep(ep, (s) => s.reward)],
    ];
    // A preview has no planner: only the clearance around the standing robot.
    if (PREVIEW) series.splice(0, series.length, series[1]);
    const strokes = ["#1e5adc", "#e65100"];
    const width = EPISODES.length > 1 ? 440 : 300;
    for (const [title, pick] of series) {
      const box = document.createElement("div");
      box.className = "chart";
      document.getElementById("charts").append(box);
      const opts = {
        title, width, height: 160,
        scales: { x: { time: false } },
        legend: { show: EPISODES.length > 1 },
        cursor: { drag: { x: false, y: false } },
        series: [{ label: "frame" }].concat(EPISODES.map((ep, i) => ({
          label: EPISODES.length > 1 ? "ABCD"[i] : ep.planner, stroke: strokes[i % 2], width: 1.5, spanGaps: false,
        }))),
      };
      const u = new uPlot(opts, [xs].concat(EPISODES.map(pick)), box);
      const cursor = document.createElement("div");
      cursor.className = "chart-cursor";
      u.over.append(cursor);
      u.over.addEventListener("click", () => {
        const f = Math.round(u.posToVal(u.cursor.left, "x"));
        if (Number.isFinite(f)) setFrame(f);
      });
      charts.push({ u, cursor });
    }
  }
  function moveChartCursors() {
    for (const { u, cursor } of charts) cursor.style.left = u.valToPos(frame, "x") + "px";
  }

  // ---- hover ------------------------------------------------------------
  const tooltip = document.getElementById("tooltip");
  function onHover(view, ev) {
    const rect = view.canvas.getBoundingClientRect();
    const mx = ev.clientX - rect.left, my = ev.clientY - rect.top;
    const ep = view.ep;
    const fi = Math.min(frame, ep.frames.length - 1);
    let best = null, bestD = Infinity;
    for (const o of obstaclesAt(ep, fi)) {
      const [px, py] = view.toPx(o.x, o.y);
      const d = Math.hypot(px - mx, py - my);
      if (d <= o.r * view.scale + 4 && d < bestD) { best = o; bestD = d; }
    }
    const before = hover;
    hover = best ? { view, id: best.id } : null;
    if (best) {
      tooltip.hidden = false;
      tooltip.textContent = "obstacle " + best.id + " (" + best.kind + ")\np (" + num(best.x) + ", " + num(best.y) +
        ") m\nv (" + num(best.vx) + ", " + num(best.vy) + ") m/s\nr " + num(best.r) + " m, v_max " + num(best.vmax) + " m/s";
      tooltip.style.left = ev.clientX + 14 + "px";
      tooltip.style.top = ev.clientY + 10 + "px";
    } else {
      tooltip.hidden = true;
    }
    if ((before && before.id) !== (hover && hover.id)) drawAll();
  }

  // ---- state ------------------------------------------------------------
  const views = EPISODES.map(makeView);
  const slider = document.getElementById("slider");
  const label = document.getElementById("step-label");
  const playButton = document.getElementById("play");
  const speedSelect = document.getElementById("speed");

  function drawAll() {
    for (const v of views) draw(v, frame);
  }
  function setFrame(f) {
    frame = Math.max(0, Math.min(frameCount - 1, Math.round(f)));
    slider.value = String(frame);
    const dt = EPISODES[0].world.dt;
    label.textContent = "frame " + frame + " / " + (frameCount - 1) + "  t = " + (frame * dt).toFixed(2) + " s";
    drawAll();
    document.getElementById("panel").innerHTML =
      EPISODES.map((ep, i) => '<div class="panel-column">' + panelHtml(ep, frame, i) + "</div>").join("");
    moveChartCursors();
    document.body.dataset.frame = String(frame);
  }
  function setPlaying(on) {
    playing = on && frameCount > 1;
    if (playing && frame >= frameCount - 1) setFrame(0);
    playButton.textContent = playing ? "pause" : "play";
    document.body.dataset.playing = String(playing);
    if (playing) {
      last = performance.now();
      carry = 0;
      requestAnimationFrame(tick);
    }
  }
  let last = 0, carry = 0;
  function tick(now) {
    if (!playing) return;
    // Real time times the speed: 1 / dt frames per second at speed 1.
    carry += ((now - last) / 1000) * SPEEDS[speedIndex] / EPISODES[0].world.dt;
    last = now;
    if (carry >= 1) {
      const advance = Math.floor(carry);
      carry -= advance;
      setFrame(frame + advance);
      if (frame >= frameCount - 1) { setPlaying(false); return; }
    }
    requestAnimationFrame(tick);
  }
  function setSpeed(i) {
    speedIndex = Math.max(0, Math.min(SPEEDS.length - 1, i));
    speedSelect.value = String(speedIndex);
  }

  function buildControls() {
    SPEEDS.forEach((s, i) => {
      const o = document.createElement("option");
      o.value = String(i);
      o.textContent = s + "x";
      speedSelect.append(o);
    });
    setSpeed(speedIndex);
    speedSelect.addEventListener("change", () => setSpeed(Number(speedSelect.value)));
    slider.max = String(frameCount - 1);
    slider.addEventListener("input", () => setFrame(Number(slider.value)));
    playButton.addEventListener("click", () => setPlaying(!playing));
    document.getElementById("prev").addEventListener("click", () => setFrame(frame - 1));
    document.getElementById("next").addEventListener("click", () => setFrame(frame + 1));
    const box = document.getElementById("toggles");
    for (const [key, text] of TOGGLES) {
      const l = document.createElement("label");
      const c = document.createElement("input");
      c.type = "checkbox";
      c.id = "toggle-" + key;
      c.checked = show[key];
      c.addEventListener("change", () => { show[key] = c.checked; drawAll(); });
      l.append(c, " " + text);
      box.append(l);
    }
    document.addEventListener("keydown", (ev) => {
      if (ev.target && ev.target.tagName === "SELECT") return;
      const jump = ev.shiftKey ? 10 : 1;
      if (ev.key === " ") setPlaying(!playing);
      else if (ev.key === "ArrowRight") setFrame(frame + jump);
      else if (ev.key === "ArrowLeft") setFrame(frame - jump);
      else if (ev.key === "Home") setFrame(0);
      else if (ev.key === "End") setFrame(frameCount - 1);
      else if (ev.key === "+" || ev.key === "=") setSpeed(speedIndex + 1);
      else if (ev.key === "-") setSpeed(speedIndex - 1);
      else return;
      ev.preventDefault();
    });
  }

  const ep0 = EPISODES[0];
  document.getElementById("title").textContent = ({ compare: "compare: ", preview: "preview: " }[DATA.kind] || "replay: ") +
    (ep0.scenario_name || ep0.scenario_file) + ", seed " + ep0.seed;
  document.getElementById("subtitle").textContent = PREVIEW
    ? "the obstacles' scripted motion for " + (frameCount - 1) + " steps, the robot standing at its start (contacts with it are marked)"
    : EPISODES.map((ep, i) =>
    (EPISODES.length > 1 ? "ABCD"[i] + ": " : "") + ep.planner + " " + ep.summary.outcome + " in " + ep.summary.steps +
    " steps, return " + num(ep.summary.discounted_return, 3) + ", hash " + ep.summary.hash).join("  |  ") +
    (DATA.kind === "compare" ? (DATA.first_difference === null ? "  |  identical episodes"
                                  : "  |  first difference at frame " + DATA.first_difference) : "");
  document.title = document.getElementById("title").textContent + " - vomcts";
  buildControls();
  buildMarkers();
  buildCharts();
  setFrame(0);
  const firstFrameMs = performance.now();

  /// For tests and measurements (tests/viewer): read-only views of the state.
  window.vomctsViewer = {
    frameCount,
    firstFrameMs,
    firstDifference: DATA.first_difference,
    frame: () => frame,
    playing: () => playing,
    setFrame,
    /// CSS-pixel position of world point (x, y) on view i.
    toPx: (i, x, y) => views[i].toPx(x, y),
    /// [r, g, b, a] of view i's canvas at world point (x, y).
    pixel(i, x, y) {
      const v = views[i];
      const [px, py] = v.toPx(x, y);
      return Array.from(v.ctx.getImageData(Math.floor(px * v.dpr), Math.floor(py * v.dpr), 1, 1).data);
    },
    /// Draws `n` frames in turn (as scrubbing does); frames per second.
    scrub(n) {
      const t0 = performance.now();
      for (let i = 0; i < n; ++i) setFrame(i % frameCount);
      return n / ((performance.now() - t0) / 1000);
    },
  };
})();
