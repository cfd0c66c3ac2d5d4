'use strict';
// Measurement tool (not a test): how long the standard regime map (19 × 17 cells of 20 s,
// inclination × rotary speed at the default parameters) takes in headless Chromium. Opens the
// release web bundle, starts the map with window.downhole.map_start() (installed by
// crates/downhole-app/src/platform/web/js_api.rs), polls window.downhole.map_status() until every cell is
// done, and prints JSON: the app's own Start-to-last-cell time (elapsed_s), the wall time
// seen from node (wall_s), the time spent inside the map's slices (compute_s), and the app's
// frames/s and physics milliseconds while the map ran (the UI stays responsive).
// Usage: node tests/e2e/measure_map.js        (serves dist/, or DOWNHOLE_DIST=<dir>)
//        MAP_TIMEOUT_S=900 node tests/e2e/measure_map.js
// Needs the e2e node modules (cd tests/e2e && npm ci) and Debian chromium.

const {
  startServer,
  launchBrowser,
  openPage,
  waitForRunningApp,
  waitForMapApi,
  mapStatus,
  status,
} = require('./helpers');

const TIMEOUT_S = Number(process.env.MAP_TIMEOUT_S || 900);
const round = (v, d = 2) => (Number.isFinite(v) ? Number(v.toFixed(d)) : null);

async function main() {
  const srv = await startServer();
  const { context } = await launchBrowser();
  try {
    const opened = await openPage(context, srv.url, 'map');
    const { page } = opened;
    await waitForRunningApp(opened);
    await waitForMapApi(page);
    const t0 = Date.now();
    await page.evaluate(() => window.downhole.map_start());
    const fps = [];
    const physics = [];
    let last;
    let lastPrint = 0;
    for (;;) {
      await page.waitForTimeout(500);
      last = await mapStatus(page);
      const s = await status(page);
      fps.push(s.fps);
      physics.push(s.physics_ms);
      const wall = (Date.now() - t0) / 1000;
      if (wall - lastPrint > 15) {
        lastPrint = wall;
        console.error(`  ${wall.toFixed(0)} s: ${last.done}/${last.cells} cells, ${s.fps.toFixed(1)} fps`);
      }
      if (last.progress === 1 || wall > TIMEOUT_S) break;
    }
    const wall_s = (Date.now() - t0) / 1000;
    const mean = (xs) => xs.reduce((a, b) => a + b, 0) / Math.max(xs.length, 1);
    const out = {
      map: 'alpha_deg 0:90:5 x rpm 0:160:10, 20 s cells, adaptive rtol 1e-6',
      finished: last.progress === 1,
      cells: last.cells,
      done: last.done,
      elapsed_s: round(last.elapsed_s),
      compute_s: round(last.compute_s),
      workers: last.workers,
      wall_s: round(wall_s),
      fps_while_mapping: round(mean(fps), 1),
      physics_ms_while_mapping: round(mean(physics), 2),
      problems: opened.problems,
    };
    console.log(JSON.stringify(out, null, 2));
  } finally {
    await context.close();
    srv.server.close();
  }
}

main().catch((err) => {
  console.error(err);
  process.exit(1);
});
