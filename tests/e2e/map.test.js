'use strict';
// End-to-end tests of the regime map (issue 4) in headless Chromium: the standard 19 × 17 map
// of 20 s cells computed on Web Workers equals `downhole sweep`, cell for cell (native and
// wasm are bit-identical), while the live simulation keeps running; a map whose workers cannot
// load falls back to the UI thread's frame budget and gives the same cells; bad map_start
// arguments are refused with the key, the value and what is allowed.
// Run: node --test tests/e2e/map.test.js   (after `trunk build --release`)

const { test, before, after } = require('node:test');
const assert = require('node:assert/strict');
const { execFileSync } = require('node:child_process');
const fs = require('node:fs');
const os = require('node:os');
const path = require('node:path');
const h = require('./helpers');

const TEST_TIMEOUT_MS = 600_000;
const ROOT = path.resolve(__dirname, '..', '..');

const session = h.sharedSession(before, after);

/** The CLI's map: `downhole sweep` (debug build, as `cargo test` left it) → lateral states. */
function cliSweep(x, y, duration) {
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'downhole-map-'));
  const out = path.join(dir, 'map.csv');
  try {
    execFileSync(
      'cargo',
      ['run', '-q', '-p', 'downhole-cli', '--', 'sweep', '--x', x, '--y', y, '--duration', String(duration), '--out', out],
      { cwd: ROOT, stdio: ['ignore', 'ignore', 'inherit'] },
    );
    const [header, ...rows] = fs.readFileSync(out, 'utf8').trim().split('\n');
    const col = header.split(',').indexOf('lateral_state');
    return rows.map((r) => r.split(',')[col]);
  } finally {
    fs.rmSync(dir, { recursive: true, force: true });
  }
}

/** Open the app, wait for the map hooks, start a map; poll until done, sampling status(). */
async function runMap(label, args, init) {
  const opened = await h.openPage(session.browser.context, session.srv.url, label);
  if (init) {
    await opened.page.addInitScript(init);
    await opened.page.reload({ waitUntil: 'load' });
  }
  const { page } = opened;
  await h.waitForRunningApp(opened);
  await h.waitForMapApi(page);
  const before = await h.status(page);
  const err = await page.evaluate((a) => window.downhole.map_start(...a), args);
  assert.equal(err, '', 'map_start accepted its arguments');
  const deadline = Date.now() + TEST_TIMEOUT_MS - 60_000;
  let s;
  let maxWorkers = 0;
  for (;;) {
    await page.waitForTimeout(250);
    s = await h.mapStatus(page);
    if (s.progress !== null) maxWorkers = Math.max(maxWorkers, s.workers);
    if (s.progress === 1 || Date.now() > deadline) break;
  }
  const after = await h.status(page);
  return { opened, page, s, maxWorkers, simAdvanced: after.t - before.t };
}

test('the standard map runs on Web Workers and equals downhole sweep cell for cell', { timeout: TEST_TIMEOUT_MS }, async () => {
  const expected = cliSweep('alpha_deg=0:90:5', 'rpm=0:160:10', 20);
  const { opened, page, s, maxWorkers, simAdvanced } = await runMap('map', []);
  assert.equal(s.progress, 1, `the map finished: ${s.done}/${s.cells} cells`);
  assert.equal(s.cells, 19 * 17);
  assert.equal(s.x, 'alpha_deg');
  assert.equal(s.y, 'rpm');
  assert.ok(maxWorkers >= 1, `cells were computed on Web Workers (workers: ${maxWorkers})`);
  const cores = await page.evaluate(() => navigator.hardwareConcurrency);
  assert.equal(maxWorkers, Math.min(Math.max(cores, 1), 8), `one worker per reported core (${cores}), at most 8`);
  assert.equal(s.compute_s, 0, 'no cell was computed on the UI thread');
  console.log(`standard map: ${s.elapsed_s.toFixed(2)} s on ${maxWorkers} workers`);
  // Physics (MODEL.md section 6): vertical = no wall contact (at rest when the drive is
  // stopped); horizontal at the paper's default 60 rpm = stick-slip; at 150 rpm = sliding.
  const at = (alpha, rpm) => s.lateral[(rpm / 10) * s.columns + alpha / 5];
  assert.equal(at(0, 0), 'at rest', 'alpha 0, 0 rpm: nothing turns');
  // At 10 rpm the top drive is still winding the string up against the stuck bit after 20 s
  // (about 27 rad of twist to break the bit free at 1 rad/s): the collar has not turned yet.
  assert.equal(at(0, 10), 'at rest', 'alpha 0, 10 rpm: the bit has not broken free in 20 s');
  for (let rpm = 20; rpm <= 160; rpm += 10) assert.equal(at(0, rpm), 'pure rotation', `alpha 0, ${rpm} rpm`);
  assert.equal(at(90, 60), 'stick-slip');
  assert.equal(at(90, 150), 'sliding');
  // The same map as the CLI's, every cell.
  assert.deepEqual(s.lateral, expected);
  // The live simulation kept running while the map was computed.
  assert.ok(simAdvanced > 0.5, `live simulation advanced ${simAdvanced} s while mapping`);
  const shot = await h.screenshot(page, 'regime-map');
  assert.ok(h.distinctColours(shot.png) > 20, 'the map window is drawn');
  assert.deepEqual(opened.problems, []);
  await page.close();
});

test('without working Web Workers the map is computed on the UI thread, with the same cells', { timeout: TEST_TIMEOUT_MS }, async () => {
  const expected = cliSweep('alpha_deg=0:90:10', 'rpm=0:160:20', 4);
  // Every worker the page starts points at a script that does not exist (404).
  const breakWorkers = () => {
    const RealWorker = window.Worker;
    window.Worker = function (_url, opts) {
      return new RealWorker('./no-such-worker.js', opts);
    };
  };
  const { opened, page, s } = await runMap('map-fallback', ['coarse', 4], breakWorkers);
  assert.equal(s.progress, 1, `the map finished: ${s.done}/${s.cells} cells`);
  assert.equal(s.cells, 10 * 9);
  assert.equal(s.workers, 0, 'no worker survived');
  assert.ok(s.compute_s > 0, 'the cells were computed on the UI thread');
  assert.deepEqual(s.lateral, expected);
  // The failed worker scripts are logged, not errors on the page.
  assert.deepEqual(opened.problems.filter((p) => !/no-such-worker/.test(p)), []);
  await page.close();
});

test('a worker that crashes in the middle of a job: its cell is computed again, the map is the same', { timeout: TEST_TIMEOUT_MS }, async () => {
  const expected = cliSweep('alpha_deg=0:90:10', 'rpm=0:160:20', 4);
  // The first worker the page starts crashes after its third message (READY and two
  // replies): it stops, and an error event reaches the app, as a real crash would.
  const crashFirstWorker = () => {
    const RealWorker = window.Worker;
    let made = 0;
    window.Worker = function (url, opts) {
      const w = new RealWorker(url, opts);
      if (made++ === 0) {
        let seen = 0;
        w.addEventListener('message', () => {
          if (++seen === 3) {
            w.terminate();
            w.dispatchEvent(new ErrorEvent('error', { message: 'simulated crash in the middle of a job' }));
          }
        });
      }
      return w;
    };
  };
  const { opened, page, s, maxWorkers } = await runMap('map-crash', ['coarse', 4], crashFirstWorker);
  assert.equal(s.progress, 1, `the map finished: ${s.done}/${s.cells} cells`);
  assert.ok(maxWorkers >= 1, `workers at the start (${maxWorkers})`);
  assert.equal(s.workers, maxWorkers - 1, 'the crashed worker was dropped, the others kept');
  assert.deepEqual(s.lateral, expected, 'every cell, the crashed one included, as the CLI has it');
  assert.deepEqual(opened.problems.filter((p) => !/simulated crash/.test(p)), []);
  await page.close();
});

test('map_start refuses bad arguments, naming the key, the value and what is allowed', { timeout: TEST_TIMEOUT_MS }, async () => {
  const opened = await h.openPage(session.browser.context, session.srv.url, 'map-args');
  const { page } = opened;
  await h.waitForRunningApp(opened);
  await h.waitForMapApi(page);
  const start = (...a) => page.evaluate((a) => window.downhole.map_start(...a), a);
  assert.equal(await start('huge'), "map resolution 'huge' is not one of coarse, standard, fine");
  assert.equal(await start('coarse', 7), 'map cell_s = 7 s is not one of 4, 10, 20, 30, 60 s');
  assert.equal(await start('coarse', 'ten'), 'map cell_s must be a number of seconds');
  assert.match(await start('coarse', 4, 'depth'), /map axes 'depth' is not one of alpha_rpm, wob_rpm/);
  await page.waitForTimeout(1000);
  assert.deepEqual(await h.mapStatus(page), { progress: null }, 'no map was started');
  assert.equal((await h.status(page)).t > 0, true, 'the app keeps running');
  assert.deepEqual(opened.problems, []);
  await page.close();
});
