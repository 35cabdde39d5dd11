// rigorpush viewer: the run from rp_view's WebSocket, drawn in SVG.
// Messages: {type:"scene", live, scene} (again when the plan arrives),
// {type:"frames", first, frames:[...]}, {type:"end"} (a recording's last).
// A frame: {step, t (ms), object:[x,y,theta], robots:[[id,x,y,behavior,lost]],
// targets:[[type,x,y]], deviation (px), progress (0..1), task, tasks, phase}.
"use strict";

const NS = "http://www.w3.org/2000/svg";
const PHASES = ["waiting for robots", "planning", "running", "completed", "failed"];
const PUSH_BOUND = 0.02;
const MAX_PLOT_POINTS = 1200;

const view = {
  scene: null,
  live: false,
  frames: [],
  index: -1, // the frame shown
  playing: true,
  follow: true, // live: stay on the newest frame
  speed: 1,
  playhead: 0, // ms of recorded time
  ended: false,
  robots: new Map(), // id -> circle
  layers: {},
};
window.rpView = view; // for a person at the console

function el(tag, attrs, parent) {
  const e = document.createElementNS(NS, tag);
  for (const [k, v] of Object.entries(attrs || {})) e.setAttribute(k, v);
  if (parent) parent.appendChild(e);
  return e;
}

const pts = (list) => list.map((p) => `${p[0]},${p[1]}`).join(" ");

function buildScene(s) {
  const svg = document.getElementById("scene");
  svg.replaceChildren();
  const pad = Math.max(s.width, s.height) * 0.02;
  svg.setAttribute("viewBox", `${-pad} ${-pad} ${s.width + 2 * pad} ${s.height + 2 * pad}`);
  // The workspace's y axis points up.
  const world = el("g", { transform: `translate(0 ${s.height}) scale(1 -1)` }, svg);
  el("rect", { class: "workspace", x: 0, y: 0, width: s.width, height: s.height, "stroke-width": pad * 0.1 }, world);
  for (const o of s.obstacles) el("polygon", { class: "obstacle", points: pts(o), "stroke-width": pad * 0.05 }, world);
  const w = Math.max(s.width, s.height) / 500;
  if (s.plan.length > 1) el("polyline", { class: "plan", points: pts(s.plan), "stroke-width": 1.5 * w }, world);
  for (const p of [s.start, s.goal]) el("circle", { class: "marker", cx: p[0], cy: p[1], r: 4 * w, "stroke-width": w }, world);
  view.layers.trail = el("polyline", { class: "trail", points: "", "stroke-width": w }, world);
  view.layers.object = el("g", {}, world);
  el("polygon", { class: "buffered", points: pts(s.buffered), "stroke-width": w }, view.layers.object);
  el("polygon", { class: "object", points: pts(s.object), "stroke-width": w }, view.layers.object);
  view.layers.targets = el("g", {}, world);
  view.layers.robots = el("g", {}, world);
  view.robots.clear();
  view.strokeWidth = w;
  document.getElementById("name").textContent = s.name;
  const legend = document.getElementById("legend");
  legend.replaceChildren();
  s.behaviors.forEach((b) => {
    const li = document.createElement("li");
    li.innerHTML = `<span style="background:${b.color}"></span>${b.name}`;
    legend.appendChild(li);
  });
}

function drawRobots(frame) {
  const s = view.scene;
  const seen = new Set();
  for (const [id, x, y, behavior, lost] of frame.robots) {
    seen.add(id);
    let c = view.robots.get(id);
    if (!c) {
      c = el("circle", { r: s.robot_diameter / 2, "data-id": id }, view.layers.robots);
      view.robots.set(id, c);
    }
    c.setAttribute("cx", x);
    c.setAttribute("cy", y);
    const b = s.behaviors[behavior] || { name: "?", color: "#000" };
    c.setAttribute("fill", b.color);
    c.setAttribute("class", lost ? "robot lost" : "robot");
    c.setAttribute("data-behavior", b.name);
  }
  for (const [id, c] of view.robots) {
    if (!seen.has(id)) {
      c.remove();
      view.robots.delete(id);
    }
  }
}

function drawTargets(frame) {
  const g = view.layers.targets;
  g.replaceChildren();
  const r = view.scene.robot_diameter * 0.35;
  for (const [, x, y] of frame.targets) {
    el("path", { class: "target", d: `M${x - r},${y - r}L${x + r},${y + r}M${x - r},${y + r}L${x + r},${y - r}`, "stroke-width": view.strokeWidth }, g);
  }
}

// Every k-th point up to the frame shown: the trail and the plot stay light.
function sampled(upto, f) {
  const k = Math.max(1, Math.ceil((upto + 1) / MAX_PLOT_POINTS));
  const out = [];
  for (let i = 0; i <= upto; i += k) out.push(f(view.frames[i]));
  if (upto >= 0 && upto % k !== 0) out.push(f(view.frames[upto]));
  return out;
}

function drawDeviation(upto) {
  const svg = document.getElementById("deviation");
  svg.replaceChildren();
  const d = view.scene.object_diameter;
  const last = view.frames.length ? view.frames[view.frames.length - 1].step : 1;
  const series = sampled(upto, (f) => [f.step, f.deviation / d]);
  const top = Math.max(PUSH_BOUND * 1.25, ...series.map((p) => p[1]));
  const X = (s) => 30 + (360 * s) / Math.max(1, last);
  const Y = (v) => 150 - (140 * v) / top;
  el("path", { class: "axis", d: `M30,10L30,150L390,150` }, svg);
  el("line", { class: "bound", x1: 30, x2: 390, y1: Y(PUSH_BOUND), y2: Y(PUSH_BOUND) }, svg);
  const label = el("text", { class: "label", x: 2, y: 14 }, svg);
  label.textContent = `${(100 * top).toFixed(1)}%`;
  el("polyline", { class: "devline", points: series.map(([s, v]) => `${X(s)},${Y(v)}`).join(" ") }, svg);
}

function show(i) {
  if (!view.scene || i < 0 || i >= view.frames.length) return;
  view.index = i;
  const f = view.frames[i];
  const [x, y, th] = f.object;
  view.layers.object.setAttribute("transform", `translate(${x} ${y}) rotate(${(th * 180) / Math.PI})`);
  drawRobots(f);
  drawTargets(f);
  document.getElementById("step").textContent = f.step;
  document.getElementById("task").textContent = `task ${f.task}/${f.tasks}`;
  document.getElementById("progress").textContent = `${Math.round(100 * f.progress)}%`;
  document.getElementById("dev-now").textContent = `${((100 * f.deviation) / view.scene.object_diameter).toFixed(2)}%`;
  document.getElementById("status").textContent = PHASES[f.phase] || "";
  const seek = document.getElementById("seek");
  seek.value = i;
  document.body.dataset.frames = view.frames.length;
  document.body.dataset.shown = i;
}

// C's trail and the deviation plot: a few times a second while playing
// (their points cost far more than the robots), at once otherwise.
let historyAt = -1e9;
let historyShown = -1;
function drawHistory(now, force) {
  if (view.index < 0 || view.index === historyShown) return;
  if (!force && now - historyAt < 250) return;
  historyAt = now;
  historyShown = view.index;
  view.layers.trail.setAttribute("points", pts(sampled(view.index, (g) => g.object)));
  drawDeviation(view.index);
}

function setPlaying(on) {
  view.playing = on;
  document.getElementById("play").textContent = on ? "pause" : "play";
}

// At most 30 redraws a second: a page costs the machine the run steps on
// less (a browser at 60 fps took a core's share on a 2-core machine).
let lastTick = null;
function tick(now) {
  if (lastTick !== null && now - lastTick < 30) {
    requestAnimationFrame(tick);
    return;
  }
  const dt = lastTick === null ? 0 : now - lastTick;
  lastTick = now;
  const n = view.frames.length;
  if (view.playing && n > 0) {
    if (view.live && view.follow) {
      if (view.index !== n - 1) show(n - 1);
    } else {
      view.playhead += dt * view.speed;
      let i = Math.max(view.index, 0);
      while (i + 1 < n && view.frames[i + 1].t <= view.playhead) i++;
      if (i !== view.index) show(i);
      if (i === n - 1) {
        if (view.live) view.follow = true;
        else if (view.ended) setPlaying(false);
      }
    }
  }
  drawHistory(now, !view.playing);
  requestAnimationFrame(tick);
}

function seekTo(i) {
  const n = view.frames.length;
  if (n === 0) return;
  i = Math.max(0, Math.min(n - 1, i));
  view.playhead = view.frames[i].t;
  view.follow = view.live && i === n - 1;
  show(i);
}

function onMessage(m) {
  if (m.type === "scene") {
    view.scene = m.scene;
    view.live = m.live;
    const mode = document.getElementById("mode");
    mode.textContent = m.live ? "live" : "recording";
    mode.className = "badge " + (m.live ? "live" : "replay");
    buildScene(m.scene);
    historyShown = -1;
    if (view.index >= 0) show(view.index);
  } else if (m.type === "frames") {
    for (const f of m.frames) view.frames.push(f);
    document.getElementById("seek").max = Math.max(0, view.frames.length - 1);
    if (view.index < 0) seekTo(0);
  } else if (m.type === "end") {
    view.ended = true;
  }
}

function connect() {
  const ws = new WebSocket(`ws://${location.host}/ws`);
  ws.onmessage = (e) => onMessage(JSON.parse(e.data));
  ws.onclose = () => {
    document.getElementById("mode").textContent = view.live ? "live (disconnected)" : document.getElementById("mode").textContent;
  };
}

document.getElementById("play").addEventListener("click", () => {
  if (!view.playing && !view.live && view.index === view.frames.length - 1) seekTo(0);
  setPlaying(!view.playing);
});
document.getElementById("seek").addEventListener("input", (e) => seekTo(Number(e.target.value)));
document.getElementById("speed").addEventListener("change", (e) => (view.speed = Number(e.target.value)));
document.addEventListener("keydown", (e) => {
  if (e.key === " ") {
    e.preventDefault();
    document.getElementById("play").click();
  } else if (e.key === "ArrowRight" || e.key === "ArrowLeft") {
    setPlaying(false);
    seekTo(view.index + (e.key === "ArrowRight" ? 1 : -1));
  }
});

connect();
requestAnimationFrame(tick);
