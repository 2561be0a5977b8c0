// The tuning page: reads the fields, asks the worker to run the binding, shows the table and the
// plots. No simulation here: every number comes from the Rust the examples run.

const METHODS = [
  ["pid", "PID"],
  ["reversed-integral", "reversed integral"],
  ["slotine-li", "Slotine-Li"],
  ["friction-feedforward", "friction feed-forward"],
  ["disturbance-observer", "disturbance observer"],
  ["lugre-observer", "LuGre observer"],
  ["dither", "dither"],
];
// The page's fields, named as the binding's options (SI units; `data-scale` converts the shown
// unit: µm and mm).
const NUMBER_FIELDS = [
  "coulomb_n", "bandwidth_hz", "kp_a_per_m", "ki_a_per_m_s", "kd_a_s_per_m", "resolution_m",
  "noise_m", "circle_period_s", "amplitude_m", "path_period_s", "duration_s",
];
const COLOURS = ["#c0392b", "#1f5fa8", "#2e8b57", "#8e44ad", "#d68910", "#17a2b8", "#6c757d"];

const PAPER_AXIS = "the paper's voice coil (0.044 kg, 0.8 N/A)";
const $ = (id) => document.getElementById(id);
const worker = new Worker("worker.js", { type: "module" });
const state = {
  toml: null, // the dropped file's text, or null for the paper's axis
  given: new Set(), // the fields set since the file was loaded
  response: null,
  pending: null, // the next request, while one runs
  running: false,
  runs: 0,
};

let nextId = 0;
const waiting = new Map();
worker.onmessage = ({ data }) => {
  waiting.get(data.id)(data);
  waiting.delete(data.id);
};
worker.onerror = (event) => fail(`the worker failed: ${event.message}`);
function call(name, argument) {
  const id = nextId++;
  return new Promise((resolve) => {
    waiting.set(id, resolve);
    worker.postMessage({ id, call: name, argument });
  });
}

function fail(message) {
  document.body.dataset.state = "error";
  $("status").textContent = message;
}

// The field's value in SI units, or undefined when empty.
function read(id) {
  const input = $(id);
  if (input.value.trim() === "") return undefined;
  const scale = Number(input.dataset.scale || 1);
  return Number(input.value) / scale;
}

// Shows `value` (SI) in the field, in its unit, with the digits a person types.
function show(id, value) {
  if (value === undefined || value === null) return;
  const scale = Number($(id).dataset.scale || 1);
  $(id).value = String(Number((value * scale).toPrecision(12)));
  const range = $(`${id}-range`);
  if (range) range.value = $(id).value;
}

function options() {
  const all = {};
  for (const id of NUMBER_FIELDS) all[id] = read(id);
  all.friction = $("friction").value;
  all.explicit_gains = designMode() === "gains";
  if (!all.explicit_gains) {
    delete all.kp_a_per_m;
    delete all.ki_a_per_m_s;
    delete all.kd_a_s_per_m;
  }
  // With a file, only what was changed over it; without, every field (the paper's by default).
  const design = ["explicit_gains", "kp_a_per_m", "ki_a_per_m_s", "kd_a_s_per_m"];
  const given = (key) => state.given.has(key) || (design.includes(key) && state.given.has("design"));
  const chosen = {};
  for (const [key, value] of Object.entries(all)) {
    if (value !== undefined && (state.toml === null || given(key))) chosen[key] = value;
  }
  return chosen;
}

function designMode() {
  return document.querySelector('input[name="design"]:checked').value;
}

function request() {
  const methods = [...document.querySelectorAll('#methods input:checked')].map((i) => i.value);
  return { toml: state.toml, options: options(), path: $("path").value, methods };
}

// Runs the current fields; a change while a run is in flight replaces the queued one.
function rerun() {
  state.pending = request();
  document.body.dataset.pending = "1";
  if (!state.running) drain();
}

async function drain() {
  state.running = true;
  document.body.dataset.state = "running";
  while (state.pending) {
    const req = state.pending;
    state.pending = null;
    delete document.body.dataset.pending;
    const start = performance.now();
    const { result, ms } = await call("run", JSON.stringify(req));
    if (state.pending) continue; // stale: the fields changed meanwhile
    render(result, ms, start);
  }
  state.running = false;
}

function clearErrors() {
  for (const element of document.querySelectorAll(".error")) element.textContent = "";
  for (const element of document.querySelectorAll("[aria-invalid]")) element.removeAttribute("aria-invalid");
}

function showError(error) {
  const id = error.field === "file" ? "file" : error.field;
  const slot = $(`error-${id}`) || $("error-request");
  slot.textContent = error.message;
  const input = id === "file" ? $("drop") : $(id);
  if (input) input.setAttribute("aria-invalid", "true");
}

function render(result, ms, start) {
  clearErrors();
  state.runs += 1;
  document.body.dataset.runs = String(state.runs);
  if (result.error) {
    showError(result.error);
    document.body.dataset.state = "error";
    $("status").textContent = `not run: ${result.error.message}`;
    return;
  }
  const response = result.ok;
  state.response = response;
  table(response);
  plots(response);
  const shown = performance.now() - start;
  document.body.dataset.state = "ready";
  document.body.dataset.simulationMs = ms.toFixed(2);
  document.body.dataset.roundTripMs = shown.toFixed(2);
  $("status").textContent =
    `recomputed in ${ms.toFixed(1)} ms in WebAssembly (${shown.toFixed(1)} ms with plotting)`;
  const [kp, ki, kd] = response.gains;
  $("gains").textContent =
    `gains (PID and reversed integral): K_P = ${kp.toFixed(0)} A/m, K_I = ${ki.toExponential(3)} A/(m s), K_D = ${kd.toFixed(2)} A s/m`;
  $("warnings").textContent = response.warnings.map((w) => `warning: ${w}`).join("\n");
  if (designMode() === "bandwidth") {
    show("kp_a_per_m", kp);
    show("ki_a_per_m_s", ki);
    show("kd_a_s_per_m", kd);
  }
}

function table(response) {
  const head = $("table").tHead;
  head.innerHTML = "";
  const heading = head.insertRow();
  for (const column of response.columns) {
    const th = document.createElement("th");
    th.scope = "col";
    th.textContent = column;
    heading.append(th);
  }
  const body = $("table").tBodies[0];
  body.innerHTML = "";
  for (const row of response.rows) {
    const tr = body.insertRow();
    tr.dataset.method = row.method;
    const th = document.createElement("th");
    th.scope = "row";
    th.textContent = row.label;
    tr.append(th);
    for (const cell of row.cells) {
      const td = tr.insertCell();
      td.className = "num";
      td.textContent = cell;
    }
    if (row.not_followed) {
      tr.className = "not-followed";
      tr.title = row.not_followed;
      const td = tr.insertCell();
      td.textContent = `did not follow: ${row.not_followed}`;
    }
  }
  if (response.ratio) {
    const tr = body.insertRow();
    tr.dataset.method = "ratio";
    const th = document.createElement("th");
    th.scope = "row";
    th.textContent = "ratio PID / reversed";
    tr.append(th);
    for (const cell of response.ratio) {
      const td = tr.insertCell();
      td.className = "num";
      td.textContent = cell;
    }
  }
}

// ---- plots (uPlot; legends sit below each plot, clear of the curves) ----

const charts = {};

// The plots' width: that of the tracking-error figure, which every path shows.
function plotWidth() {
  return Math.max(320, Math.floor(($("plot-error").clientWidth || 480) - 16));
}

function colourOf(label, index) {
  const known = { PID: COLOURS[0], reversed: COLOURS[1] };
  return known[label] || COLOURS[(index + 2) % COLOURS.length];
}

// Several curves of their own abscissae, aligned on one (uPlot.join fills the gaps).
function joined(series, scaleX, scaleY) {
  const tables = series.map((s) => {
    const points = s.x.map((x, i) => [x * scaleX, s.y[i] * scaleY]).sort((a, b) => a[0] - b[0]);
    return [points.map((p) => p[0]), points.map((p) => p[1])];
  });
  return tables.length ? uPlot.join(tables) : [[]];
}

// Draws plot `key`; a plot of the same curves at the same width only takes the new data
// (rebuilding a chart costs more than the run it shows).
function draw(key, options, data) {
  const figure = $(`plot-${key}`);
  const shape = JSON.stringify([plotWidth(), options.series.map((s) => s.label)]);
  if (charts[key] && charts[key].shape === shape) {
    charts[key].chart.setData(data);
    return;
  }
  if (charts[key]) charts[key].chart.destroy();
  // The legend names the curves below the plot, clear of them; no cursor values in it.
  const chart = new uPlot({ width: plotWidth(), height: 260, legend: { live: false }, ...options }, data, figure);
  charts[key] = { chart, shape };
}

function axes(xLabel, yLabel) {
  return [
    { label: xLabel, labelSize: 20, size: 40 },
    { label: yLabel, labelSize: 20, size: 60 },
  ];
}

// Dashed vertical lines at every multiple of `spacing` degrees: the joints' reversals.
function reversalMarks(spacing) {
  return {
    hooks: {
      drawAxes: [(u) => {
        const { ctx } = u;
        ctx.save();
        ctx.strokeStyle = "#777";
        ctx.setLineDash([5, 4]);
        ctx.lineWidth = 1;
        for (let angle = 0; angle <= 360; angle += spacing) {
          const x = u.valToPos(angle, "x", true);
          ctx.beginPath();
          ctx.moveTo(x, u.bbox.top);
          ctx.lineTo(x, u.bbox.top + u.bbox.height);
          ctx.stroke();
        }
        ctx.restore();
      }],
    },
  };
}

function plots(response) {
  const circle = response.path === "circle";
  $("plot-radial").hidden = !circle;
  const lines = (list) => list.map((s, i) => ({ label: s.label, stroke: colourOf(s.label, i), width: 1.5 }));
  if (circle) {
    draw("radial", {
      scales: { x: { time: false, range: [0, 360] } },
      axes: [{ ...axes("angle around the circle (deg)", "")[0], incrs: [30, 60] }, axes("", "radial error (µm)")[1]],
      series: [{ label: "angle (deg)" }, ...lines(response.radial)],
      plugins: [reversalMarks(response.reversal_spacing_deg)],
    }, joined(response.radial, 1, 1e6));
  }
  const which = circle ? "joint q0" : "the axis";
  $("error-caption").textContent = `Tracking error of ${which} against time (measured stretch)`;
  $("current-caption").textContent = `Command current of ${which} against time (measured stretch)`;
  const time = (list, scale) => [list[0] ? list[0].x : [], ...list.map((s) => s.y.map((y) => y * scale))];
  draw("error", {
    scales: { x: { time: false } },
    axes: axes("time (s)", "tracking error (µm)"),
    series: [{ label: "time (s)" }, ...lines(response.error)],
  }, time(response.error, 1e6));
  draw("current", {
    scales: { x: { time: false } },
    axes: axes("time (s)", "current (A)"),
    series: [{ label: "time (s)" }, ...lines(response.current)],
  }, time(response.current, 1));
  const seen = response.friction_seen.map((s, i) => ({
    label: `${s.label} (simulated)`, stroke: colourOf(s.label, i), paths: () => null,
    points: { show: true, size: 3, fill: colourOf(s.label, i) },
  }));
  draw("friction", {
    scales: { x: { time: false } },
    axes: axes("velocity (mm/s)", "friction force (N)"),
    series: [{ label: "velocity (mm/s)" }, { label: "steady-state map", stroke: "#111", width: 2, spanGaps: true }, ...seen],
  }, joined([response.friction_map, ...response.friction_seen], 1e3, 1));
}

// ---- fields ----

function fill(opts) {
  for (const id of NUMBER_FIELDS) show(id, opts[id]);
  if (opts.friction) $("friction").value = opts.friction;
  const mode = opts.explicit_gains ? "gains" : "bandwidth";
  document.querySelector(`input[name="design"][value="${mode}"]`).checked = true;
  gainsEnabled();
}

function gainsEnabled() {
  const explicit = designMode() === "gains";
  for (const input of document.querySelectorAll("[data-gain]")) input.disabled = !explicit;
  $("bandwidth_hz").disabled = explicit;
  $("bandwidth_hz-range").disabled = explicit;
}

function touched(id) {
  state.given.add(id);
  rerun();
}

async function loadFile(text, name) {
  const { result } = await call("settings", text);
  clearErrors();
  if (result.error) {
    showError(result.error);
    document.body.dataset.state = "error";
    $("status").textContent = `${name} not loaded`;
    return;
  }
  state.toml = text;
  state.given = new Set();
  $("axis-name").textContent = `from ${name}`;
  fill(result.ok);
  rerun();
}

function wire() {
  // A screen reader reads a field's error with the field.
  for (const id of [...NUMBER_FIELDS, "friction", "path"]) $(id).setAttribute("aria-describedby", `error-${id}`);
  for (const id of NUMBER_FIELDS) {
    $(id).addEventListener("change", () => touched(id));
    const range = $(`${id}-range`);
    if (range) {
      // The slider reruns as it moves; the worker drops the runs it is behind on.
      range.addEventListener("input", () => {
        $(id).value = range.value;
        touched(id);
      });
      $(id).addEventListener("input", () => { range.value = $(id).value; });
    }
  }
  $("friction").addEventListener("change", () => touched("friction"));
  $("path").addEventListener("change", rerun);
  for (const radio of document.querySelectorAll('input[name="design"]')) {
    radio.addEventListener("change", () => { gainsEnabled(); touched("design"); });
  }
  $("methods").addEventListener("change", rerun);
  $("download").addEventListener("click", download);
  $("preset").addEventListener("click", async () => {
    state.toml = null;
    state.given = new Set();
    $("axis-name").textContent = PAPER_AXIS;
    const { result } = await call("settings", "");
    fill(result.ok);
    rerun();
  });
  $("file").addEventListener("change", async () => {
    const file = $("file").files[0];
    if (file) await loadFile(await file.text(), file.name);
    $("file").value = "";
  });
  const drop = $("drop");
  drop.addEventListener("dragover", (event) => { event.preventDefault(); drop.classList.add("over"); });
  drop.addEventListener("dragleave", () => drop.classList.remove("over"));
  drop.addEventListener("drop", async (event) => {
    event.preventDefault();
    drop.classList.remove("over");
    const file = event.dataTransfer.files[0];
    if (file) await loadFile(await file.text(), file.name);
  });
  // The drop zone answers Enter and Space as the file button does.
  drop.addEventListener("keydown", (event) => {
    if (event.key === "Enter" || event.key === " ") {
      event.preventDefault();
      $("file").click();
    }
  });
  window.addEventListener("resize", () => { if (state.response) plots(state.response); });
}

function download() {
  if (!state.response) return;
  const blob = new Blob([state.response.toml], { type: "application/toml" });
  const link = document.createElement("a");
  link.href = URL.createObjectURL(blob);
  link.download = "axis.toml";
  document.body.append(link);
  link.click();
  link.remove();
  URL.revokeObjectURL(link.href);
}

async function start() {
  const { result: models } = await call("friction_models", "");
  for (const { key, name } of models) $("friction").add(new Option(name, key));
  for (const [key, label] of METHODS) {
    const wrapper = document.createElement("label");
    const box = document.createElement("input");
    box.type = "checkbox";
    box.value = key;
    box.checked = key === "pid" || key === "reversed-integral";
    wrapper.append(box, ` ${label}`);
    $("methods").append(wrapper);
  }
  // The paper's settings, as the binding reads them with no file.
  const { result } = await call("settings", "");
  fill(result.ok);
  wire();
  rerun();
}

start().catch((error) => fail(String(error)));
