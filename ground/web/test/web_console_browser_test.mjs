// The web console in a real browser (Debian's chromium, driven by
// puppeteer-core), against the simulated system on loopback:
//   1. the command panel: LEVITATE then ISOLATE, each seen reaching
//      COMPLETED on the page;
//   2. an Open MCT plot of pose x whose delivered point count grows;
//   3. a limit: the stator shakes at the worst case from 40 s (the shipped
//      descriptor, shake moved), so in ISOLATE |x| passes the console's 1 mm warning: the
//      panel flags it, and Open MCT's limit evaluator for the point says yellow;
//   4. a historical range from the archive mvip-record made meanwhile,
//      served by `mvip-ground serve --archive`, plotted in fixed time.
// A screenshot of each step goes to OUT. Every process is bounded (--run-for,
// --duration) and killed on the way out.
// usage: node web_console_browser_test.mjs BUILD_DIR SOURCE_DIR OUT_DIR DOMAIN
import { execFileSync, spawn } from "node:child_process";
import { mkdirSync, readFileSync, rmSync, writeFileSync } from "node:fs";
import puppeteer from "puppeteer-core";

const [build, source, out, domain] = process.argv.slice(2);
rmSync(out, { recursive: true, force: true });
mkdirSync(out, { recursive: true });
const children = [];
const step = (text) => console.log(`[${new Date().toISOString()}] ${text}`);
// The shipped descriptor with two changes:
// - the worst-case shake from 40 s instead of 20 s: the operator's order is
//   isolate first, then the station may shake (docs/operations.md,
//   "Settled"), and a page slowed by a loaded machine must not turn that
//   into a race with the shake's onset;
// - the plant in lock-step at most at real time, with health's loop-silence
//   bound at 3 s as in every lock-step test: this test is about the console,
//   and this host freezes a thread for 20-100 ms now and then
//   (docs/reliability.md, "Known hazard"), which in real time ends in the
//   plant's 20 ms watchdog (CI, 2026-12-25: 3 s into ISOLATE). Paced so, a
//   stall delays the simulated world instead; the real-time hold beside a
//   busy program is measured by tests/soak/run-soak.sh --stress-cpus.
const descriptor = `${out}/sim-single-host.yaml`;
const shipped = readFileSync(`${source}/deployment/sim-single-host.yaml`, "utf8");
const edits = [
  ['parameters: {pacing: realtime, excitation: "worst-case:x@20"}',
    'parameters: {pacing: lockstep, lockstep-max-speed: 1, excitation: "worst-case:x@40"}'],
  ["{name: health, partition: flight, component: health,",
    "{name: health, partition: flight, components: [{component: health, parameters: {loop-silence-ms: 3000}}],"],
];
let edited = shipped;
for (const [from, to] of edits) {
  if (!edited.includes(from)) throw new Error(`the shipped descriptor no longer has '${from}': update this test`);
  edited = edited.replace(from, to);
}
writeFileSync(descriptor, edited);
// Secured as shipped (docs/security.md): the identities of every process of
// the descriptor, the console's and the recorder's included, are made before
// anything starts, so that the page's server can join before the flight system.
const security = `${out}/security`;
execFileSync(`${build}/deployment/pki/mvip-pki`, ["init", "--dir", security, descriptor, "--domain", domain]);
process.env.MVIP_SECURITY = "on";
process.env.MVIP_SECURITY_DIR = security;

function start(name, exe, args) {
  const child = spawn(exe, args, { stdio: ["ignore", "pipe", "pipe"] });
  child.output = "";
  child.stdout.on("data", (d) => (child.output += d));
  child.stderr.on("data", (d) => (child.output += d));
  child.name = name;
  children.push(child);
  return child;
}
// The URL `mvip-ground serve` prints once it listens.
async function urlOf(server, seconds) {
  for (let i = 0; i < seconds * 10; ++i) {
    const m = server.output.match(/http:\/\/127\.0\.0\.1:\d+\/\?token=[0-9a-f]+/);
    if (m) return m[0];
    if (server.exitCode !== null) break;
    await new Promise((r) => setTimeout(r, 100));
  }
  throw new Error(`${server.name} printed no URL:\n${server.output}`);
}
const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

let browser;
let failed = false;
try {
  // The browser first: its start-up is not what is tested, and the flight
  // processes' SCHED_FIFO loops would only slow it down.
  browser = await puppeteer.launch({
    // Chromium's own start-up takes 1 s on an idle machine and up to ~20 s
    // when the machine is loaded (seen at load 10): the bound is for that.
    executablePath: "/usr/bin/chromium", headless: true, timeout: 60000,
    // Loopback pages only: no background traffic of the browser's own.
    args: ["--no-sandbox", "--disable-gpu", "--disable-background-networking", "--disable-component-update",
      "--disable-sync", "--no-first-run", "--disable-default-apps", "--window-size=1400,900"],
  });
  const dds = ["--dds", "fast", "--domain", domain];
  const live = start("web console", `${build}/ground/console/mvip-ground`, ["serve", ...dds, "--port", "0", "--duration", "100"]);
  const url = await urlOf(live, 20);
  step(`serving ${url}`);

  const page = await browser.newPage();
  page.setDefaultNavigationTimeout(60000);  // Open MCT is 4.5 MB of script to parse
  await page.setViewport({ width: 1400, height: 900 });
  page.on("pageerror", (e) => step(`page error: ${e.message}`));

  // The page boots before the flight system starts, as an operator's would,
  // and then hears it come up.
  await page.goto(`${url}#/browse/mvip.taxonomy:spacecraft/mvip.taxonomy:command-panel`);
  await page.waitForSelector('button[data-command="LEVITATE"]', { timeout: 30000 });
  start("flight system", `${build}/deployment/launcher/mvip-launch`,
    [descriptor, "--domain", domain, "--run-for", "90", "--run-dir", `${out}/run`, "--security-dir", security]);
  start("recorder", `${build}/ground/archive/mvip-record`,
    [...dds, "--topics", "platform_telemetry,mode_state,health_status,command_ack,event", "--duration", "85", "-o", `${out}/recording.mvip`]);
  await page.waitForSelector('.mvip-mode[data-mode="LOCKED"]', { timeout: 30000 });
  // Health accepts LEVITATE once it hears the loop (fault bit 0 clear).
  await page.waitForFunction(() => {
    const h = document.querySelector('tr[data-component="health"]');
    return h && (Number(h.dataset.faults) & 1) === 0;
  }, { timeout: 30000 });
  await page.screenshot({ path: `${out}/1-command-panel.png` });

  for (const command of ["LEVITATE", "ISOLATE"]) {
    await page.click(`button[data-command="${command}"]`);
    await page.waitForSelector(`.mvip-ack[data-command="${command}"][data-stage="COMPLETED"]`, { timeout: 30000 });
    step(`${command} COMPLETED on the page`);
    await page.screenshot({ path: `${out}/2-${command.toLowerCase()}-completed.png` });
  }

  await page.goto(`${url}#/browse/mvip.taxonomy:spacecraft/mvip.taxonomy:telemetry_pose_0_`);
  await page.waitForSelector("canvas", { timeout: 20000 });
  await sleep(1000);
  const delivered = () => page.evaluate(() => window.mvip.connection.delivered["telemetry.pose[0]"] || 0);
  const before = await delivered();
  await sleep(2000);
  const after = await delivered();
  step(`plot of pose x: ${before} -> ${after} points delivered in 2 s`);
  if (after - before < 50) throw new Error(`the plot received ${after - before} points in 2 s (telemetry is 50 Hz)`);
  await page.screenshot({ path: `${out}/3-plot-pose-x.png` });

  await page.goto(`${url}#/browse/mvip.taxonomy:spacecraft/mvip.taxonomy:command-panel`);
  await page.waitForSelector('.mvip-limit[data-quantity="x"]', { timeout: 45000 });
  const flag = await page.$eval('.mvip-limit[data-quantity="x"]', (e) => e.textContent);
  step(`limit flagged on the panel: ${flag}`);
  const evaluated = await page.evaluate(async () => {
    const o = await openmct.objects.get({ namespace: "mvip.taxonomy", key: "telemetry_pose_0_" });
    const evaluator = openmct.telemetry.getLimitEvaluator(o);
    return [0.0005, 0.002, -0.005].map((value) => (evaluator.evaluate({ value }) || { cssClass: "none" }).cssClass);
  });
  step(`Open MCT limit evaluator on pose x 0.5 / 2 / -5 mm: ${evaluated.join(", ")}`);
  if (evaluated[0] !== "none" || !evaluated[1].includes("yellow") || !evaluated[2].includes("red")) {
    throw new Error(`limit evaluator: ${evaluated}`);
  }
  await page.screenshot({ path: `${out}/4-limit-flagged.png` });

  const recorder = children.find((c) => c.name === "recorder");
  recorder.kill("SIGINT");
  await new Promise((r) => (recorder.exitCode !== null ? r() : recorder.on("exit", r)));
  step(`recorder: ${recorder.output.trim().split("\n").pop()}`);
  const replay = start("archive console", `${build}/ground/console/mvip-ground`,
    ["serve", "--archive", `${out}/recording.mvip`, "--port", "0", "--duration", "40"]);
  const archiveUrl = await urlOf(replay, 20);
  const [startMs, endMs] = [Date.now() - 90000, Date.now()];
  // Open MCT reads the time conductor from the query after the hash path.
  const fixed = `?tc.mode=fixed&tc.startBound=${startMs}&tc.endBound=${endMs}&tc.timeSystem=utc`;
  await page.goto(`${archiveUrl.replace(/\?token=.*/, "")}#/browse/mvip.taxonomy:spacecraft/mvip.taxonomy:telemetry_pose_0_${fixed}`);
  await page.waitForFunction(() => (window.mvip.requested["telemetry.pose[0]"] || 0) > 100, { timeout: 20000 });
  const requested = await page.evaluate(() => window.mvip.requested["telemetry.pose[0]"]);
  step(`archive: plot of pose x loaded ${requested} historical points`);
  await sleep(1000);
  await page.screenshot({ path: `${out}/5-archive-plot.png` });
  step("PASS");
} catch (e) {
  failed = true;
  console.error(`FAIL: ${e.message}`);
  for (const c of children) console.error(`---- ${c.name} (exit ${c.exitCode})\n${c.output.slice(-3000)}`);
} finally {
  if (browser) await browser.close();
  for (const c of children) if (c.exitCode === null) c.kill("SIGINT");
  await sleep(500);
  for (const c of children) if (c.exitCode === null) c.kill("SIGKILL");
}
process.exit(failed ? 1 : 0);
