// The web console's live feed to several pages at once (issue #16, item 5):
// headless Chromium opens PAGES pages of the console (Open MCT, a plot of
// pose x), each page's own WebSocket receives every point of the dictionary,
// and each page counts, in a 1 ms histogram, the age of every point when its
// message has been parsed on the page: page time minus the point's
// timestamp, which is the writer's source timestamp (the same host clock).
// So the figure is writer -> DDS -> server pump (50 Hz) -> WebSocket -> page,
// an upper bound of server-to-page. Each message carries the time the server
// wrote it ("sent"), which splits the age into the server's share (DDS, the
// pump, the page's queue in the server) and the rest (sockets, the browser,
// the page's main thread). The server's CPU comes from /proc/PID/stat over
// the same window. Prints one JSON object.
// usage: node web-pages-bench.mjs URL PAGES SECONDS SERVER_PID CLK_TCK
import { readFileSync } from "node:fs";
import puppeteer from "puppeteer-core";

const [url, pagesArg, secondsArg, serverPid, clkTck] = process.argv.slice(2);
const pages = Number(pagesArg), seconds = Number(secondsArg);
const sleep = (ms) => new Promise((r) => setTimeout(r, ms));
// utime + stime of a process, in seconds (fields 14 and 15 of /proc/PID/stat).
function cpuSeconds(pid) {
  const stat = readFileSync(`/proc/${pid}/stat`, "utf8");
  const f = stat.slice(stat.lastIndexOf(")") + 2).split(" ");
  return (Number(f[11]) + Number(f[12])) / Number(clkTck);
}
function percentile(hist, total, q) {
  let seen = 0;
  for (let ms = 0; ms < hist.length; ++ms) {
    seen += hist[ms];
    if (seen >= q * total) return ms;
  }
  return hist.length;
}

const browser = await puppeteer.launch({
  executablePath: "/usr/bin/chromium", headless: true, timeout: 60000,
  args: ["--no-sandbox", "--disable-gpu", "--disable-background-networking", "--disable-component-update",
    "--disable-sync", "--no-first-run", "--disable-default-apps", "--window-size=1400,900",
    // three pages side by side are all visible to an operator: none is throttled as a background tab
    "--disable-background-timer-throttling", "--disable-renderer-backgrounding", "--disable-backgrounding-occluded-windows"],
});
try {
  const opened = [];
  for (let i = 0; i < pages; ++i) {
    const page = await browser.newPage();
    page.setDefaultNavigationTimeout(60000);
    await page.setViewport({ width: 1400, height: 900 });
    await page.goto(`${url}#/browse/mvip.taxonomy:spacecraft/mvip.taxonomy:telemetry_pose_0_`);
    await page.waitForFunction(() => window.mvip && window.mvip.connection, { timeout: 60000 });
    await page.evaluate(() => {
      const c = window.mvip.connection;
      const bin = (ms) => Math.min(10000, Math.max(0, Math.round(ms)));
      // hist: the point's whole age; server: writer -> the server's write of
      // the message ("sent"); after: the write -> the page; slices: the
      // oldest age in each 5 s of the run; lag: the page's main thread late
      // for a 50 ms timer (its own work or CPU it did not get)
      window.bench = { hist: new Int32Array(10001), server: new Int32Array(10001), after: new Int32Array(10001),
        points: 0, slices: [], t0: Date.now(), lag: 0 };
      const receive = c.receive.bind(c);
      c.receive = (m) => {
        if (m.type === "points") {
          const b = window.bench, now = Date.now(), slice = Math.floor((now - b.t0) / 5000);
          for (const p of m.points) {
            const age = now - p.timestamp;
            ++b.hist[bin(age)];
            ++b.server[bin(m.sent - p.timestamp)];
            b.slices[slice] = Math.max(b.slices[slice] || 0, Math.round(age));
          }
          b.after[bin(now - m.sent)] += m.points.length;
          b.points += m.points.length;
        }
        receive(m);
      };
      let due = Date.now() + 50;
      setInterval(() => { const now = Date.now(); window.bench.lag = Math.max(window.bench.lag, now - due); due = now + 50; }, 50);
    });
    opened.push(page);
    console.error(`web-pages-bench: page ${i + 1} of ${pages} open`);
  }
  await sleep(5000);  // warm-up: Open MCT's first plot requests and layout
  for (const p of opened) {
    await p.evaluate(() => {
      const b = window.bench;
      for (const h of [b.hist, b.server, b.after]) h.fill(0);
      Object.assign(b, { points: 0, slices: [], t0: Date.now(), lag: 0 });
    });
  }
  const cpu0 = cpuSeconds(serverPid), t0 = Date.now();
  await sleep(seconds * 1000);
  const cpu1 = cpuSeconds(serverPid), t1 = Date.now();
  const per = [];
  const all = new Int32Array(10001), server = new Int32Array(10001), after = new Int32Array(10001);
  let total = 0;
  for (const p of opened) {
    const b = await p.evaluate(() => {
      const w = window.bench;
      return { hist: Array.from(w.hist), server: Array.from(w.server), after: Array.from(w.after),
        points: w.points, slices: w.slices, lag: w.lag };
    });
    b.hist.forEach((n, ms) => (all[ms] += n));
    b.server.forEach((n, ms) => (server[ms] += n));
    b.after.forEach((n, ms) => (after[ms] += n));
    total += b.points;
    per.push({ points_per_s: b.points / ((t1 - t0) / 1000), p50_ms: percentile(b.hist, b.points, 0.5),
      p99_ms: percentile(b.hist, b.points, 0.99), max_ms: percentile(b.hist, b.points, 1.0),
      server_p99_ms: percentile(b.server, b.points, 0.99), after_p99_ms: percentile(b.after, b.points, 0.99),
      oldest_per_5s_ms: b.slices, main_thread_late_max_ms: b.lag });
  }
  console.log(JSON.stringify({
    pages, seconds, server_cpu_percent: (100 * (cpu1 - cpu0)) / ((t1 - t0) / 1000),
    p50_ms: percentile(all, total, 0.5), p99_ms: percentile(all, total, 0.99), p999_ms: percentile(all, total, 0.999),
    max_ms: percentile(all, total, 1.0), points: total, per_page: per,
    server_p50_ms: percentile(server, total, 0.5), server_p99_ms: percentile(server, total, 0.99),
    after_p50_ms: percentile(after, total, 0.5), after_p99_ms: percentile(after, total, 0.99),
  }));
} finally {
  await browser.close();
}
