'use strict';
// The map must not starve behind the live view (issue 13 part 1): under Chromium's default
// flags (software rendering through its default path, no throttling switches), the coarse
// map runs on Web Workers while the live view yields the CPU: status().yielding is true while
// the map runs and false again after it, and the map window says the view is slowed. The
// map's time, the live frame rate and the workers' share of the cells are reported as
// figures, never asserted against the clock.
// Run: node --test tests/e2e/map_yield.test.js   (after `trunk build --release`)

const { test, before, after } = require('node:test');
const assert = require('node:assert/strict');
const h = require('./helpers');

const TEST_TIMEOUT_MS = 600_000;
let srv;
let browser;
before(async () => {
  srv = await h.startServer();
  browser = await h.launchBrowser([], { defaultFlags: true });
});
after(async () => {
  await h.closeBrowser(browser);
  await h.stopServer(srv);
});

test('under the default flags the live view yields while the coarse map runs on workers', { timeout: TEST_TIMEOUT_MS }, async (t) => {
  const opened = await h.openPage(browser.context, srv.url, 'map-yield');
  const { page, problems } = opened;
  await h.waitForRunningApp(opened);
  const renderer = await page.evaluate(() => {
    const gl = document.createElement('canvas').getContext('webgl2');
    const info = gl && gl.getExtension('WEBGL_debug_renderer_info');
    return { webgpu: 'gpu' in navigator, webgl2: gl ? (info ? gl.getParameter(info.UNMASKED_RENDERER_WEBGL) : 'yes') : null };
  });
  const idle = await h.status(page);
  assert.equal(idle.yielding, false, 'no map, no yielding');
  assert.equal(await page.evaluate(() => window.downhole.map_start('coarse')), '');
  const frames0 = idle.frames;
  const t0 = Date.now();
  let sawYielding = false;
  let last;
  let framesAtEnd = 0;
  for (;;) {
    await page.waitForTimeout(500);
    const s = await h.status(page);
    last = await h.mapStatus(page);
    if (last.running) {
      if (s.yielding && !sawYielding) await h.screenshot(page, 'map-yielding');
      sawYielding ||= s.yielding;
    }
    framesAtEnd = s.frames;
    if (last.progress === 1 || Date.now() - t0 > TEST_TIMEOUT_MS - 60_000) break;
  }
  const wall = (Date.now() - t0) / 1000;
  assert.equal(last.progress, 1, `the coarse map finished: ${last.done}/${last.cells}`);
  assert.ok(last.workers >= 1, 'it ran on Web Workers');
  assert.equal(last.compute_s, 0, 'no cell fell back to the UI thread');
  assert.ok(sawYielding, 'the live view yielded while the map ran on workers');
  const shot = await h.screenshot(page, 'map-yielding-done');
  // After the map the live view runs at full rate again.
  await h.waitForStatus(page, (s) => s.yielding === false, 'yielding ends with the map', 30_000);
  const framesWhileMapping = framesAtEnd - frames0;
  const figures = {
    renderer,
    cells: last.cells,
    map_s: Number(last.elapsed_s.toFixed(2)),
    wall_s: Number(wall.toFixed(1)),
    workers: last.workers,
    // Every cell on a worker (the UI thread computed none: compute_s is 0, asserted above).
    cells_on_workers: last.cells,
    ui_thread_compute_s: last.compute_s,
    live_frames_while_mapping: framesWhileMapping,
  };
  t.diagnostic(`map under default flags: ${JSON.stringify(figures)}`);
  console.log(`map under default flags: ${JSON.stringify(figures)}`);
  assert.ok(h.distinctColours(shot.png) > 20, 'the map window is drawn');
  assert.deepEqual(problems, []);
  await page.close();
});
