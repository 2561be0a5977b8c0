// The tuning page in a real browser: Debian's Chromium, headless, driven by Playwright. Run by
// run.sh, which serves the page and passes PAGE_URL, CIRCLE (the built `circle` example), OUT
// (the folder for the screenshot and the downloaded file) and CHROMIUM (the browser).
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import { execFileSync } from "node:child_process";
import { mkdirSync, readFileSync, writeFileSync } from "node:fs";
import { join } from "node:path";
import { cpus, loadavg } from "node:os";
import { chromium } from "playwright-core";

const { PAGE_URL, CIRCLE, OUT } = process.env;
const CHROMIUM = process.env.CHROMIUM || "/usr/bin/chromium";
// How long one run may take before the test fails: it only turns a hang into a failure.
const RUN_LIMIT_MS = 60_000;
// Recomputes timed for the report (the 1 s circle under the PID and the reversed integral).
const TIMED_RUNS = 12;

let browser;
let page;
const problems = [];

before(async () => {
  assert.ok(PAGE_URL && CIRCLE && OUT, "run.sh sets PAGE_URL, CIRCLE and OUT");
  mkdirSync(OUT, { recursive: true });
  browser = await chromium.launch({ executablePath: CHROMIUM, args: ["--no-sandbox"] });
  const context = await browser.newContext({ viewport: { width: 1400, height: 1250 }, acceptDownloads: true });
  page = await context.newPage();
  page.on("console", (message) => {
    if (message.type() === "error" || message.type() === "warning") problems.push(`${message.type()}: ${message.text()}`);
  });
  page.on("pageerror", (error) => problems.push(`uncaught: ${error.message}`));
  await page.goto(PAGE_URL);
  await settled(0);
});

after(async () => {
  await browser?.close();
});

// Waits for a run after the `runs`-th to finish; returns the page's state.
async function settled(runs) {
  await page.waitForFunction(
    (r) => Number(document.body.dataset.runs) > r && ["ready", "error"].includes(document.body.dataset.state)
      && !document.body.dataset.pending,
    runs, { timeout: RUN_LIMIT_MS });
  return page.evaluate(() => document.body.dataset.state);
}

const runs = () => page.evaluate(() => Number(document.body.dataset.runs));

// Does `action` and waits for the run it starts.
async function rerun(action) {
  const before = await runs();
  await action();
  return settled(before);
}

// The page's table: {method: [cells]}.
function table() {
  return page.$$eval("#table tbody tr", (rows) => Object.fromEntries(rows.map((row) => [
    row.dataset.method, [...row.querySelectorAll("td.num")].map((td) => td.textContent),
  ])));
}

// The `circle` example's JSON summary with `args`, as the page's table prints it.
function circleTable(args) {
  const summary = JSON.parse(execFileSync(CIRCLE, ["--json", "--out", join(OUT, "circle"), ...args], { encoding: "utf8" }));
  const mm = (x) => (x * 1e3).toFixed(4);
  const row = (r) => [r.max_radial_error_m, r.rms_radial_error_m, r.max_tracking_error_m, r.rms_tracking_error_m].map(mm);
  return {
    pid: row(summary.pid),
    "reversed-integral": row(summary.reversed_integral),
    ratio: [summary.ratio.max.toFixed(2), summary.ratio.rms.toFixed(2)],
  };
}

// Drops a file of `text` named `name` on the drop zone, as a person drags one there.
async function drop(name, text) {
  const transfer = await page.evaluateHandle(([n, t]) => {
    const data = new DataTransfer();
    data.items.add(new File([t], n, { type: "text/plain" }));
    return data;
  }, [name, text]);
  await page.dispatchEvent("#drop", "dragover", { dataTransfer: transfer });
  await page.dispatchEvent("#drop", "drop", { dataTransfer: transfer });
}

test("the page loads and its table is the circle example's", async () => {
  assert.equal(await page.evaluate(() => document.body.dataset.state), "ready");
  assert.deepEqual(await table(), circleTable([]));
});

test("the bandwidth slider (by keyboard) and the friction level rerun it, still the example's", async () => {
  // Ten steps of 0.5 Hz to the right of 20 Hz: the slider is operable from the keyboard.
  await page.focus("#bandwidth_hz-range");
  for (let k = 0; k < 10; k++) await rerun(() => page.keyboard.press("ArrowRight"));
  assert.equal(await page.inputValue("#bandwidth_hz"), "25");
  await rerun(async () => {
    await page.fill("#coulomb_n", "0.6");
    await page.press("#coulomb_n", "Enter");
    await page.locator("#coulomb_n").blur();
  });
  assert.deepEqual(await table(), circleTable(["--bandwidth-hz", "25", "--coulomb", "0.6"]));
});

test("a bad value in a field is named beside it", async () => {
  const state = await rerun(async () => {
    await page.fill("#coulomb_n", "-1");
    await page.locator("#coulomb_n").blur();
  });
  assert.equal(state, "error");
  assert.match(await page.textContent("#error-coulomb_n"), /coulomb/);
  assert.equal(await page.getAttribute("#coulomb_n", "aria-invalid"), "true");
  await rerun(async () => {
    await page.fill("#coulomb_n", "0.6");
    await page.locator("#coulomb_n").blur();
  });
  assert.equal(await page.textContent("#error-coulomb_n"), "");
});

test("a dropped axis.toml with a bad value shows its error naming the key", async () => {
  await drop("bad.toml", "[controller]\nbandwidth_hz = -5.0\n");
  await page.waitForFunction(() => document.getElementById("error-file").textContent !== "");
  const message = await page.textContent("#error-file");
  assert.match(message, /^controller\.bandwidth_hz: /);
});

test("the downloaded axis.toml reads back: the page and the circle example give the same table", async () => {
  const shown = await table();
  const [download] = await Promise.all([page.waitForEvent("download"), page.click("#download")]);
  assert.equal(download.suggestedFilename(), "axis.toml");
  const file = join(OUT, "axis.toml");
  await download.saveAs(file);
  const text = readFileSync(file, "utf8");
  assert.match(text, /^bandwidth_hz = 25\.0 /m);
  assert.match(text, /^coulomb_n = 0\.6 /m);
  assert.deepEqual(circleTable(["--config", file]), shown);
  await rerun(() => drop("axis.toml", text));
  assert.match(await page.textContent("#axis-name"), /axis\.toml/);
  assert.equal(await page.inputValue("#bandwidth_hz"), "25");
  assert.deepEqual(await table(), shown);
});

test("the single axis along moves, with explicit gains and a third method", async () => {
  await rerun(() => page.selectOption("#path", "moves"));
  assert.equal(await page.isHidden("#plot-radial"), true);
  assert.deepEqual(await page.$$eval("#table thead th", (ths) => ths.map((th) => th.textContent)), ["method", "max mm", "rms mm"]);
  await rerun(() => page.check('#methods input[value="dither"]'));
  assert.deepEqual(Object.keys(await table()), ["pid", "reversed-integral", "dither"]);
  // Explicit gains: the fields hold the pole placement's; a negative one is named beside it.
  await rerun(() => page.check('input[name="design"][value="gains"]'));
  assert.equal(await page.isDisabled("#bandwidth_hz"), true);
  await rerun(async () => {
    await page.fill("#ki_a_per_m_s", "-1");
    await page.locator("#ki_a_per_m_s").blur();
  });
  assert.match(await page.textContent("#error-ki_a_per_m_s"), /`ki`/);
  await rerun(async () => {
    await page.fill("#ki_a_per_m_s", "0");
    await page.locator("#ki_a_per_m_s").blur();
  });
  assert.equal(await page.textContent("#error-ki_a_per_m_s"), "");
  await rerun(() => page.check('input[name="design"][value="bandwidth"]'));
  await rerun(() => page.uncheck('#methods input[value="dither"]'));
  await rerun(() => page.selectOption("#path", "circle"));
});

test("the recompute time of the 1 s circle under the PID and the reversed integral", async () => {
  await rerun(() => page.click("#preset"));
  assert.equal(await page.inputValue("#bandwidth_hz"), "20");
  await page.focus("#bandwidth_hz-range");
  const times = [];
  for (let k = 0; k < TIMED_RUNS; k++) {
    await rerun(() => page.keyboard.press(k % 2 ? "ArrowLeft" : "ArrowRight"));
    times.push(await page.evaluate(() => [Number(document.body.dataset.simulationMs), Number(document.body.dataset.roundTripMs)]));
  }
  const median = (xs) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];
  const wasm = times.map((t) => t[0]);
  const total = times.map((t) => t[1]);
  const report = `recompute of the 1 s circle (PID and reversed integral, ${TIMED_RUNS} runs): `
    + `WebAssembly median ${median(wasm).toFixed(1)} ms (min ${Math.min(...wasm).toFixed(1)}), `
    + `with plotting median ${median(total).toFixed(1)} ms (min ${Math.min(...total).toFixed(1)}); goal < 16 ms; `
    + `machine: ${cpus().length} x ${cpus()[0]?.model ?? "unknown CPU"}, load average ${loadavg()[0].toFixed(1)}`;
  console.log(report);
  writeFileSync(join(OUT, "timing.txt"), `${report}\n`);
});

test("the screenshot is saved and the console stayed clean", async () => {
  await page.screenshot({ path: join(OUT, "page.png"), fullPage: true });
  assert.deepEqual(problems, []);
});
