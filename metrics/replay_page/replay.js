// The replay page of one rtplan trial (docs/replay.md). The data (format rtplan-replay/1) is
// the JSON in #replay-data: one frame per tick, the tree as changes. The page rebuilds the
// state of any tick from the nearest checkpoint it made at load time (every CHECKPOINT ticks).
(function () {
  "use strict";
  const CHECKPOINT = 50;
  const data = JSON.parse(document.getElementById("replay-data").textContent);
  if (data.format !== "rtplan-replay/1") {
    throw new Error("unknown replay format " + data.format);
  }
  const S = data.scale;
  const RS = data.robot_scale;
  const F = data.frames;
  const N = F.status.length;
  const scene = data.scene;
  const record = data.record;
  const dt = data.dt;
  // The obstacles simulated: Experiments 1 and 2 simulate none, whatever the scene declares.
  const simulated = N > 0 ? F.obstacles[0].length / 2 : 0;

  // ---- The tree: node positions are fixed when added; parents, flags and presence change.
  let total = 0;
  for (const ev of F.tree) {
    if (ev.a) { total += ev.a.length / 4; }
  }
  const nodeX = new Float64Array(total);
  const nodeY = new Float64Array(total);
  {
    let id = 0;
    for (const ev of F.tree) {
      if (!ev.a) { continue; }
      for (let i = 0; i < ev.a.length; i += 4) {
        nodeX[id] = ev.a[i] / S;
        nodeY[id] = ev.a[i + 1] / S;
        ++id;
      }
    }
  }
  const state = {
    applied: 0,  // frames applied: the state is that after tick `applied`
    count: 0,    // nodes added so far
    parent: new Int32Array(total).fill(-1),
    blocked: new Uint8Array(total),
    present: new Uint8Array(total),
    path: [],    // the plan's waypoints, metres, flat x, y
  };

  function applyFrame(t) {
    const ev = F.tree[t];
    if (ev.a) {
      for (let i = 0; i < ev.a.length; i += 4) {
        const id = state.count++;
        state.parent[id] = ev.a[i + 2];
        state.blocked[id] = ev.a[i + 3];
        state.present[id] = 1;
      }
    }
    if (ev.p) {
      for (let i = 0; i < ev.p.length; i += 2) { state.parent[ev.p[i]] = ev.p[i + 1]; }
    }
    // b and r are gap-coded: the first id, then differences to the id before.
    if (ev.b) {
      let id = 0;
      for (const gap of ev.b) { id += gap; state.blocked[id] ^= 1; }
    }
    if (ev.r) {
      let id = 0;
      for (const gap of ev.r) { id += gap; state.present[id] = 0; }
    }
    const p = F.path[t];
    if (typeof p === "number") {
      if (p > 0) { state.path = state.path.slice(2 * p); }
    } else {
      state.path = p.map((v) => v / S);
    }
    state.applied = t + 1;
  }

  function snapshot() {
    return {
      applied: state.applied, count: state.count, parent: state.parent.slice(),
      blocked: state.blocked.slice(), present: state.present.slice(), path: state.path,
    };
  }
  function restore(c) {
    state.applied = c.applied;
    state.count = c.count;
    state.parent.set(c.parent);
    state.blocked.set(c.blocked);
    state.present.set(c.present);
    state.path = c.path;
  }
  const checkpoints = [snapshot()];
  for (let t = 0; t < N; ++t) {
    applyFrame(t);
    if (state.applied % CHECKPOINT === 0) { checkpoints.push(snapshot()); }
  }

  /// Makes the state that after tick k (1..N).
  function seek(k) {
    k = Math.max(1, Math.min(N, k));
    if (k < state.applied || k - state.applied > CHECKPOINT) {
      restore(checkpoints[Math.floor(k / CHECKPOINT)]);
    }
    while (state.applied < k) { applyFrame(state.applied); }
  }

  // ---- Per-tick values.
  const robotAt = (k) => [F.robot[2 * (k - 1)] / RS, F.robot[2 * (k - 1) + 1] / RS];
  const obstacleAt = (k, i) => [F.obstacles[k - 1][2 * i] / S, F.obstacles[k - 1][2 * i + 1] / S];
  function goalAt(k) {
    const legs = record.legs || [];
    let goal = scene.goals[0];
    for (let i = 0; i < legs.length; ++i) {
      if (legs[i].start_s <= (k - 1) * dt + 1e-9 && i < scene.goals.length) { goal = scene.goals[i]; }
    }
    return [goal[0] / S, goal[1] / S];
  }

  // ---- Layers.
  const layers = [
    { key: "world", label: "static world", colour: "#444", on: true },
    { key: "tree", label: "tree", colour: "#7fbf7f", on: true },
    { key: "blocked", label: "blocked nodes", colour: "#d03030", on: true },
    { key: "path", label: "path (global solid, local dashed)", colour: "#2060d0", on: true },
    { key: "trace", label: "robot trace", colour: "#b03060", on: true },
    { key: "obstacles", label: "dynamic obstacles", colour: "#f0a030", on: true },
    { key: "sensing", label: "sensing range", colour: "#888", on: true },
    { key: "blocking", label: "blocking discs (r_b)", colour: "#f4b4b4", on: true },
    { key: "goal", label: "start and goal", colour: "#a22", on: true },
  ];
  const shown = {};
  const layerBox = document.getElementById("layers");
  layers.forEach((layer, i) => {
    shown[layer.key] = layer.on;
    const label = document.createElement("label");
    const box = document.createElement("input");
    box.type = "checkbox";
    box.checked = layer.on;
    box.id = "layer-" + layer.key;
    box.addEventListener("change", () => { shown[layer.key] = box.checked; draw(); });
    const swatch = document.createElement("span");
    swatch.className = "swatch";
    swatch.style.background = layer.colour;
    label.append(box, swatch, document.createTextNode((i + 1) + " " + layer.label));
    layerBox.append(label);
  });
  function toggleLayer(i) {
    const box = document.getElementById("layer-" + layers[i].key);
    box.checked = !box.checked;
    shown[layers[i].key] = box.checked;
    draw();
  }

  // ---- View: world metres to canvas pixels, x right, y up.
  const canvas = document.getElementById("canvas");
  const ctx = canvas.getContext("2d");
  const viewBox = document.getElementById("view");
  const view = { zoom: 1, ox: 0, oy: 0 };
  const bounds = scene.bounds.map((v) => v / S);
  const sx = (x) => view.ox + x * view.zoom;
  const sy = (y) => view.oy - y * view.zoom;
  function resize() {
    canvas.width = Math.max(1, viewBox.clientWidth);
    canvas.height = Math.max(1, viewBox.clientHeight);
  }
  function fit() {
    const w = bounds[2] - bounds[0];
    const h = bounds[3] - bounds[1];
    view.zoom = 0.95 * Math.min(canvas.width / w, canvas.height / h);
    view.ox = 0.5 * canvas.width - 0.5 * (bounds[0] + bounds[2]) * view.zoom;
    view.oy = 0.5 * canvas.height + 0.5 * (bounds[1] + bounds[3]) * view.zoom;
  }
  function zoomAbout(px, py, factor) {
    view.ox = px - (px - view.ox) * factor;
    view.oy = py - (py - view.oy) * factor;
    view.zoom *= factor;
    draw();
  }

  // ---- Drawing. `drawn` keeps where things went, for the browser tests.
  const drawn = { tick: 0, robot: null, treeEdges: 0, blockedNodes: 0 };
  let tick = 1;

  function disc(x, y, r, fill, stroke) {
    ctx.beginPath();
    ctx.arc(sx(x), sy(y), Math.max(0.5, r * view.zoom), 0, 2 * Math.PI);
    if (fill) { ctx.fillStyle = fill; ctx.fill(); }
    if (stroke) { ctx.strokeStyle = stroke; ctx.stroke(); }
  }

  function drawWorld() {
    ctx.fillStyle = "#f8f8f8";
    ctx.strokeStyle = "#888";
    ctx.lineWidth = 1;
    const b = bounds;
    ctx.fillRect(sx(b[0]), sy(b[3]), (b[2] - b[0]) * view.zoom, (b[3] - b[1]) * view.zoom);
    ctx.strokeRect(sx(b[0]), sy(b[3]), (b[2] - b[0]) * view.zoom, (b[3] - b[1]) * view.zoom);
    if (!shown.world) { return; }
    ctx.fillStyle = "#444";
    for (const box of scene.boxes) {
      ctx.fillRect(sx(box[0] / S), sy(box[3] / S), (box[2] - box[0]) / S * view.zoom,
                   (box[3] - box[1]) / S * view.zoom);
    }
    for (const c of scene.circles) { disc(c[0] / S, c[1] / S, c[2] / S, "#444"); }
  }

  function drawTree() {
    drawn.treeEdges = 0;
    drawn.blockedNodes = 0;
    if (shown.tree) {
      ctx.strokeStyle = "#7fbf7f";
      ctx.lineWidth = 0.7;
      ctx.beginPath();
      for (let id = 0; id < state.count; ++id) {
        const p = state.parent[id];
        if (!state.present[id] || p < 0 || !state.present[p]) { continue; }
        ctx.moveTo(sx(nodeX[p]), sy(nodeY[p]));
        ctx.lineTo(sx(nodeX[id]), sy(nodeY[id]));
        ++drawn.treeEdges;
      }
      ctx.stroke();
    }
    if (shown.blocked) {
      ctx.fillStyle = "#d03030";
      for (let id = 0; id < state.count; ++id) {
        if (state.present[id] && state.blocked[id]) {
          ctx.fillRect(sx(nodeX[id]) - 1.5, sy(nodeY[id]) - 1.5, 3, 3);
          ++drawn.blockedNodes;
        }
      }
    }
  }

  function drawObstacles(k, robotBefore) {
    const sensed = F.sensed[k - 1];
    const rb = data.blocking_radius / S;
    if (shown.blocking && rb > 0) {
      for (const i of sensed) {
        const [x, y] = obstacleAt(k, i);
        disc(x, y, rb, "rgba(230, 80, 80, 0.18)", "rgba(200, 60, 60, 0.5)");
      }
    }
    if (shown.sensing && simulated > 0) {
      ctx.setLineDash([6, 4]);
      ctx.lineWidth = 1;
      disc(robotBefore[0], robotBefore[1], scene.sensing_range / S, null, "#888");
      ctx.setLineDash([]);
    }
    if (!shown.obstacles) { return; }
    scene.obstacles.slice(0, simulated).forEach((o, i) => {
      const [x, y] = obstacleAt(k, i);
      const isSensed = sensed.indexOf(i) >= 0;
      const fill = isSensed ? "#e07a10" : "#f0b860";
      if (o.shape === "box") {
        const w = o.size[0] / S;
        const h = o.size[1] / S;
        ctx.fillStyle = fill;
        ctx.fillRect(sx(x - w / 2), sy(y + h / 2), w * view.zoom, h * view.zoom);
      } else {
        disc(x, y, o.radius / S, fill);
      }
    });
  }

  function drawPath(k, robot) {
    if (!shown.path || state.path.length === 0) { return; }
    const status = data.statuses[F.status[k - 1]];
    ctx.strokeStyle = status === "local_path" ? "#8040c0" : "#2060d0";
    ctx.lineWidth = 2;
    ctx.setLineDash(status === "local_path" ? [6, 4] : []);
    ctx.beginPath();
    ctx.moveTo(sx(robot[0]), sy(robot[1]));
    for (let i = 0; i < state.path.length; i += 2) {
      ctx.lineTo(sx(state.path[i]), sy(state.path[i + 1]));
    }
    ctx.stroke();
    ctx.setLineDash([]);
  }

  function drawTrace(k) {
    if (!shown.trace) { return; }
    ctx.strokeStyle = "#b03060";
    ctx.lineWidth = 1.5;
    ctx.beginPath();
    ctx.moveTo(sx(scene.start[0] / S), sy(scene.start[1] / S));
    for (let j = 1; j <= k; ++j) {
      const [x, y] = robotAt(j);
      ctx.lineTo(sx(x), sy(y));
    }
    ctx.stroke();
  }

  function draw() {
    seek(tick);
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.fillStyle = "#ffffff";
    ctx.fillRect(0, 0, canvas.width, canvas.height);
    const k = tick;
    const robot = robotAt(k);
    const robotBefore = k > 1 ? robotAt(k - 1) : [scene.start[0] / S, scene.start[1] / S];
    drawWorld();
    drawTree();
    drawObstacles(k, robotBefore);
    drawTrace(k);
    drawPath(k, robot);
    if (shown.goal) {
      disc(scene.start[0] / S, scene.start[1] / S, scene.robot_radius / S, "#2a2");
      const goal = goalAt(k);
      ctx.lineWidth = 2;
      disc(goal[0], goal[1], scene.goal_tolerance / S, null, "#a22");
    }
    ctx.lineWidth = 1.5;
    disc(robot[0], robot[1], scene.robot_radius / S, "#1050a0", "#000");
    drawn.tick = k;
    drawn.robot = [sx(robot[0]), sy(robot[1])];
    updatePanel(k);
  }

  // ---- The panel.
  const panel = document.getElementById("panel");
  const fmt = (v, digits) => (v === null || v === undefined ? "-" : Number(v).toFixed(digits));
  function updatePanel(k) {
    const rows = [
      ["tick", k + " / " + N],
      ["time", fmt(k * dt, 2) + " s"],
      ["tick CPU", F.cpu_us[k - 1] + " \u00b5s (measured, under load)"],
      ["tree size", String(F.tree_size[k - 1])],
      ["plan status", data.statuses[F.status[k - 1]]],
      ["sensed obstacles", String(F.sensed[k - 1].length)],
      ["trial", record.planner + " on " + record.scenario + ", experiment " + record.experiment +
                ", " + record.samples + " samples, seed " + data.seeds.seed],
      ["trial status", record.status + (record.failure_reason ? ": " + record.failure_reason : "") +
                       (k === N ? " (this tick)" : " (at tick " + N + ")")],
      ["executed cost", fmt(record.executed_cost, 2) + " m"],
      ["drawn tree", data.has_tree ? drawn.treeEdges + " edges, " + drawn.blockedNodes + " blocked"
                                   : "(the planner offers no tree view)"],
    ];
    panel.replaceChildren(...rows.map(([name, value]) => {
      const tr = document.createElement("tr");
      const a = document.createElement("td");
      const b = document.createElement("td");
      a.textContent = name;
      b.textContent = value;
      tr.append(a, b);
      return tr;
    }));
    scrubber.value = String(k);
  }
  const collisionBox = document.getElementById("collision");
  if (record.collision) {
    const c = record.collision;
    collisionBox.textContent =
        "Collision at tick " + N + " with " + c.obstacle + " (" + c.shape + ", " + c.motion +
        "): " + c.classification + "\nsensed for " + fmt(c.sensed_for_s, 2) + " s, robot " +
        fmt(c.robot_speed, 2) + " m/s" + (c.robot_moving_toward ? " toward it" : "") +
        ", obstacle " + fmt(c.obstacle_speed, 2) + " m/s\npath blocked: " + c.path_blocked +
        ", root blocked: " + c.root_blocked;
  }

  // ---- Controls.
  const scrubber = document.getElementById("scrubber");
  const playButton = document.getElementById("play");
  const speedSelect = document.getElementById("speed");
  scrubber.max = String(N);
  let playing = false;
  let lastTime = null;
  let carry = 0;
  function setTick(k) {
    tick = Math.max(1, Math.min(N, k));
    draw();
  }
  function setPlaying(on) {
    if (on && tick >= N) { setTick(1); }
    playing = on;
    playButton.textContent = playing ? "\u23f8 pause" : "\u25b6 play";
    lastTime = null;
    if (playing) { requestAnimationFrame(frame); }
  }
  function frame(now) {
    if (!playing) { return; }
    if (lastTime !== null) {
      carry += (now - lastTime) / 1000 * Number(speedSelect.value) / dt;
      const steps = Math.floor(carry);
      carry -= steps;
      if (steps > 0) { setTick(tick + steps); }
      if (tick >= N) { setPlaying(false); return; }
    }
    lastTime = now;
    requestAnimationFrame(frame);
  }
  function changeSpeed(direction) {
    const i = speedSelect.selectedIndex + direction;
    if (i >= 0 && i < speedSelect.options.length) { speedSelect.selectedIndex = i; }
  }
  playButton.addEventListener("click", () => setPlaying(!playing));
  document.getElementById("back").addEventListener("click", () => setTick(tick - 1));
  document.getElementById("forward").addEventListener("click", () => setTick(tick + 1));
  document.getElementById("fit").addEventListener("click", () => { fit(); draw(); });
  scrubber.addEventListener("input", () => setTick(Number(scrubber.value)));
  document.addEventListener("keydown", (e) => {
    if (e.target.tagName === "SELECT") { return; }
    const jump = e.ctrlKey ? 100 : e.shiftKey ? 10 : 1;
    if (e.key === " ") { setPlaying(!playing); }
    else if (e.key === "ArrowLeft") { setTick(tick - jump); }
    else if (e.key === "ArrowRight") { setTick(tick + jump); }
    else if (e.key === "Home") { setTick(1); }
    else if (e.key === "End") { setTick(N); }
    else if (e.key === "[") { changeSpeed(-1); }
    else if (e.key === "]") { changeSpeed(1); }
    else if (e.key === "0") { fit(); draw(); }
    else if (e.key === "+" || e.key === "=") { zoomAbout(canvas.width / 2, canvas.height / 2, 1.25); }
    else if (e.key === "-") { zoomAbout(canvas.width / 2, canvas.height / 2, 0.8); }
    else if (e.key >= "1" && e.key <= "9") { toggleLayer(Number(e.key) - 1); }
    else { return; }
    e.preventDefault();
  });
  canvas.addEventListener("wheel", (e) => {
    e.preventDefault();
    const r = canvas.getBoundingClientRect();
    zoomAbout(e.clientX - r.left, e.clientY - r.top, Math.exp(-0.0015 * e.deltaY));
  }, { passive: false });
  let drag = null;
  canvas.addEventListener("mousedown", (e) => { drag = [e.clientX, e.clientY]; });
  window.addEventListener("mouseup", () => { drag = null; });
  window.addEventListener("mousemove", (e) => {
    if (!drag) { return; }
    view.ox += e.clientX - drag[0];
    view.oy += e.clientY - drag[1];
    drag = [e.clientX, e.clientY];
    draw();
  });
  window.addEventListener("resize", () => { resize(); fit(); draw(); });

  // ---- Start, and the test hook: #tick=K shows tick K; #test=K1,K2,... draws each tick K
  // and writes into #replay-test (JSON) where the robot was drawn, read back through the view
  // (canvas pixels to metres), with the frame count and the errors seen.
  resize();
  fit();
  // For the browser tests and the DevTools console: the state the controls drive.
  window.replay = { setTick: setTick, tick: () => tick, frames: N, drawn: drawn, view: view };
  const hash = new URLSearchParams(window.location.hash.slice(1));
  if (hash.has("tick")) { tick = Number(hash.get("tick")); }
  draw();
  if (hash.has("test")) {
    const checks = [];
    for (const text of hash.get("test").split(",")) {
      setTick(Number(text));
      checks.push({
        tick: drawn.tick,
        drawn: [(drawn.robot[0] - view.ox) / view.zoom, (view.oy - drawn.robot[1]) / view.zoom],
        tree_edges: drawn.treeEdges,
        blocked_nodes: drawn.blockedNodes,
      });
    }
    const pixels = ctx.getImageData(0, 0, canvas.width, canvas.height).data;
    const colours = new Set();
    for (let i = 0; i < pixels.length; i += 4 * 7) {
      colours.add((pixels[i] << 16) | (pixels[i + 1] << 8) | pixels[i + 2]);
    }
    document.getElementById("replay-test").textContent = JSON.stringify({
      frames: N, record_ticks: record.ticks, checks: checks, colours: colours.size,
      errors: window.replayErrors,
    });
  }
})();
