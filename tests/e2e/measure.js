'use strict';
// Measurement tool (not a test): opens the release web bundle in headless Chromium and prints
// the README figures as JSON:
//   - startup: milliseconds from navigation to the first status() with t > 0 (the first frame
//     with the physics running), RUNS times, each in a fresh browser (no cache, no service
//     worker), read in the page with performance.now() (0 = navigation start);
//   - frame: physics and UI milliseconds per frame at 1x speed (the app's own smoothed
//     figures, sampled over a few seconds), frames/s and the real-time factor;
//   - sim_s_per_physics_s: simulated seconds per second of physics time at 1x (not limited by
//     the per-frame budget there), to compare the physics speed of builds.
// Usage: node tests/e2e/measure.js            (serves dist/, or DOWNHOLE_DIST=<dir>)
//        RUNS=5 SAMPLE_S=10 node tests/e2e/measure.js
// Needs the e2e node modules (cd tests/e2e && npm ci) and Debian chromium.

const fs = require('node:fs');
const path = require('node:path');
const zlib = require('node:zlib');
const { DIST, startServer, launchBrowser, status } = require('./helpers');

const RUNS = Number(process.env.RUNS || 3);
const SAMPLE_S = Number(process.env.SAMPLE_S || 8);
const TIMEOUT_MS = Number(process.env.DOWNHOLE_E2E_START_TIMEOUT_MS || 180_000);

// Runs in the page before any of its scripts: poll the JS API on every animation frame and
// note when the simulated time first advances.
function firstRunningFrameProbe() {
  window.__downholeFirst = null;
  const poll = () => {
    try {
      if (window.downhole && typeof window.downhole.status === 'function') {
        const s = JSON.parse(window.downhole.status());
        if (s.t > 0) {
          window.__downholeFirst = { ms: performance.now(), frames: s.frames };
          return;
        }
      }
    } catch {
      // not ready yet
    }
    requestAnimationFrame(poll);
  };
  requestAnimationFrame(poll);
}

const sleep = (ms) => new Promise((r) => setTimeout(r, ms));
const round = (v, d = 2) => (Number.isFinite(v) ? Number(v.toFixed(d)) : null);
const median = (xs) => {
  const s = [...xs].sort((a, b) => a - b);
  const n = s.length;
  return n === 0 ? null : n % 2 ? s[(n - 1) / 2] : 0.5 * (s[n / 2 - 1] + s[n / 2]);
};

async function startup(url) {
  const { context, userDataDir } = await launchBrowser();
  try {
    const page = await context.newPage();
    await page.addInitScript(firstRunningFrameProbe);
    await page.goto(url, { waitUntil: 'load', timeout: TIMEOUT_MS });
    await page.waitForFunction(() => window.__downholeFirst !== null, null, {
      timeout: TIMEOUT_MS,
      polling: 100,
    });
    const first = await page.evaluate(() => window.__downholeFirst);
    const nav = await page.evaluate(() => {
      const e = performance.getEntriesByType('navigation')[0];
      return e ? { dom_content_loaded_ms: e.domContentLoadedEventEnd, load_ms: e.loadEventEnd } : {};
    });
    return { first_running_frame_ms: round(first.ms, 0), ...nav };
  } finally {
    await context.close();
    fs.rmSync(userDataDir, { recursive: true, force: true });
  }
}

/** Sample status() every 250 ms for `seconds`; medians of the app's figures. */
async function sampleFrames(page, seconds) {
  const rows = [];
  const end = Date.now() + seconds * 1000;
  while (Date.now() < end) {
    await sleep(250);
    rows.push(await status(page));
  }
  const pick = (k) => median(rows.map((r) => r[k]).filter((v) => typeof v === 'number'));
  return {
    samples: rows.length,
    physics_ms: round(pick('physics_ms'), 3),
    ui_ms: round(pick('ui_ms'), 3),
    fps: round(pick('fps'), 1),
    realtime_factor: round(pick('realtime_factor'), 3),
    lateral_state: rows.length ? rows[rows.length - 1].lateral_state : null,
  };
}

async function frameFigures(url) {
  const { context, userDataDir } = await launchBrowser();
  try {
    const page = await context.newPage();
    await page.goto(url, { waitUntil: 'load', timeout: TIMEOUT_MS });
    await page.waitForFunction(
      () => window.downhole && JSON.parse(window.downhole.status()).t > 0,
      null,
      { timeout: TIMEOUT_MS, polling: 100 },
    );
    await sleep(3000); // let the smoothed figures settle
    const at1x = await sampleFrames(page, SAMPLE_S);
    // Simulated seconds per second of physics time: (sim s / wall s) / (physics s / wall s).
    // At 1x the physics is not budget-limited, so this compares the speed of builds.
    const physFraction = (at1x.physics_ms * at1x.fps) / 1000;
    at1x.sim_s_per_physics_s = round(at1x.realtime_factor / physFraction, 1);
    return { at1x };
  } finally {
    await context.close();
    fs.rmSync(userDataDir, { recursive: true, force: true });
  }
}

function bundleSizes() {
  const wasm = fs.readdirSync(DIST).filter((f) => f.endsWith('.wasm'));
  return wasm.map((f) => {
    const bytes = fs.readFileSync(path.join(DIST, f));
    const gz = zlib.gzipSync(bytes, { level: 9 }).length;
    return { file: f, raw_mb: round(bytes.length / 1e6, 3), gzip9_mb: round(gz / 1e6, 3) };
  });
}

async function main() {
  const { server, url } = await startServer();
  try {
    const runs = [];
    for (let i = 0; i < RUNS; i++) runs.push(await startup(url));
    const frame = await frameFigures(url);
    const out = {
      dist: DIST,
      chromium: 'headless, SwiftShader WebGL2, 1280x720',
      wasm: bundleSizes(),
      startup_runs: runs,
      first_running_frame_ms_median: median(runs.map((r) => r.first_running_frame_ms)),
      frame_at_1x: frame.at1x,
    };
    console.log(JSON.stringify(out, null, 2));
  } finally {
    server.close();
  }
}

main().catch((e) => {
  console.error(e);
  process.exit(1);
});
