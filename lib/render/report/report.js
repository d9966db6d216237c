// report.js: the interactive mission report of gs-render --html (docs/render.md, "report.html").
// Draws the gs-report/1 document embedded in the page (schemas/report.schema.json) on a canvas:
// the map, the polygon, and at the time the slider picks the sweep lines, the UAVs, their sensor
// discs, the cells they see and the contamination. Plain JavaScript, no library, no network: the
// page must work from a file, offline, years from now.
(function () {
  "use strict";

  const report = (window.gsReport = { ready: false, drawn: null, errors: [] });
  // Errors show on the page (a reader should not need the console) and are kept for the tests.
  function fault(message) {
    report.errors.push(message);
    const p = document.getElementById("subtitle");
    if (p) p.textContent = "Error in the report: " + message;
  }
  window.addEventListener("error", (e) => fault(String(e.message)));
  // Drawing is asynchronous (images decode in the background): its errors arrive as rejections.
  window.addEventListener("unhandledrejection", (e) => fault(String(e.reason && e.reason.message ? e.reason.message : e.reason)));

  const doc = JSON.parse(document.getElementById("gs-report-data").textContent);
  if (doc.schema !== "gs-report/1") throw new Error("unknown report data " + doc.schema);
  const map = doc.map, frames = doc.frames, steps = doc.steps || null;
  const sensorRange = doc.parameters.sensor_range;

  // Map colours of lib/render/style.h, so the page reads like the pictures.
  const C = {
    clear: [70, 190, 110], contaminated: [220, 60, 60], seen: [40, 110, 220],
    outer: "rgb(30,96,220)", hole: "rgb(128,60,200)", simple: "rgb(20,20,30)",
    bridge: "rgb(255,140,0)", line: "rgb(20,20,20)", casing: "rgba(255,255,255,0.9)",
  };
  // Cell classes of a frame image, by grey level (lib/render/report.cpp).
  const LEVELS = [0, 85, 170, 255];
  const OUTSIDE = 0, CLEAR = 1, CONTAMINATED = 2, SEEN = 3;

  const canvas = document.getElementById("map");
  const ctx = canvas.getContext("2d");
  const slider = document.getElementById("time");
  const layers = { contamination: true, polygon: true, lines: true, footprints: true, trails: true };

  // Whole pixels per cell when the map is small (crisp cells), else the fraction that fits.
  const fit = Math.min(920 / map.cols, 720 / map.rows);
  const scale = fit >= 1 ? Math.floor(fit) : fit;
  canvas.width = Math.max(1, Math.round(map.cols * scale));
  canvas.height = Math.max(1, Math.round(map.rows * scale));
  const sx = canvas.width / map.cols, sy = canvas.height / map.rows;
  // World metres (x east, y north) to canvas pixels; map.origin is the raster's top-left corner.
  function px(p) {
    return [((p[0] - map.origin[0]) / map.resolution) * sx, ((map.origin[1] - p[1]) / map.resolution) * sy];
  }

  function formatTime(s) {
    if (!isFinite(s)) return "?";
    if (s < 100) return s.toFixed(1) + " s";
    const whole = Math.floor(s);
    const pad = (n) => String(n).padStart(2, "0");
    if (s < 3600) return Math.floor(whole / 60) + " min " + pad(whole % 60) + " s";
    return Math.floor(whole / 3600) + " h " + pad(Math.floor((whole % 3600) / 60)) + " min";
  }
  function fixed(v, digits) {
    return v === null || v === undefined ? "—" : Number(v).toFixed(digits);
  }
  function element(tag, attrs, text) {
    const e = document.createElement(tag);
    for (const k in attrs || {}) e.setAttribute(k, attrs[k]);
    if (text !== undefined) e.textContent = text;
    return e;
  }

  function decode(base64) {
    return new Promise(function (resolve, reject) {
      const img = new Image();
      img.onload = function () { resolve(img); };
      img.onerror = function () { reject(new Error("cannot decode an image embedded in the report")); };
      img.src = "data:image/png;base64," + base64;
    });
  }

  // A frame's cells as a coloured, translucent image of map.cols × map.rows pixels. Decoded on
  // demand and a few kept: all frames of a large map would not fit in memory as RGBA.
  const overlays = new Map();
  const KEEP = 16;
  async function overlay(i) {
    if (overlays.has(i)) return overlays.get(i);
    const img = await decode(frames[i].cells);
    const off = document.createElement("canvas");
    off.width = map.cols;
    off.height = map.rows;
    const octx = off.getContext("2d");
    octx.drawImage(img, 0, 0);
    const pixels = octx.getImageData(0, 0, map.cols, map.rows);
    const d = pixels.data;
    for (let k = 0; k < d.length; k += 4) {
      let cls = 0;
      for (let l = 1; l < LEVELS.length; ++l) if (Math.abs(d[k] - LEVELS[l]) < Math.abs(d[k] - LEVELS[cls])) cls = l;
      const rgb = cls === CONTAMINATED ? C.contaminated : cls === SEEN ? C.seen : C.clear;
      d[k] = rgb[0];
      d[k + 1] = rgb[1];
      d[k + 2] = rgb[2];
      d[k + 3] = cls === OUTSIDE ? 0 : cls === SEEN ? 110 : 100;
    }
    octx.putImageData(pixels, 0, 0);
    overlays.set(i, off);
    if (overlays.size > KEEP) overlays.delete(overlays.keys().next().value);
    return off;
  }

  function path(points, close) {
    ctx.beginPath();
    points.forEach(function (p, k) {
      const q = px(p);
      if (k === 0) ctx.moveTo(q[0], q[1]);
      else ctx.lineTo(q[0], q[1]);
    });
    if (close) ctx.closePath();
  }
  function stroke(points, close, colour, width, dash) {
    if (!points.length) return;
    path(points, close);
    ctx.setLineDash(dash || []);
    ctx.strokeStyle = colour;
    ctx.lineWidth = width;
    ctx.stroke();
    ctx.setLineDash([]);
  }
  function onDuty(step) {
    return steps && step >= 0 ? new Set(steps[step].on_duty) : null;
  }

  let base = null;
  function draw(i, cells) {
    const f = frames[i];
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.imageSmoothingEnabled = false;
    ctx.globalAlpha = 1;
    ctx.fillStyle = "#fff";
    ctx.fillRect(0, 0, canvas.width, canvas.height);
    // The map faded toward white, as in the pictures, so the overlays read over it.
    ctx.globalAlpha = 0.55;
    ctx.drawImage(base, 0, 0, canvas.width, canvas.height);
    ctx.globalAlpha = 1;
    if (layers.contamination) ctx.drawImage(cells, 0, 0, canvas.width, canvas.height);
    if (layers.polygon) {
      if (doc.polygon) {
        stroke(doc.polygon.outer, true, C.outer, 1.5);
        doc.polygon.holes.forEach((h) => stroke(h, true, C.hole, 1.5));
      }
      if (doc.simple) {
        stroke(doc.simple.outer, true, C.simple, 1, [4, 3]);
        doc.simple.holes.forEach((h) => stroke(h, true, C.simple, 1, [4, 3]));
        doc.simple.bridges.forEach((b) => stroke(b, false, C.bridge, 2.5));
      }
    }
    const step = f.step;
    const lines = steps && step >= 0 && steps[step].lines ? steps[step].lines : [];
    if (layers.lines)
      lines.forEach(function (l) {
        stroke(l, false, C.casing, 6);
        stroke(l, false, C.line, 3);
      });
    const duty = onDuty(step);
    const radius = Math.max(3, Math.min(7, canvas.width / 110));
    const drawn = [];
    doc.uavs.forEach(function (u, j) {
      if (layers.trails) {
        const trail = [];
        for (let k = 0; k <= i; ++k) trail.push(frames[k].positions[j]);
        ctx.globalAlpha = 0.75;
        stroke(trail, false, u.colour, 1.5);
        ctx.globalAlpha = 1;
      }
    });
    doc.uavs.forEach(function (u, j) {
      const q = px(f.positions[j]);
      if (layers.footprints) {
        ctx.beginPath();
        ctx.arc(q[0], q[1], (sensorRange / map.resolution) * sx, 0, 2 * Math.PI);
        ctx.globalAlpha = 0.12;
        ctx.fillStyle = u.colour;
        ctx.fill();
        ctx.globalAlpha = 1;
        ctx.strokeStyle = u.colour;
        ctx.lineWidth = 1.5;
        ctx.stroke();
      }
    });
    // UAVs last, on top: a disc in the UAV's colour; those holding a pose of the current line with
    // a black rim, the others (parked, flying ahead) with a white one.
    doc.uavs.forEach(function (u, j) {
      const q = px(f.positions[j]);
      const holding = duty ? duty.has(u.uav) : true;
      ctx.beginPath();
      ctx.arc(q[0], q[1], radius, 0, 2 * Math.PI);
      ctx.fillStyle = u.colour;
      ctx.fill();
      ctx.lineWidth = 2;
      ctx.strokeStyle = holding ? "#111" : "#fff";
      ctx.stroke();
      drawn.push({ uav: u.uav, x: f.positions[j][0], y: f.positions[j][1], px: q[0], py: q[1], on_duty: holding });
    });
    report.drawn = { frame: i, t: f.t, step: step, lines: layers.lines ? lines.length : 0, uavs: drawn };
    describe(i, drawn);
  }

  function describe(i, drawn) {
    const f = frames[i];
    document.getElementById("clock").textContent = "t = " + formatTime(f.t - frames[0].t);
    const now = document.getElementById("now");
    now.replaceChildren();
    const rows = [
      ["time", formatTime(f.t - frames[0].t) + " (frame " + (i + 1) + " of " + frames.length + ")"],
      ["free space clear", (100 * f.cleared).toFixed(1) + " %"],
      ["UAVs drawn", String(drawn.length)],
    ];
    if (steps) {
      rows.push(["step", f.step < 0 ? "before the first" : f.step + " (0–" + (steps.length - 1) + ")"]);
      rows.push(["on the lines", drawn.filter((d) => d.on_duty).length + " of " + drawn.length + " UAVs"]);
      if (f.step >= 0 && steps[f.step].lines) rows.push(["sweep lines", String(steps[f.step].lines.length)]);
    }
    rows.forEach(function (r) {
      now.appendChild(element("dt", {}, r[0]));
      now.appendChild(element("dd", {}, r[1]));
    });
  }

  let want = 0, token = 0;
  async function show(i) {
    want = Math.max(0, Math.min(frames.length - 1, i | 0));
    const mine = ++token;
    const cells = await overlay(want);
    if (mine === token) draw(want, cells);  // a later move of the slider supersedes this one
  }
  report.show = show;

  function legend() {
    const ul = document.getElementById("legend");
    function item(kind, colour, text) {
      const li = element("li");
      const sw = element("span", { class: "swatch " + kind });
      if (kind === "line" || kind === "ring") sw.style.borderColor = colour;
      else sw.style.background = colour;
      li.appendChild(sw);
      li.appendChild(element("span", {}, text));
      ul.appendChild(li);
    }
    const rgb = (c) => "rgb(" + c.join(",") + ")";
    item("box", rgb(C.contaminated), "contaminated");
    item("box", rgb(C.clear), "clear");
    item("box", rgb(C.seen), "seen now by a UAV");
    if (doc.polygon) item("line", C.outer, "polygon (holes violet)");
    if (doc.simple) item("line", C.bridge, "bridges");
    if (steps && steps.some((s) => s.lines)) item("line", C.line, "sweep lines of the step in place");
    item("ring", "#888", "sensor range " + sensorRange + " m");
    doc.uavs.forEach((u) => item("disc", u.colour, "UAV " + u.uav));
    if (steps) item("disc", "#fff", "white rim: not holding a pose of the lines");
  }

  function layerSwitches() {
    const names = { contamination: "contamination", polygon: "polygon", lines: "sweep lines", footprints: "sensor discs", trails: "paths so far" };
    const div = document.getElementById("layers");
    Object.keys(names).forEach(function (k) {
      const label = element("label");
      const box = element("input", { type: "checkbox" });
      box.checked = layers[k];
      box.addEventListener("change", function () {
        layers[k] = box.checked;
        show(want);
      });
      label.appendChild(box);
      label.appendChild(document.createTextNode(" " + names[k]));
      div.appendChild(label);
    });
  }

  // The paper's Table I: per UAV the distance flown, the time spent waiting and the average speed.
  function tableI() {
    const div = document.getElementById("table");
    const t = doc.table;
    if (!t) {
      div.appendChild(element("p", {}, "gs-render was given no flight.json (gs-fly): no flight statistics."));
      return;
    }
    const table = element("table");
    const head = element("tr");
    ["UAV", "total distance (m)", "total waiting (s)", "average velocity (m/s)"].forEach((h) => head.appendChild(element("th", {}, h)));
    table.appendChild(element("thead")).appendChild(head);
    const body = table.appendChild(element("tbody"));
    let distance = 0, waiting = 0;
    t.uavs.forEach(function (u) {
      const tr = element("tr");
      [String(u.uav), fixed(u.total_distance, 1), fixed(u.total_waiting, 1), fixed(u.average_velocity, 2)].forEach((v) => tr.appendChild(element("td", {}, v)));
      body.appendChild(tr);
      distance += u.total_distance;
      waiting += u.total_waiting;
    });
    const foot = table.appendChild(element("tfoot"));
    const sum = element("tr");
    ["all " + t.team_size, fixed(distance, 1), fixed(waiting, 1), ""].forEach((v) => sum.appendChild(element("td", {}, v)));
    foot.appendChild(sum);
    div.appendChild(table);
    div.appendChild(element("p", {},
      "Mission time " + formatTime(t.mission_time) + " (" + fixed(t.mission_time, 2) + " s), team of " + t.team_size +
      "; lowest clearance above the terrain " + fixed(t.min_terrain_clearance, 2) + " m, closest two UAVs " +
      fixed(t.min_separation, 2) + " m, farthest from the reference path " + fixed(t.max_reference_deviation, 3) +
      " m; fastest " + fixed(t.max_flown_speed, 3) + " m/s, hardest acceleration " + fixed(t.max_flown_acceleration, 2) + " m/s²."));
  }

  let timer = null;
  function play(on) {
    const button = document.getElementById("play");
    if (timer) clearInterval(timer);
    timer = null;
    button.textContent = on ? "Pause" : "Play";
    if (!on) return;
    if (want >= frames.length - 1) slider.value = 0;
    // About 10 frames a second: the whole mission in at most half a minute.
    timer = setInterval(function () {
      const next = Number(slider.value) + 1;
      if (next >= frames.length) return play(false);
      slider.value = next;
      show(next);
    }, 100);
  }

  async function start() {
    document.getElementById("title").textContent = "Mission report: " + doc.title;
    const dt = frames.length > 1 ? (frames[frames.length - 1].t - frames[0].t) / (frames.length - 1) : 0;
    document.getElementById("subtitle").textContent =
      "UAVs from the " + doc.motion + "; " + frames.length + " frames, one every " + formatTime(dt) +
      "; sensor range " + sensorRange + " m, flight height " + doc.parameters.flight_height + " m; map " +
      map.cols + " × " + map.rows + " cells of " + map.resolution + " m.";
    document.getElementById("inputs").textContent = doc.inputs.map((r) => r.name).join(", ");
    legend();
    layerSwitches();
    tableI();
    slider.max = String(frames.length - 1);
    slider.addEventListener("input", function () { show(Number(slider.value)); });
    document.getElementById("play").addEventListener("click", function () { play(!timer); });
    document.addEventListener("keydown", function (e) {
      if (e.key === " " && e.target !== slider && e.target.tagName !== "BUTTON") {
        e.preventDefault();
        play(!timer);
      }
    });
    base = await decode(map.image);
    // report.html#frame=N opens at frame N (from 0): a link to one moment of the mission.
    const asked = /^#frame=(\d+)$/.exec(window.location.hash);
    const first = asked ? Math.min(frames.length - 1, Number(asked[1])) : 0;
    slider.value = String(first);
    await show(first);
    report.ready = true;
  }
  start();  // a failure reaches the unhandledrejection handler above
})();
