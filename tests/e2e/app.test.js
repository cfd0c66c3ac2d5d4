'use strict';
// End-to-end tests of the Downhole web app: the release bundle in dist/ served on 127.0.0.1,
// opened in headless Debian Chromium (WebGL2 on SwiftShader), read through window.downhole.
// Run: node --test tests/e2e/   (after `trunk build --release`; see tests/e2e/README.md)

const { test, before, after } = require('node:test');
const assert = require('node:assert/strict');
const fsp = require('node:fs/promises');
const path = require('node:path');
const h = require('./helpers');

const TEST_TIMEOUT_MS = 300_000;
const STATUS_FIELDS = [
  't', 'alpha_deg', 'wob_kn', 'rpm', 'lateral_state', 'torsional_state', 'motion_phase', 'fps',
  'realtime_factor', 'paused', 'notices', 'frames',
];

const problems = []; // console errors, page errors and crashes from every page
const consoleLog = [];
const timings = {};
const pages = new Map(); // label -> Promise<{ page, problems, log, firstFrameMs }>

const session = h.sharedSession(before, after, async () => {
  await fsp.mkdir(h.ARTIFACTS, { recursive: true });
  await fsp.writeFile(path.join(h.ARTIFACTS, 'console.log'), consoleLog.join('\n') + '\n');
  await fsp.writeFile(path.join(h.ARTIFACTS, 'timings.json'), JSON.stringify(timings, null, 2) + '\n');
});

/** Open `query` once (memoised per label) and wait for the running app. */
function app(label, query = '') {
  if (!pages.has(label)) {
    pages.set(label, (async () => {
      const opened = await h.openPage(session.browser.context, session.srv.url + query, label, problems, consoleLog);
      opened.firstFrameMs = await h.waitForRunningApp(opened);
      timings[`navigation_to_first_running_frame_ms_${label}`] = opened.firstFrameMs;
      return opened;
    })());
  }
  return pages.get(label);
}

async function closePage(label) {
  if (!pages.has(label)) return;
  const opened = await pages.get(label).catch(() => null);
  if (opened) await opened.page.close().catch(() => {});
}

// ---- the default URL ------------------------------------------------------------------------

test('the app starts and the physics runs (time from navigation to the first running frame)', { timeout: TEST_TIMEOUT_MS }, async (t) => {
  const { page, firstFrameMs } = await app('default');
  t.diagnostic(`navigation to first frame with t > 0: ${firstFrameMs} ms`);
  console.log(`navigation to first frame with physics running: ${firstFrameMs} ms`);
  const s = await h.status(page);
  for (const f of STATUS_FIELDS) assert.ok(f in s, `status() lacks "${f}": ${JSON.stringify(s)}`);
  assert.ok(Array.isArray(s.notices), `status().notices is not an array: ${JSON.stringify(s.notices)}`);
  assert.equal(s.notices.length, 0, `the default URL shows notices: ${JSON.stringify(s.notices)}`);
});

test('the canvas is not blank, and the motion changes it far more than the clock does', { timeout: TEST_TIMEOUT_MS }, async () => {
  const { page } = await app('default');
  const canvas = await page.$('canvas');
  assert.ok(canvas, 'no <canvas> in the page');
  const box = await canvas.boundingBox();
  assert.ok(box && box.width >= 300 && box.height >= 200, `canvas too small: ${JSON.stringify(box)}`);
  // Paused, only the clock and the frame figures move: that is the baseline.
  await page.evaluate(() => window.downhole.pause());
  await h.waitForStatus(page, (st) => st.paused, 'paused', 30_000);
  await page.waitForTimeout(1000);
  const p1 = await h.screenshot(page, 'default-paused-1');
  await page.waitForTimeout(3000);
  const p2 = await h.screenshot(page, 'default-paused-2');
  const still = h.changedFraction(p1.png, p2.png);
  await page.evaluate(() => window.downhole.play());
  await h.waitForStatus(page, (st) => !st.paused, 'playing', 30_000);
  const a = await h.screenshot(page, 'default-1');
  const coloursA = h.distinctColours(a.png);
  assert.ok(coloursA > 16, `screenshot has only ${coloursA} distinct colours: blank canvas? (${a.file})`);
  await page.waitForTimeout(3000);
  const b = await h.screenshot(page, 'default-2');
  const changed = h.changedFraction(a.png, b.png);
  console.log(`default screenshot: ${coloursA} colours; ${(changed * 100).toFixed(2)} % of pixels changed in 3 s running, ${(still * 100).toFixed(3)} % paused`);
  // The traces scroll and the collar moves: at least 1 % of the screen, and ten times what the
  // paused screen changes.
  assert.ok(changed > 0.01, `the picture changed only ${(changed * 100).toFixed(3)} % in 3 s running`);
  assert.ok(changed > 10 * still, `running changed ${(changed * 100).toFixed(3)} %, paused ${(still * 100).toFixed(3)} %`);
});

test('simulated time advances', { timeout: TEST_TIMEOUT_MS }, async () => {
  const { page } = await app('default');
  const s0 = await h.status(page);
  await page.waitForTimeout(2000);
  const s1 = await h.status(page);
  assert.equal(s0.paused, false, 'the app starts paused');
  assert.ok(s1.t > s0.t, `t did not advance in 2 s: ${s0.t} -> ${s1.t}`);
  assert.ok(s1.frames > s0.frames, `frames did not advance in 2 s: ${s0.frames} -> ${s1.frames}`);
  timings.default_fps = s1.fps;
  timings.default_realtime_factor = s1.realtime_factor;
  console.log(`t ${s0.t.toFixed(3)} -> ${s1.t.toFixed(3)} s in 2 s wall; fps ${s1.fps}; realtime factor ${s1.realtime_factor}`);
});

test('the default parameters give lateral stick-slip and bit stick-slip once t >= 8 s', { timeout: TEST_TIMEOUT_MS }, async () => {
  // The default case (horizontal, 60 rpm, 100 kN) is MODEL.md's stick-slip case: the collar
  // sticks and slips on the low side, and the bit stops (`downhole run --summary` agrees).
  const { page } = await app('default');
  const s = await h.waitForStatus(page, (st) => st.t >= 8, 't >= 8 s at the default URL');
  console.log(`default at t = ${s.t.toFixed(2)} s: lateral "${s.lateral_state}", torsional "${s.torsional_state}", phase "${s.motion_phase}"`);
  assert.equal(s.lateral_state, 'stick-slip', `default parameters: ${JSON.stringify(s)}`);
  assert.equal(s.torsional_state, 'bit stick-slip', `default parameters: ${JSON.stringify(s)}`);
  await h.screenshot(page, 'default-t8');
});

test("set('rpm', 150) is reflected in status(); set('rpm', 9999) is rejected naming rpm", { timeout: TEST_TIMEOUT_MS }, async () => {
  const { page } = await app('default');
  const ok = await page.evaluate(() => window.downhole.set('rpm', 150));
  assert.equal(ok, null, `set('rpm', 150) returned ${JSON.stringify(ok)}`);
  const s = await h.status(page);
  assert.equal(s.rpm, 150, `status().rpm after set('rpm', 150): ${s.rpm}`);
  const bad = await page.evaluate(() => window.downhole.set('rpm', 9999));
  assert.equal(typeof bad, 'string', `set('rpm', 9999) returned ${JSON.stringify(bad)}, not an error string`);
  assert.match(bad, /rpm/, `the error does not name rpm: ${bad}`);
  const s2 = await h.status(page);
  assert.equal(s2.rpm, 150, `a rejected set changed rpm to ${s2.rpm}`);
  console.log(`set('rpm', 9999) -> ${JSON.stringify(bad)}`);
});

test('pause() stops t, play() resumes it, reset() brings t back near 0', { timeout: TEST_TIMEOUT_MS }, async () => {
  const { page } = await app('default');
  // The API queues commands for the next frame: give a slow (software-rendered) frame time to run.
  await page.evaluate(() => window.downhole.pause());
  await page.waitForTimeout(1500);
  const p0 = await h.status(page);
  assert.equal(p0.paused, true, 'status().paused is not true after pause()');
  await page.waitForTimeout(2000);
  const p1 = await h.status(page);
  assert.equal(p1.t, p0.t, `t moved while paused: ${p0.t} -> ${p1.t}`);
  await page.evaluate(() => window.downhole.play());
  const r = await h.waitForStatus(page, (st) => st.t > p1.t, 't to advance after play()', 30_000);
  assert.equal(r.paused, false, 'status().paused is not false after play()');
  const before = await h.status(page);
  assert.ok(before.t > 1, `t should be well above 0 before reset: ${before.t}`);
  await page.evaluate(() => window.downhole.reset());
  const z = await h.waitForStatus(page, (st) => st.t < 1.0, 't near 0 after reset()', 30_000);
  assert.ok(z.t < before.t, `t after reset(): ${z.t} (before: ${before.t})`);
});

test('the default page ran without closing or crashing', { timeout: TEST_TIMEOUT_MS }, async () => {
  const { page } = await app('default');
  const s = await h.status(page);
  assert.ok(Number.isFinite(s.t));
  await closePage('default');
});

// ---- URL parameters -------------------------------------------------------------------------

test('?alpha_deg=0 gives pure rotation once t >= 6 s', { timeout: TEST_TIMEOUT_MS }, async () => {
  const { page } = await app('vertical', '?alpha_deg=0');
  const s0 = await h.status(page);
  assert.equal(s0.alpha_deg, 0, `alpha_deg from the URL: ${s0.alpha_deg}`);
  const s = await h.waitForStatus(page, (st) => st.t >= 6, 't >= 6 s at ?alpha_deg=0');
  console.log(`alpha_deg=0 at t = ${s.t.toFixed(2)} s: lateral "${s.lateral_state}", torsional "${s.torsional_state}"`);
  await h.screenshot(page, 'vertical-t6');
  assert.equal(s.lateral_state, 'pure rotation', `?alpha_deg=0: ${JSON.stringify(s)}`);
  await closePage('vertical');
});

test('bad URL values (?rpm=abc&bogus=1) show notices naming them and the app keeps running', { timeout: TEST_TIMEOUT_MS }, async () => {
  const { page } = await app('bad-url', '?rpm=abc&bogus=1');
  const s0 = await h.status(page);
  assert.ok(Array.isArray(s0.notices) && s0.notices.length > 0, `no notices: ${JSON.stringify(s0.notices)}`);
  const all = s0.notices.join('\n');
  assert.match(all, /rpm/, `no notice names rpm: ${JSON.stringify(s0.notices)}`);
  assert.match(all, /bogus/, `no notice names bogus: ${JSON.stringify(s0.notices)}`);
  assert.equal(s0.rpm, 60, `a bad rpm must leave the default 60 rpm: ${s0.rpm}`);
  assert.equal(s0.alpha_deg, 90, `alpha_deg must stay at its default: ${s0.alpha_deg}`);
  assert.equal(s0.wob_kn, 100, `wob_kn must stay at its default: ${s0.wob_kn}`);
  const s1 = await h.waitForStatus(page, (st) => st.t > s0.t + 0.5, 't to advance with bad URL values', 60_000);
  console.log(`bad URL: notices ${JSON.stringify(s0.notices)}; rpm used ${s1.rpm}`);
  await h.screenshot(page, 'bad-url');
  await closePage('bad-url');
});

// ---- the address, the Share link and the service worker -------------------------------------

/** Set a slider through its mirrored range input, as assistive technology (or a user) does. */
async function setSlider(page, label, value) {
  return page.evaluate(([l, v]) => {
    const el = document.querySelector(`[data-egui-dom-a11y] input[type=range][aria-label="${l}"]`);
    if (!el) return false;
    el.value = String(v);
    el.dispatchEvent(new Event('input', { bubbles: true }));
    el.dispatchEvent(new Event('change', { bubbles: true }));
    return true;
  }, [label, value]);
}

test('the address follows a slider, and the Share link copies an address that restores it', { timeout: TEST_TIMEOUT_MS }, async () => {
  const { page } = await app('share');
  assert.ok(await setSlider(page, 'Rotary speed', 140), 'no mirrored range input named Rotary speed');
  await h.waitForStatus(page, (st) => st.rpm === 140, 'rpm 140 from the slider', 60_000);
  await page.waitForFunction(() => new URLSearchParams(location.search).get('rpm') === '140', null, { timeout: 60_000 });
  const q = new URLSearchParams(new URL(page.url()).search);
  assert.equal(q.get('rpm'), '140', `address after the slider: ${page.url()}`);
  assert.equal(q.get('alpha_deg'), '90', `the address keeps the other operating values: ${page.url()}`);
  // Share link: the note under the top bar quotes the copied address.
  const clicked = await page.evaluate(() => {
    const b = [...document.querySelectorAll('[data-egui-dom-a11y] button')].find((x) => x.textContent === 'Share link');
    if (!b) return false;
    b.click();
    return true;
  });
  assert.ok(clicked, 'no mirrored button named Share link');
  const note = await page.waitForFunction(() => {
    // The note's own text (its container also holds the close button's text).
    const texts = [...document.querySelectorAll('[data-egui-dom-a11y] *')]
      .map((x) => x.textContent || '').filter((t) => /^copied: /.test(t));
    return texts.length ? texts.reduce((a, b) => (b.length < a.length ? b : a)) : null;
  }, null, { timeout: 60_000 });
  const copied = String(await note.jsonValue()).replace(/^copied: /, '');
  const link = new URL(copied);
  assert.equal(link.origin + link.pathname, session.srv.url, `copied ${copied}`);
  assert.equal(link.searchParams.get('rpm'), '140', `copied ${copied}`);
  await closePage('share');
  const restored = await app('shared-link', link.search);
  const s = await h.status(restored.page);
  assert.equal(s.rpm, 140, `the shared link restores rpm: ${JSON.stringify(s)}`);
  assert.equal(s.notices.length, 0, `the shared link reads without notices: ${JSON.stringify(s.notices)}`);
  await closePage('shared-link');
});

test('the depth slider puts the well in the address, the address restores it, and a case file opened in the page is applied', { timeout: TEST_TIMEOUT_MS }, async () => {
  const { page } = await app('well', '?preset=horizontal');
  // Open the Well section (its header is a mirrored button), then move the depth slider.
  const opened = await page.evaluate(() => {
    const b = [...document.querySelectorAll('[data-egui-dom-a11y] button')].find((x) => x.textContent === 'Well and string');
    if (!b) return false;
    b.click();
    return true;
  });
  assert.ok(opened, 'no mirrored button named Well and string');
  await page.waitForFunction(() => !!document.querySelector('[data-egui-dom-a11y] input[type=range][aria-label="Depth"]'), null, { timeout: 60_000 });
  assert.ok(await setSlider(page, 'Depth', 4500), 'no mirrored range input named Depth');
  const s = await h.waitForStatus(page, (st) => st.well && st.well.depth_m === 4500, 'depth 4500 m from the slider', 60_000);
  assert.ok(s.torsional_period_s > 6 && s.torsional_period_s < 7, `4 500 m swings in about 6.5 s: ${JSON.stringify(s)}`);
  await page.waitForFunction(() => new URLSearchParams(location.search).get('depth_m') === '4500', null, { timeout: 60_000 });
  const q = new URLSearchParams(new URL(page.url()).search);
  assert.equal(q.get('k_tors'), null, `the address carries the well, not the string it gives: ${page.url()}`);
  // The JS API sets a key of the well with the same checks.
  const refused = await page.evaluate(() => window.downhole.set('depth_m', 9000));
  assert.ok(/'depth_m' = 9000.*500 to 8000 m/.test(refused), `set('depth_m', 9000): ${refused}`);
  // The address restores the well.
  const restored = await app('well-restored', new URL(page.url()).search);
  const r = await h.status(restored.page);
  assert.equal(r.well && r.well.depth_m, 4500, `the address restores the well: ${JSON.stringify(r)}`);
  assert.equal(r.notices.length, 0, `read without notices: ${JSON.stringify(r.notices)}`);
  await closePage('well-restored');
  // A case file given to the page's file input (what "Open case…" shows) is applied whole;
  // a bad one is named in a notice and changes nothing.
  const dir = await fsp.mkdtemp(path.join(require('node:os').tmpdir(), 'downhole-case-'));
  const bad = path.join(dir, 'bad.toml');
  await fsp.writeFile(bad, 'rpm = 95\nwob_kn = 900\n');
  await page.setInputFiles('#downhole-case-file', bad);
  const n = await h.waitForStatus(page, (st) => st.notices.some((x) => x.includes("case file 'bad.toml'")), 'the bad file named in a notice', 60_000);
  assert.ok(n.notices.some((x) => x.includes("'wob_kn' = 900")), JSON.stringify(n.notices));
  assert.equal(n.rpm, 60, 'nothing of the bad file was applied');
  const good = path.join(dir, 'deep.toml');
  await fsp.writeFile(good, 'preset = "horizontal"\nrpm = 95\n\n[well]\ndepth_m = 6000\n');
  await page.setInputFiles('#downhole-case-file', good);
  const g = await h.waitForStatus(page, (st) => st.rpm === 95 && st.well && st.well.depth_m === 6000, 'the case file applied', 60_000);
  assert.ok(g.torsional_period_s > 8, JSON.stringify(g));
  // A case file dropped on the canvas is opened the same way.
  await page.evaluate(() => {
    const dt = new DataTransfer();
    dt.items.add(new File(['rpm = 101\n'], 'dropped.toml', { type: 'application/toml' }));
    const c = document.getElementById('the_canvas_id');
    for (const type of ['dragenter', 'dragover', 'drop']) {
      c.dispatchEvent(new DragEvent(type, { dataTransfer: dt, bubbles: true, cancelable: true }));
    }
  });
  const d = await h.waitForStatus(page, (st) => st.rpm === 101, 'the dropped case file applied', 60_000);
  assert.equal(d.well, null, `a file without a well gives the presets' string: ${JSON.stringify(d)}`);
  await closePage('well');
});

test("the service worker's cache name is stamped with this build's content hash", { timeout: TEST_TIMEOUT_MS }, async () => {
  // web/stamp-sw.sh names the cache downhole-<UTC time>-<hash of every other file of the
  // bundle>: a build with other content gets another cache, and the old one is deleted on
  // activation. The hash is recomputed here the same way, over dist/.
  const { execFileSync } = require('node:child_process');
  const text = await (await fetch(`${session.srv.url}sw.js`)).text();
  // The name ends with the worker's scope (web/sw.js), so two copies of the app on one
  // server keep their own caches.
  const m = text.match(/const CACHE = 'downhole-(\d{14})-([0-9a-f]{12}) ' \+ SCOPE;/);
  assert.ok(m, `sw.js has no stamped cache name (placeholder left?): ${text.slice(0, 200)}`);
  const hash = execFileSync('sh', ['-c', 'find . -type f ! -name sw.js | sort | xargs cat | sha256sum | cut -c1-12'], { cwd: h.DIST }).toString().trim();
  assert.equal(m[2], hash, 'the cache name carries the hash of the bundle it caches');
  assert.ok(!text.includes('__ASSETS__') && text.includes('"./index.html"'), 'the asset list is stamped');
});

test('the loading indicator shows until the app runs, then hides', { timeout: TEST_TIMEOUT_MS }, async (t) => {
  // A fresh browser: no service worker yet, so the page itself fetches the wasm (a worker's
  // cached copy would not pass through page.route).
  const fresh = await h.launchBrowser();
  t.after(() => h.closeBrowser(fresh));
  const page = await fresh.context.newPage();
  // Hold the wasm back until the indicator has been seen.
  let release;
  const held = new Promise((r) => { release = r; });
  await page.route(/\.wasm$/, async (route) => { await held; await route.continue(); });
  await page.goto(session.srv.url, { waitUntil: 'domcontentloaded', timeout: h.APP_START_TIMEOUT_MS }).catch(() => {});
  const shown = await page.evaluate(() => {
    const l = document.getElementById('loading');
    return l ? getComputedStyle(l).display !== 'none' && l.textContent.includes('Loading') : null;
  });
  release();
  assert.equal(shown, true, 'the loading indicator is not shown while the app loads');
  await h.waitForRunningApp({ page, navigationStart: Date.now(), problems: [] });
  const hidden = await page.evaluate(() => getComputedStyle(document.getElementById('loading')).display === 'none');
  assert.equal(hidden, true, 'the loading indicator is still shown with the app running');
});

// ---- over the whole run -----------------------------------------------------------------------

test('no console errors, page errors or panics during the run', { timeout: TEST_TIMEOUT_MS }, async () => {
  assert.ok(pages.size > 0, 'no page was opened');
  const unique = [...new Set(problems)];
  const missing = [...new Set(session.srv.notFound)];
  if (missing.length) console.log(`requests answered 404 by the test server: ${missing.join(', ')}`);
  assert.deepEqual(unique, [], `problems seen:\n${unique.join('\n')}` +
    (missing.length ? `\n(404s from the test server: ${missing.join(', ')})` : ''));
});
