// refguard serve: the page. Plain JS, no build step, no network beyond this server.
"use strict";

const params = new URLSearchParams(location.search);
const TOKEN = params.get("access_token") || params.get("token") || "";
const state = { scene: null, session: null, health: null };
const $ = (id) => document.getElementById(id);

function authQuery(extra) {
  const q = new URLSearchParams(extra || {});
  if (TOKEN) q.set("access_token", TOKEN);
  const s = q.toString();
  return s ? "?" + s : "";
}

async function api(method, path, body) {
  const headers = { "Accept": "application/json" };
  if (body !== undefined) headers["Content-Type"] = "application/json";
  if (TOKEN) headers["Authorization"] = "Bearer " + TOKEN;
  const r = await fetch(path, { method, headers, body: body === undefined ? undefined : JSON.stringify(body) });
  let data = null;
  try { data = await r.json(); } catch (e) { data = null; }
  if (!r.ok) throw new Error((data && data.error) || ("HTTP " + r.status));
  return data;
}

function el(tag, attrs, ...kids) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs || {})) {
    if (k === "class") e.className = v; else if (k === "text") e.textContent = v; else e.setAttribute(k, v);
  }
  for (const k of kids) e.append(k);
  return e;
}

function showError(msg) { $("error").textContent = msg ? "error: " + msg : ""; }

// -- scenes ---------------------------------------------------------------------------------
async function loadExamples() {
  const sel = $("scene-select");
  const ex = await api("GET", "/v1/examples");
  sel.innerHTML = "";
  for (const s of ex.scenes) sel.append(el("option", { value: s.name, text: s.name }));
  if (!ex.scenes.length) sel.append(el("option", { value: "", text: "(no example scenes: load a file)" }));
  if (ex.scenes.length) await selectScene(ex.scenes[0].name);
}

async function selectScene(name) {
  showError("");
  if (!name) return;
  state.scene = await api("GET", "/v1/examples/" + encodeURIComponent(name));
  state.session = null;
  resetResult();
  drawTopDown(state.scene, {}, null);
  $("scene-select").value = name;
  $("scene-select").dataset.loaded = name;
}

function resetResult() {
  $("status").textContent = "-"; $("status").dataset.status = "";
  $("reason").textContent = ""; $("question-box").hidden = true;
  $("primitives").textContent = "Type an instruction and press Ground.";
  $("history").innerHTML = ""; $("views").innerHTML = "";
  const cams = Object.keys((state.scene && state.scene.cameras) || {});
  if (cams.length) $("views").append(el("p", { class: "muted small", text: "cameras: " + cams.join(", ") + " (views appear after grounding)" }));
}

// -- grounding and answers ------------------------------------------------------------------
async function groundInstruction() {
  showError("");
  if (!state.scene) { showError("scene: pick or load a scene first"); return; }
  const instruction = $("instruction").value.trim();
  if (!instruction) { showError("instruction: type an instruction"); return; }
  try {
    const v = await api("POST", "/v1/sessions", { scene: state.scene, instruction, strategy: $("strategy").value });
    await render(v);
  } catch (e) { showError(e.message); }
}

async function answer(body) {
  showError("");
  if (!state.session) return;
  try { await render(await api("POST", "/v1/sessions/" + encodeURIComponent(state.session.id) + "/answer", body)); }
  catch (e) { showError(e.message); }
}

function focusContract(v) {
  const ps = v.result.primitives;
  return ps.length ? ps[ps.length - 1] : null;
}

async function render(v) {
  state.session = v;
  startPolling();
  const st = $("status");
  st.textContent = v.status; st.dataset.status = v.status;
  const f = focusContract(v);
  const err = v.result.error;
  $("reason").textContent = err ? err : f ? `${f.action} ${v.step + v.result.primitives.length} of ${v.n_primitives}: ${f.decision} (${f.reason})` +
    (f.decision === "execute" ? ` target ${f.target}, referent ${f.referent}` : "") : "";
  renderQuestion(v);
  renderPrimitives(v);
  renderViews(v, f);
  drawTopDown(state.scene, f ? f.belief : {}, f && f.decision === "execute" ? f.referent : null);
  try {
    const full = await api("GET", "/v1/sessions/" + encodeURIComponent(v.id));
    renderHistory(full.history || []);
  } catch (e) { /* history is a convenience */ }
}

function renderQuestion(v) {
  const box = $("question-box");
  const q = v.question;
  $("notice").textContent = v.notice || "";
  if (!q) { box.hidden = true; return; }
  box.hidden = false;
  $("question").textContent = q.text || "(no question text)";
  const opts = $("options"); opts.innerHTML = "";
  q.options.forEach((o, i) => {
    const b = el("button", { type: "button", class: "option-btn", "data-index": String(i), text: `${i + 1}. ${o.description}` });
    b.addEventListener("click", () => answer({ option: i }));
    opts.append(b);
  });
  $("reply").value = "";
}

function fmt(x) { return typeof x === "number" ? x.toFixed(2) : String(x); }

function renderPrimitives(v) {
  const box = $("primitives"); box.innerHTML = ""; box.classList.remove("muted");
  if (v.result.error) { box.append(el("p", { class: "error", text: v.result.error })); return; }
  if (v.status === "done") { box.append(el("p", { text: "All primitives were executed." })); }
  v.result.primitives.forEach((c, j) => {
    const d = el("div", { class: "prim" });
    d.append(el("div", {}, el("b", { text: `${v.step + j + 1}. ${c.action}` }), " ",
      el("span", { class: "badge", "data-status": c.decision, text: c.decision }), " ", el("span", { class: "muted", text: c.reason })));
    d.append(el("div", { class: "small", text: `p1 ${fmt(c.p1)}  p2 ${fmt(c.p2)}  H ${fmt(c.entropy)}  kappa ${fmt(c.kappa)}` +
      (c.target ? `  target ${c.target}` : "") + (c.referent ? `  referent ${c.referent}` : "") }));
    const belief = Object.entries(c.belief).sort((a, b) => b[1] - a[1]);
    d.append(el("div", { class: "small", text: "belief: " + (belief.map(([k, w]) => `${k} ${fmt(w)}`).join(", ") || "(empty)") }));
    const t = el("table", {}, el("tr", {}, el("th", { text: "target" }), el("th", { text: "anchors" }),
      el("th", { text: "frame" }), el("th", { class: "num", text: "score" }), el("th", { class: "num", text: "weight" })));
    for (const h of c.hypotheses.slice(0, 8)) {
      t.append(el("tr", {}, el("td", { text: h.target }), el("td", { text: h.anchors.join(", ") || "-" }),
        el("td", { text: h.frame }), el("td", { class: "num", text: fmt(h.score) }), el("td", { class: "num", text: h.weight.toFixed(3) })));
    }
    d.append(t);
    box.append(d);
  });
}

function renderViews(v, f) {
  const box = $("views"); box.innerHTML = "";
  const cams = Object.keys((state.scene && state.scene.cameras) || {});
  if (!cams.length) { box.append(el("p", { class: "muted small", text: "The scene has no cameras: the top-down plot below shows the boxes." })); return; }
  if (!state.health || !state.health.views) {
    box.append(el("p", { class: "muted small", text: "Camera views need Pillow on the server (sim extra); the top-down plot shows the boxes." }));
    return;
  }
  for (const cam of cams) {
    const src = "/v1/sessions/" + encodeURIComponent(v.id) + "/views/" + encodeURIComponent(cam) + ".png" + authQuery({ v: String(v.events) });
    box.append(el("img", { src, alt: "camera " + cam + " with the candidates' boxes", "data-camera": cam }));
  }
}

function renderHistory(events) {
  const ol = $("history"); ol.innerHTML = "";
  for (const e of events) {
    let what = e.event;
    if (e.event === "answer") what += e.option !== null && e.option !== undefined ? ` option ${e.option + 1}` : ` "${e.reply}"`;
    if (e.event === "scene") what += ` (executed ${e.executed})`;
    ol.append(el("li", { text: `${e.t_s.toFixed(2)} s  ${what} -> ${e.status}` + (e.notice ? `  (${e.notice})` : "") }));
  }
}

// -- the top-down plot ----------------------------------------------------------------------
// World: x forward (away from the robot), y to the robot's left. Screen: up = +x, right = -y.
function drawTopDown(scene, belief, chosen) {
  const box = $("topdown"); box.innerHTML = "";
  if (!scene) return;
  const objs = scene.objects || [];
  const W = 520, H = 420, pad = 30;
  let xs = [0], ys = [0];
  for (const o of objs) { const r = Math.hypot(o.size[0], o.size[1]) / 2; xs.push(o.position[0] - r, o.position[0] + r); ys.push(o.position[1] - r, o.position[1] + r); }
  if (scene.user) { xs.push(scene.user.position[0]); ys.push(scene.user.position[1]); }
  const x0 = Math.min(...xs) - 0.05, x1 = Math.max(...xs) + 0.05, y0 = Math.min(...ys) - 0.05, y1 = Math.max(...ys) + 0.05;
  const s = Math.min((W - 2 * pad) / (y1 - y0), (H - 2 * pad) / (x1 - x0));
  const cx = W / 2, cy = H / 2, mx = (x0 + x1) / 2, my = (y0 + y1) / 2;
  const P = (x, y) => [cx - (y - my) * s, cy - (x - mx) * s];
  const NS = "http://www.w3.org/2000/svg";
  const svg = document.createElementNS(NS, "svg");
  svg.setAttribute("viewBox", `0 0 ${W} ${H}`); svg.setAttribute("id", "topdown-svg");
  const add = (tag, attrs, text) => { const e = document.createElementNS(NS, tag); for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v); if (text) e.textContent = text; svg.append(e); return e; };
  // 10 cm grid
  for (let x = Math.ceil(x0 * 10) / 10; x <= x1; x += 0.1) { const [a, b] = P(x, y0), [c, d] = P(x, y1); add("line", { x1: a, y1: b, x2: c, y2: d, stroke: "#eceef2" }); }
  for (let y = Math.ceil(y0 * 10) / 10; y <= y1; y += 0.1) { const [a, b] = P(x0, y), [c, d] = P(x1, y); add("line", { x1: a, y1: b, x2: c, y2: d, stroke: "#eceef2" }); }
  const [rx, ry] = P(0, 0);
  add("circle", { cx: rx, cy: ry, r: 9, fill: "#1d2330" }); add("text", { x: rx + 12, y: ry + 4, "font-size": 11, fill: "#1d2330" }, "robot");
  if (scene.user) { const [ux, uy] = P(scene.user.position[0], scene.user.position[1]); add("circle", { cx: ux, cy: uy, r: 7, fill: "#7b4fd6" }); add("text", { x: ux + 10, y: uy + 4, "font-size": 11 }, "user"); }
  for (const [name, cam] of Object.entries(scene.cameras || {})) {
    const T = cam.extrinsics; const [kx, ky] = P(T[0][3], T[1][3]);
    add("rect", { x: kx - 5, y: ky - 5, width: 10, height: 10, fill: "#3a8fd6" }); add("text", { x: kx + 8, y: ky + 4, "font-size": 11, fill: "#3a8fd6" }, name);
  }
  const order = objs.slice().sort((a, b) => (belief[a.id] || 0) - (belief[b.id] || 0));
  for (const o of order) {
    const w = belief[o.id];
    const isCand = w !== undefined, isChosen = o.id === chosen;
    const c = Math.cos(o.yaw || 0), sn = Math.sin(o.yaw || 0), hx = o.size[0] / 2, hy = o.size[1] / 2;
    const pts = [[hx, hy], [-hx, hy], [-hx, -hy], [hx, -hy]].map(([a, b]) => P(o.position[0] + c * a - sn * b, o.position[1] + sn * a + c * b));
    const fill = isChosen ? "#28dc5a" : isCand ? "#ff961e" : "#c8ccd4";
    add("polygon", { points: pts.map((p) => p.join(",")).join(" "), fill, "fill-opacity": isCand ? (0.25 + 0.75 * w).toFixed(2) : 0.5,
      stroke: isChosen ? "#0b6b2b" : isCand ? "#b35f00" : "#8a909c", "stroke-width": isChosen ? 3 : 1, "data-id": o.id });
    const [lx, ly] = P(o.position[0], o.position[1]);
    add("text", { x: lx, y: ly - Math.max(hx, hy) * s - 4, "font-size": 11, "text-anchor": "middle", fill: isCand ? "#1d2330" : "#6b7487" },
      isCand ? `${o.id} ${w.toFixed(2)}` : o.id);
  }
  box.append(svg);
}

// -- sessions another process (a robot) drives ---------------------------------------------
let pollTimer = null;

function startPolling() {
  if (pollTimer) return;
  pollTimer = setInterval(async () => {
    if (!state.session || document.hidden) return;
    try {
      const v = await api("GET", "/v1/sessions/" + encodeURIComponent(state.session.id));
      if (v.events !== state.session.events) {   // the robot pushed a scene or someone answered
        state.scene = await api("GET", "/v1/sessions/" + encodeURIComponent(v.id) + "/scene");
        await render(v);
      }
    } catch (e) { clearInterval(pollTimer); pollTimer = null; showError(e.message); }
  }, 1500);
}

let lastSessions = "";
async function refreshSessions() {
  try {
    const list = (await api("GET", "/v1/sessions")).sessions;
    const key = JSON.stringify(list);
    if (key === lastSessions) return;   // do not rebuild (and close) an open dropdown for nothing
    lastSessions = key;
    const sel = $("session-select"); const keep = sel.value; sel.innerHTML = "";
    if (!list.length) sel.append(el("option", { value: "", text: "(no open sessions)" }));
    for (const s of list) sel.append(el("option", { value: s.id, text: `${s.status}: ${s.instruction}` }));
    if (keep) sel.value = keep;
  } catch (e) { /* the list is a convenience */ }
}

async function attach(id) {
  showError("");
  if (!id) return;
  try {
    const v = await api("GET", "/v1/sessions/" + encodeURIComponent(id));
    state.scene = await api("GET", "/v1/sessions/" + encodeURIComponent(id) + "/scene");
    $("instruction").value = v.instruction;
    await render(v);
  } catch (e) { showError(e.message); }
}

// -- simulated episodes (server-sent events) ------------------------------------------------
let simSource = null;

async function startEpisode() {
  showError("");
  const seed = parseInt($("sim-seed").value, 10);
  const body = { instruction: $("sim-instruction").value.trim(), seed: isNaN(seed) ? 0 : seed, env: $("sim-env").value };
  let ep;
  try { ep = await api("POST", "/v1/sim/episodes", body); } catch (e) { showError(e.message); return; }
  if (simSource) simSource.close();
  $("sim-events").innerHTML = ""; $("sim-events-box").hidden = false; $("views").innerHTML = "";
  setSimStatus("running");
  simSource = new EventSource(ep.events_url + authQuery());
  const on = (type, fn) => simSource.addEventListener(type, (m) => fn(JSON.parse(m.data)));
  const show = (type, d) => {
    let text = type;
    if (type === "contract" && d.contract) text += `: ${d.contract.action} ${d.contract.decision} (${d.contract.reason})` + (d.contract.referent ? " " + d.contract.referent : "");
    if (type === "observation") text += ` (${d.why})`;
    if (type === "answer" && d.reply) text += `: "${d.reply}"`;
    if (type === "execution" && d.outcome) text += `: ${d.outcome.ok ? "ok" : "failed"} ${d.outcome.acted_on || ""}`;
    if (type === "outcome" && d.primitive) text += `: ${d.primitive.action} ${d.primitive.outcome} (${d.primitive.detail || d.primitive.reason})`;
    $("sim-events").append(el("li", { text, "data-type": type }));
    if (type === "contract" && d.contract && d.contract.hypotheses) {   // the top hypotheses, as for a session
      renderPrimitives({ step: d.step || 0, status: "", result: { primitives: [d.contract], error: null } });
    }
    if (d.frames && d.frames.length) {
      const box = $("views"); box.innerHTML = "";
      for (const f of d.frames) box.append(el("img", { src: f + authQuery(), alt: "episode view" }));
    }
  };
  for (const t of ["start", "observation", "update", "contract", "plan", "verify", "question", "answer", "reobserve",
                   "execution", "outcome", "defer", "abort", "end", "error"]) on(t, (d) => show(t, d));
  on("awaiting-answer", (d) => {
    setSimStatus("awaiting-answer");
    $("sim-question-box").hidden = false;
    $("sim-question").textContent = d.question.text;
    const opts = $("sim-options"); opts.innerHTML = "";
    d.question.options.forEach((o, i) => {
      const b = el("button", { type: "button", class: "option-btn sim-option", text: `${i + 1}. ${o.description}` });
      b.addEventListener("click", async () => {
        $("sim-question-box").hidden = true; setSimStatus("running");
        try { await api("POST", "/v1/sim/episodes/" + encodeURIComponent(ep.id) + "/answer", { option: i }); } catch (e) { showError(e.message); }
      });
      opts.append(b);
    });
  });
  on("close", (d) => { setSimStatus(d.status); simSource.close(); if (d.error) showError(d.error); });
}

function setSimStatus(s) { const e = $("sim-status"); e.textContent = s; e.dataset.status = s === "finished" ? "done" : s === "failed" ? "error" : s === "awaiting-answer" ? "clarify" : ""; }

// -- wiring -----------------------------------------------------------------------------------
async function init() {
  $("scene-select").addEventListener("change", (e) => selectScene(e.target.value).catch((x) => showError(x.message)));
  $("scene-file").addEventListener("change", async (e) => {
    const f = e.target.files[0]; if (!f) return;
    try { state.scene = JSON.parse(await f.text()); state.session = null; resetResult(); drawTopDown(state.scene, {}, null); showError(""); }
    catch (x) { showError("scene: not valid JSON: " + x.message); }
  });
  $("ground-btn").addEventListener("click", groundInstruction);
  $("instruction").addEventListener("keydown", (e) => { if (e.key === "Enter") groundInstruction(); });
  $("reply-btn").addEventListener("click", () => { const t = $("reply").value.trim(); if (t) answer({ reply: t }); });
  $("reply").addEventListener("keydown", (e) => { if (e.key === "Enter") { const t = $("reply").value.trim(); if (t) answer({ reply: t }); } });
  try {
    state.health = await api("GET", "/v1/health");
    $("health").textContent = `refguard ${state.health.version}` + (state.health.views ? "" : " (no camera views: Pillow missing)");
    $("sim-box").hidden = !state.health.sim;
    $("attach-btn").addEventListener("click", () => attach($("session-select").value));
    await refreshSessions();
    setInterval(refreshSessions, 5000);
    $("sim-btn").addEventListener("click", startEpisode);
    await loadExamples();
    if (params.get("session")) await attach(params.get("session"));
  } catch (e) { showError(e.message); }
  document.body.dataset.ready = "1";
}

init();
