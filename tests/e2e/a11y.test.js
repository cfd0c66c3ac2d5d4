'use strict';
// Accessibility of the web app as a screen reader meets it: Chromium with its accessibility
// tree on (--force-renderer-accessibility, this file only), read through CDP
// Accessibility.getFullAXTree. The controls are named sliders, buttons and combo boxes with
// their values and ranges; the state label is text; a mirrored <input> drives the app as
// assistive technology would; the polite live region announces a held state change and stays
// quiet while stick-slip cycles; prefers-contrast: more gives the high-contrast look.
// Run: node --test --test-concurrency=1 tests/e2e/a11y.test.js (after trunk build --release)

const { test, before, after } = require('node:test');
const assert = require('node:assert/strict');
const fsp = require('node:fs/promises');
const path = require('node:path');
const h = require('./helpers');

const TEST_TIMEOUT_MS = 300_000;
const problems = [];
const consoleLog = [];
const counts = {};
let opened = null;
let initial = null; // the status when the app first ran: the default parameters

const session = h.sharedSession(before, after, async () => {
  await fsp.mkdir(h.ARTIFACTS, { recursive: true });
  await fsp.writeFile(path.join(h.ARTIFACTS, 'a11y_counts.json'), JSON.stringify(counts, null, 2) + '\n');
  await fsp.writeFile(path.join(h.ARTIFACTS, 'a11y_console.log'), consoleLog.join('\n') + '\n');
}, ['--force-renderer-accessibility']);

/** The default page, opened once, with a recorder of the live region's announcements. */
async function app() {
  if (!opened) {
    opened = await h.openPage(session.browser.context, session.srv.url, 'a11y', problems, consoleLog);
    await h.waitForRunningApp(opened);
    initial = await h.status(opened.page);
  }
  return opened.page;
}

const role = (n) => n.role && n.role.value;
const name = (n) => (n.name && n.name.value) || '';
const value = (n) => n.value && n.value.value;
const prop = (n, p) => {
  const found = (n.properties || []).find((x) => x.name === p);
  return found ? found.value.value : undefined;
};

/** Poll the AX tree until `pick(nodes)` is truthy; returns its result. */
async function waitForAx(page, pick, what, timeoutMs = 60_000) {
  const deadline = Date.now() + timeoutMs;
  let nodes = [];
  while (Date.now() < deadline) {
    nodes = (await h.axTree(page)).filter((n) => !n.ignored);
    const got = pick(nodes);
    if (got) return got;
    await page.waitForTimeout(500);
  }
  const seen = nodes.filter((n) => name(n)).map((n) => `${role(n)} "${name(n)}"`).slice(0, 80);
  throw new Error(`timed out waiting for ${what}; the tree has: ${seen.join(', ')}`);
}

test('the AX tree has the app in it (counts)', { timeout: TEST_TIMEOUT_MS }, async (t) => {
  const page = await app();
  await waitForAx(page, (ns) => ns.find((n) => role(n) === 'slider'), 'a slider');
  const all = await h.axTree(page);
  Object.assign(counts, h.axCounts(all));
  t.diagnostic(`AX tree: ${JSON.stringify(counts)}`);
  console.log(`AX tree after: ${JSON.stringify(counts)} (before the mirror: 6 nodes, 1 named)`);
  assert.ok(counts.named >= 60, `only ${counts.named} named nodes`);
});

test('the operation sliders are sliders with names, values and ranges', { timeout: TEST_TIMEOUT_MS }, async () => {
  const page = await app();
  const s = await h.status(page);
  for (const [label, min, max, now] of [
    ['Inclination', 0, 90, s.alpha_deg],
    ['WOB', 0, 400, s.wob_kn],
    ['Rotary speed', 0, 300, s.rpm],
  ]) {
    const n = await waitForAx(page, (ns) => ns.find((x) => role(x) === 'slider' && name(x) === label), `slider ${label}`);
    assert.equal(Number(prop(n, 'valuemin')), min, `${label} min`);
    assert.equal(Number(prop(n, 'valuemax')), max, `${label} max`);
    assert.equal(Number(value(n)), now, `${label} value ${JSON.stringify(n.value)}`);
  }
});

test('the time controls, presets, units, map and export are named buttons or combo boxes', { timeout: TEST_TIMEOUT_MS }, async () => {
  const page = await app();
  const nodes = await waitForAx(page, (ns) => (ns.find((n) => name(n) === 'Export') ? ns : null), 'the Export button');
  const controls = (n) => ['button', 'combobox', 'menuitem', 'togglebutton', 'popUpButton'].includes(role(n));
  for (const label of ['Pause', 'Step', 'Reset', 'Preset', 'speed', 'SI', 'Field', 'Map', 'Export', 'Share link']) {
    const n = nodes.find((x) => controls(x) && name(x) === label);
    assert.ok(n, `no button or combo box named "${label}": ${nodes.filter(controls).map(name).join(', ')}`);
  }
  const preset = nodes.find((x) => role(x) === 'combobox' && name(x) === 'Preset');
  assert.ok(preset, 'the preset chooser is a combo box');
});

test('the state label, its explanation and the view summaries are text in the tree', { timeout: TEST_TIMEOUT_MS }, async () => {
  const page = await app();
  const s = await h.status(page);
  const state = await waitForAx(page, (ns) => ns.find((n) => name(n).startsWith('STATE: ')), 'the state label');
  assert.ok(['StaticText', 'generic', 'text'].includes(role(state)), `role ${role(state)}`);
  const nodes = (await h.axTree(page)).filter((n) => !n.ignored);
  for (const start of ['Cross-section looking downhole: ', 'Phase portrait, ', 'Traces over the last ']) {
    const img = nodes.find((n) => role(n) === 'image' && name(n).startsWith(start));
    assert.ok(img, `no image described as "${start}…"`);
  }
  assert.ok(nodes.some((n) => name(n).startsWith('bit: ')), 'the torsional state is text');
  assert.ok(nodes.some((n) => name(n) === 'contact'), 'the metrics are text');
  assert.ok(s.lateral_state.length > 0);
});

test('the notices of a bad URL are text in the tree, with their Dismiss button', { timeout: TEST_TIMEOUT_MS }, async () => {
  const o = await h.openPage(session.browser.context, session.srv.url + '?rpm=abc&bogus=1', 'a11y-notices', problems, consoleLog);
  await h.waitForRunningApp(o);
  const s = await h.status(o.page);
  assert.ok(s.notices.length > 0, 'the URL gives notices');
  const nodes = await waitForAx(o.page, (ns) => (ns.some((n) => name(n) === 'Notice:') ? ns : null), 'the notice banner');
  for (const notice of s.notices) {
    assert.ok(nodes.some((n) => name(n) === notice), `notice not in the tree: ${notice}`);
  }
  assert.ok(nodes.some((n) => role(n) === 'button' && name(n) === 'Dismiss'), 'no Dismiss button');
  await o.page.close();
});

test('a slider set through its mirrored <input> changes the app', { timeout: TEST_TIMEOUT_MS }, async () => {
  const page = await app();
  const found = await page.evaluate(() => {
    const el = document.querySelector('[data-egui-dom-a11y] input[type=range][aria-label="Rotary speed"]');
    if (!el) return false;
    // As assistive technology does: set the value, then the events a user's change fires.
    el.value = '150';
    el.dispatchEvent(new Event('input', { bubbles: true }));
    el.dispatchEvent(new Event('change', { bubbles: true }));
    return true;
  });
  assert.ok(found, 'no mirrored range input named Rotary speed');
  const s = await h.waitForStatus(page, (x) => x.rpm === 150, 'rpm 150 from the mirrored input', 60_000);
  assert.equal(s.rpm, 150);
  const n = await waitForAx(page, (ns) => ns.find((x) => role(x) === 'slider' && name(x) === 'Rotary speed' && Number(value(x)) === 150), 'the slider showing 150');
  assert.ok(n);
  // A mirrored button pressed as a screen reader does (a click on the element) pauses.
  await page.evaluate(() => {
    const b = [...document.querySelectorAll('[data-egui-dom-a11y] button')].find((x) => x.textContent === 'Pause');
    b.click();
  });
  await h.waitForStatus(page, (x) => x.paused, 'paused by the mirrored button', 60_000);
  await page.evaluate(() => window.downhole.play());
  await h.waitForStatus(page, (x) => !x.paused, 'playing again', 60_000);
});

test('the live region announces a held state change and does not chatter through stick-slip', { timeout: TEST_TIMEOUT_MS }, async (t) => {
  const page = await app();
  // Start over in the default case (stick-slip at the bit) and record what is said.
  await page.evaluate((rpm) => {
    window.downhole.set('rpm', rpm);
    window.downhole.reset();
    window.downhole.play();
    window.__said = [];
    const live = document.querySelector('[data-egui-dom-a11y-live]');
    new MutationObserver(() => {
      const s = JSON.parse(window.downhole.status());
      window.__said.push({ text: live.textContent, t: s.t });
    }).observe(live, { childList: true, characterData: true, subtree: true });
  }, initial.rpm);
  const live = await page.evaluate(() => {
    const el = document.querySelector('[data-egui-dom-a11y-live]');
    return el && { live: el.getAttribute('aria-live'), atomic: el.getAttribute('aria-atomic') };
  });
  assert.deepEqual(live, { live: 'polite', atomic: 'true' });
  await h.waitForStatus(page, (x) => x.t < 1 && x.rpm === initial.rpm, 'the reset', 60_000);
  await h.waitForStatus(page, (x) => x.t >= 20, '20 s of simulated time', 240_000);
  const said = await page.evaluate(() => window.__said);
  const s1 = await h.status(page);
  t.diagnostic(`said over 20 s (${s1.lateral_state} / ${s1.torsional_state}): ${JSON.stringify(said)}`);
  console.log(`live region over 20 s of the default case: ${JSON.stringify(said)}`);
  assert.ok(said.length <= 5, `${said.length} announcements in 20 s: ${JSON.stringify(said)}`);
  for (const { text } of said) assert.match(text, /^(State|Bit): /);

  // A change that holds is said: straight down the hole the collar only spins.
  await page.evaluate(() => window.downhole.set('alpha_deg', 0));
  const heard = await page.waitForFunction(
    () => window.__said.some((x) => x.text.includes('State: pure rotation')),
    null, { polling: 250, timeout: 180_000 },
  ).then(() => true, () => false);
  const all = await page.evaluate(() => window.__said);
  assert.ok(heard, `"State: pure rotation" was not announced: ${JSON.stringify(all)}`);
  // Not before it had held for 2 s of simulated time.
  const at = all.find((x) => x.text.includes('State: pure rotation'));
  assert.ok(at.t >= 2, JSON.stringify(at));
});

/** The share of pure black pixels in a screenshot of `page`. */
async function blackShare(page) {
  const { pixels, channels } = h.decodePng(await page.screenshot());
  let black = 0;
  for (let i = 0; i < pixels.length; i += channels) {
    if (pixels[i] === 0 && pixels[i + 1] === 0 && pixels[i + 2] === 0) black++;
  }
  return black / (pixels.length / channels);
}

test('prefers-contrast: more gives the high-contrast look (black panels)', { timeout: TEST_TIMEOUT_MS }, async () => {
  const plain = await blackShare(await app());
  assert.ok(plain < 0.1, `the default look is already ${(100 * plain).toFixed(1)} % black`);
  const page = await session.browser.context.newPage();
  await page.emulateMedia({ contrast: 'more', reducedMotion: 'reduce' });
  page.on('pageerror', (e) => problems.push(`[contrast] page error: ${e.message}`));
  await page.goto(session.srv.url);
  await h.waitForRunningApp({ page, navigationStart: Date.now() });
  await page.waitForTimeout(2000);
  const share = await blackShare(page);
  await page.close();
  assert.ok(share > 0.3, `only ${(100 * share).toFixed(1)} % of the screen is black`);
});

test('after a panic the stopped app leaves the accessibility tree; the message is there', { timeout: TEST_TIMEOUT_MS }, async () => {
  const own = [];
  const o = await h.openPage(session.browser.context, session.srv.url + '?test_hooks=1', 'a11y-panic', own, consoleLog);
  await h.waitForRunningApp(o);
  assert.ok(await o.page.evaluate(() => !!document.querySelector('[data-egui-dom-a11y] button')), 'mirrored first');
  await o.page.evaluate(() => window.downhole.test_panic());
  await o.page.waitForFunction(() => {
    const e = document.getElementById('error_message');
    return e && getComputedStyle(e).display !== 'none';
  }, null, { polling: 250, timeout: 60_000 });
  await o.page.waitForFunction(() => !document.querySelector('[data-egui-dom-a11y]'), null, { polling: 250, timeout: 10_000 });
  const nodes = (await h.axTree(o.page)).filter((n) => !n.ignored);
  assert.ok(!nodes.some((n) => role(n) === 'slider'), 'no slider of the stopped app is left');
  assert.ok(nodes.some((n) => role(n) === 'button' && name(n) === 'Reload'), 'the Reload button is there');
  await o.page.close();
});

test('a lesson is heard: its title, question and choices are in the tree, and a choice is a button', { timeout: TEST_TIMEOUT_MS }, async () => {
  const own = [];
  const o = await h.openPage(session.browser.context, session.srv.url + '?lesson=low_side', 'a11y-lesson', own, consoleLog);
  await h.waitForRunningApp(o);
  const nodes = await waitForAx(o.page, (ns) => (ns.some((n) => name(n) === 'Lesson: Why the collar lies on the low side') ? ns : null), 'the lesson title');
  assert.ok(nodes.some((n) => name(n).startsWith('The well will be turned from vertical to horizontal')), 'the prediction question is text');
  const choice = nodes.find((n) => role(n) === 'button' && name(n) === 'Lying on the low side, rubbing the wall');
  assert.ok(choice, `the choices are buttons: ${nodes.filter((n) => role(n) === 'button').map(name).join(', ')}`);
  assert.ok(nodes.some((n) => role(n) === 'button' && name(n) === 'Close lesson'));
  // Choosing through the mirrored button, as a screen reader would, answers the prediction.
  await o.page.evaluate(() => {
    const b = [...document.querySelectorAll('[data-egui-dom-a11y] button')].find((e) => e.textContent === 'Lying on the low side, rubbing the wall' || e.getAttribute('aria-label') === 'Lying on the low side, rubbing the wall');
    b.click();
  });
  await o.page.waitForFunction(() => JSON.parse(window.downhole.lesson_status()).prediction_given, null, { polling: 250, timeout: 30_000 });
  assert.equal(JSON.parse(await o.page.evaluate(() => window.downhole.lesson_status())).prediction, 1);
  assert.deepEqual(own.filter((p) => /page error|panic|crash/i.test(p)), []);
  await o.page.close();
});

test("the quiz's driller's view is heard without giving the answer away", { timeout: TEST_TIMEOUT_MS }, async () => {
  const own = [];
  // 5 s telemetry frames: the first decision at 19 s of simulated time instead of 64 s (what
  // is checked here, the tree at the decision, does not depend on the frame length).
  const o = await h.openPage(session.browser.context, session.srv.url + '?quiz=12&mwd_frame_s=5', 'a11y-quiz', own, consoleLog);
  await h.waitForRunningApp(o);
  assert.equal(await o.page.evaluate(() => window.downhole.speed(5)), null);
  await o.page.waitForFunction(() => JSON.parse(window.downhole.quiz_status()).stage === 'answering', null, { polling: 250, timeout: 240_000 });
  const nodes = await waitForAx(o.page, (ns) => (ns.some((n) => name(n) === 'stick-slip') ? ns : null), 'the dysfunction choices');
  for (const d of ['no dysfunction', 'stick-slip', 'torsional oscillation', 'forward whirl', 'backward whirl', 'tumbling', 'lateral vibration']) {
    assert.ok(nodes.some((n) => name(n) === d && ['button', 'togglebutton', 'radio', 'option'].includes(role(n))), `the choice "${d}" is a control`);
  }
  assert.ok(nodes.some((n) => role(n) === 'image' && name(n).startsWith('Surface trends over the last ')), 'the trends are described');
  const s = JSON.parse(await o.page.evaluate(() => window.downhole.status()));
  // Nothing downhole is in the tree before the verdict: no state label, no view of the collar.
  assert.ok(!nodes.some((n) => name(n).startsWith('STATE: ') || name(n).startsWith('Cross-section looking downhole')), 'no downhole view in the tree');
  assert.ok(!nodes.some((n) => name(n).includes(s.lateral_state) && name(n).includes('state')), `the lateral state "${s.lateral_state}" is not given away`);
  assert.deepEqual(own.filter((p) => /page error|panic|crash/i.test(p)), []);
  await o.page.close();
});

test('no page errors', () => {
  assert.deepEqual(problems.filter((p) => /page error|panic|crash/i.test(p)), []);
});
