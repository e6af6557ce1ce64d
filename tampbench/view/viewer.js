// tampbench view: one run's scene, its validated trajectory on a timeline, and its trace.
// Data: the JSON document in #tampbench-data (tampbench/view/run_view.py, docs/run-folder.md).
// Drawing: meshcat's browser client (MeshCat.Viewer, MeshCat.THREE), inlined in the page.
// The page's URL may say where to start: #frame=<n|end>, #failure=<k> (the k-th recorded failure).
(function () {
  "use strict";
  const errors = [];
  window.addEventListener("error", (event) => {
    errors.push(String(event.message));
    document.body.setAttribute("data-errors", String(errors.length));
  });
  document.body.setAttribute("data-errors", "0");

  const data = JSON.parse(document.getElementById("tampbench-data").textContent);
  const THREE = MeshCat.THREE;
  const box = document.getElementById("scene-box");
  const viewer = new MeshCat.Viewer(document.getElementById("scene"));
  const resize = viewer.set_3d_pane_size.bind(viewer);
  viewer.set_3d_pane_size = (w, h) => resize(w === undefined ? box.clientWidth : w, h === undefined ? box.clientHeight : h);
  viewer.set_3d_pane_size();

  // ---- the scene -------------------------------------------------------------------------
  const ROOT = "tampbench";
  const pathOf = (node) => [ROOT, ...node.name.split("/")];
  const meshGeometry = {};
  function geometryOf(shape) {
    if (shape.kind === "box") return new THREE.BoxGeometry(shape.size[0], shape.size[1], shape.size[2]);
    if (shape.kind === "sphere") return new THREE.SphereGeometry(shape.radius, 20, 14);
    if (shape.kind === "cylinder") {
      const g = new THREE.CylinderGeometry(shape.radius, shape.radius, shape.height, 28);
      g.rotateX(Math.PI / 2); // three.js cylinders stand on y, pybullet's on z
      return g;
    }
    if (!(shape.mesh in meshGeometry)) {
      const mesh = data.meshes[shape.mesh];
      const g = new THREE.BufferGeometry();
      g.setAttribute("position", new THREE.Float32BufferAttribute(mesh.vertices, 3));
      g.setIndex(mesh.faces);
      g.computeVertexNormals();
      meshGeometry[shape.mesh] = g;
    }
    return meshGeometry[shape.mesh];
  }
  function material(colour, opacity) {
    const alpha = opacity === undefined ? colour[3] : opacity;
    return new THREE.MeshLambertMaterial({
      color: new THREE.Color(colour[0], colour[1], colour[2]),
      transparent: alpha < 1,
      opacity: alpha,
    });
  }
  function group(node, paint) {
    const g = new THREE.Group();
    for (const shape of node.shapes) {
      const mesh = new THREE.Mesh(geometryOf(shape), paint);
      const f = shape.frame;
      mesh.position.set(f[0], f[1], f[2]);
      mesh.quaternion.set(f[3], f[4], f[5], f[6]);
      g.add(mesh);
    }
    return g;
  }
  const paints = data.nodes.map((node) => material(node.colour));
  data.nodes.forEach((node, i) => viewer.set_object(pathOf(node), group(node, paints[i])));
  const matrix = new THREE.Matrix4();
  const position = new THREE.Vector3();
  const rotation = new THREE.Quaternion();
  const unit = new THREE.Vector3(1, 1, 1);
  function place(path, pose) {
    position.set(pose[0], pose[1], pose[2]);
    rotation.set(pose[3], pose[4], pose[5], pose[6]);
    matrix.compose(position, rotation, unit);
    viewer.set_transform(path, matrix.elements);
  }
  // the failure's robot, drawn see-through in red beside the solution's
  const ghostPaint = material([0.9, 0.15, 0.1, 1], 0.45);
  const robotNodes = data.nodes.map((n, i) => [n, i]).filter(([n]) => n.body === data.robot);
  const ghost = new THREE.Group();
  const ghostParts = robotNodes.map(([node]) => {
    const g = group(node, ghostPaint);
    ghost.add(g);
    return g;
  });
  ghost.visible = false;
  viewer.set_object([ROOT, "failure robot"], ghost);

  // ---- frames ----------------------------------------------------------------------------
  const frames = data.frames ? new Float32Array(Uint8Array.from(atob(data.frames), (c) => c.charCodeAt(0)).buffer) : new Float32Array(0);
  const moving = data.moving;
  const stride = moving.length * 7;
  const slot = new Map(moving.map((node, k) => [node, k])); // node -> its place in a frame
  function poseAt(frame, node) {
    const k = slot.get(node);
    if (k === undefined) return data.start[node];
    const at = frame * stride + k * 7;
    return Array.from(frames.subarray(at, at + 7));
  }
  data.nodes.forEach((node, i) => place(pathOf(node), data.start[i]));

  // camera: where `tampbench render` looks from; meshcat's camera stands in a y-up frame
  const [tx, ty, tz] = data.camera.target;
  const [ex, ey, ez] = data.camera.eye;
  viewer.set_transform(["Cameras", "default"], new THREE.Matrix4().makeTranslation(tx, ty, tz).elements);
  viewer.set_property(["Cameras", "default", "rotated", "<object>"], "position", [ex - tx, ez - tz, -(ey - ty)]);

  // ---- the page around it ------------------------------------------------------------------
  const el = (tag, attrs, ...children) => {
    const e = document.createElement(tag);
    for (const [k, v] of Object.entries(attrs || {})) {
      if (k === "class") e.className = v;
      else if (k.startsWith("on")) e.addEventListener(k.slice(2), v);
      else e.setAttribute(k, v);
    }
    for (const c of children) e.append(c instanceof Node ? c : document.createTextNode(String(c)));
    return e;
  };
  const run = data.run;
  const side = document.getElementById("side");
  const seconds = run.wall_time_s === undefined ? "" : `, ${Number(run.wall_time_s).toFixed(1)} s`;
  side.append(
    el("h1", {}, run.run_id || "run"),
    el("p", { class: "outcome " + (run.solved ? "solved" : "failed") }, `${run.outcome}${run.reason ? ": " + run.reason : ""}${seconds}`),
    el("p", { class: "small" }, [run.domain, run.problem, run.task_planner, run.motion_planner, run.approach].filter(Boolean).join(" \u00b7 ")),
  );
  const planList = el("ol", { class: "plan", start: "0" });
  data.plan.forEach((a) => planList.append(el("li", {}, a)));
  side.append(el("h2", {}, data.segments.length ? "Plan (the trajectory's)" : "Last plan tried"), planList);

  const facts = data.learned_facts;
  side.append(el("h2", {}, `Learned facts (${facts.length})`));
  const factList = el("ul", { class: "facts" });
  facts.forEach((f) => factList.append(el("li", {}, f)));
  if (!facts.length) factList.append(el("li", { class: "small" }, "none"));
  side.append(factList);

  side.append(el("h2", {}, `Iterations (${data.iterations.length})`));
  const failureOf = {};
  data.failures.forEach((f, k) => (failureOf[`${f.iteration}/${f.update}`] = k));
  const failureItems = [];
  data.iterations.forEach((it, i) => {
    const details = el("details", { class: "iteration" }, el("summary", {}, `${it.iteration}. ${it.result || ""}: plan of ${(it.plan || []).length}, refined from step ${it.step}${it.epoch ? `, after ${it.epoch} reset(s)` : ""}`));
    if (i === data.iterations.length - 1 || (it.updates || []).length) details.open = true;
    const plan = el("ol", { class: "plan small", start: "0" });
    (it.plan || []).forEach((a) => plan.append(el("li", {}, a)));
    details.append(plan);
    (it.updates || []).forEach((u, j) => {
      const k = failureOf[`${i}/${j}`];
      const item = el(
        "div",
        { class: "update" + (k === undefined ? "" : " clickable"), "data-failure": k === undefined ? "" : String(k) },
        el("div", {}, el("b", {}, `step ${u.fail_step} failed: `), u.failed_action),
        el("div", { class: "small" }, u.cause || ""),
        el("div", {}, "learned: ", (u.facts || []).length ? u.facts.join(" ") : "nothing"),
        el("div", { class: "small" }, `replan: ${u.replan || "none"}${u.new_plan ? ` (${u.new_plan.length} actions)` : ""}`),
      );
      item.addEventListener("click", () => showFailure(k, u));
      failureItems.push(item);
      details.append(item);
    });
    side.append(details);
  });

  // ---- timeline ----------------------------------------------------------------------------
  const count = data.frame_count;
  const timeline = document.getElementById("timeline");
  const slider = el("input", { type: "range", min: "0", max: String(Math.max(0, count - 1)), value: "0", id: "scrub" });
  const playButton = el("button", { id: "play" }, "\u25b6 play");
  const label = el("span", { id: "now" });
  const button = (text, action) => el("button", { onclick: action }, text);
  timeline.append(
    button("|\u25c0", () => show(0)),
    button("\u25c0 action", () => jumpAction(-1)),
    button("\u25c0", () => show(current - 1)),
    playButton,
    button("\u25b6", () => show(current + 1)),
    button("action \u25b6", () => jumpAction(1)),
    button("\u25b6|", () => show(count - 1)),
    slider,
    label,
  );
  let current = 0;
  let playing = null;
  const actionAt = (frame) => {
    const s = data.frame_segment[frame];
    return s === undefined || s < 0 ? -1 : data.segments[s].action_index;
  };
  function show(frame) {
    hideFailure();
    current = Math.max(0, Math.min(count - 1, frame));
    moving.forEach((node) => place(pathOf(data.nodes[node]), poseAt(current, node)));
    slider.value = String(current);
    const a = actionAt(current);
    const s = data.frame_segment[current];
    label.textContent = count > 1
      ? `frame ${current + 1}/${count} \u00b7 ${a < 0 ? "start" : `action ${a}: ${data.plan[a] || data.segments[s].action} (${data.segments[s].label})`}`
      : "no trajectory: the start state";
    [...planList.children].forEach((li, i) => li.classList.toggle("current", i === a));
    document.body.setAttribute("data-frame", String(current));
  }
  function jumpAction(direction) {
    const now = actionAt(current);
    let f = current;
    while (f + direction >= 0 && f + direction < count && actionAt(f) === now) f += direction;
    if (direction < 0) while (f > 0 && actionAt(f - 1) === actionAt(f)) f -= 1;
    show(f);
  }
  function play() {
    if (playing) {
      clearInterval(playing);
      playing = null;
      playButton.textContent = "\u25b6 play";
      return;
    }
    if (current >= count - 1) show(0);
    playButton.textContent = "\u2016 pause";
    playing = setInterval(() => {
      if (current >= count - 1) return play();
      show(current + 1);
    }, 40);
  }
  playButton.addEventListener("click", play);
  slider.addEventListener("input", () => show(Number(slider.value)));
  planList.addEventListener("click", (event) => {
    const i = [...planList.children].indexOf(event.target.closest("li"));
    const f = data.frame_segment.findIndex((s) => s >= 0 && data.segments[s].action_index === i);
    if (f >= 0) show(f);
  });

  // ---- a failure's geometry ------------------------------------------------------------------
  const banner = document.getElementById("failure-banner");
  const highlight = material([1.0, 0.55, 0.0, 1]);
  let highlighted = [];
  function hideFailure() {
    ghost.visible = false;
    banner.hidden = true;
    highlighted.forEach(([i, g]) => g.traverse((m) => m.isMesh && (m.material = paints[i])));
    highlighted = [];
    failureItems.forEach((item) => item.classList.remove("selected"));
  }
  function objectsNamed(update) {
    const words = new Set((update.facts || []).join(" ").replace(/[()]/g, " ").split(/\s+/));
    return new Set(data.nodes.filter((n) => words.has(n.body)).map((n) => n.body));
  }
  function showFailure(k, update) {
    if (playing) play();
    hideFailure();
    const failure = k === undefined ? null : data.failures[k];
    const named = objectsNamed(update);
    if (failure) {
      data.nodes.forEach((node, i) => place(pathOf(node), data.movable.includes(node.body) ? failure.poses[i] : poseAt(current, i)));
      robotNodes.forEach(([node, i], r) => {
        const pose = failure.poses[i];
        ghostParts[r].position.set(pose[0], pose[1], pose[2]);
        ghostParts[r].quaternion.set(pose[3], pose[4], pose[5], pose[6]);
      });
      ghost.visible = true;
    }
    data.nodes.forEach((node, i) => {
      if (!named.has(node.body)) return;
      const g = viewer.scene_tree.find([...pathOf(node), "<object>"]).object;
      g.traverse((m) => m.isMesh && (m.material = highlight));
      highlighted.push([i, g]);
    });
    banner.hidden = false;
    banner.textContent = `${update.failed_action}: ${update.cause || "failed"}` +
      (failure ? ` \u00b7 red: the robot at the ${failure.pose || "failing"} pose, objects where they stood` : " \u00b7 this run did not record where it failed") +
      (named.size ? ` \u00b7 orange: ${[...named].join(", ")}` : "");
    failureItems.forEach((item) => item.classList.toggle("selected", item.getAttribute("data-failure") === String(k) && k !== undefined));
    document.body.setAttribute("data-failure", k === undefined ? "" : String(k));
    viewer.set_dirty();
  }

  // ---- start -------------------------------------------------------------------------------
  const hash = new URLSearchParams(location.hash.slice(1));
  const wanted = hash.get("frame");
  show(wanted === "end" ? count - 1 : Number(wanted || 0));
  if (hash.has("failure")) {
    const k = Number(hash.get("failure"));
    const f = data.failures[k];
    if (f) showFailure(k, data.iterations[f.iteration].updates[f.update]);
  }
  viewer.render();
  window.tampbench = { viewer, show, showFailure, count, errors };
  document.body.setAttribute("data-ready", "1");
})();
