'use strict';
// Embedding (issue 13 part 3): a course page on another origin puts the app in an <iframe>
// and drives it with postMessage through the same calls as window.downhole. The app is served
// under a course server's sub-path (/course/y1/downhole/) on 127.0.0.1; the course page comes
// from http://localhost:B (a second origin, allowed by ?embed=), and a third origin,
// http://localhost:C, embeds it too, without being allowed: its messages are ignored and
// logged. Run: node --test tests/e2e/embed.test.js   (after `trunk build --release`)

const http = require('node:http');
const { test, before, after } = require('node:test');
const assert = require('node:assert/strict');
const h = require('./helpers');

const TEST_TIMEOUT_MS = 300_000;
const APP_BASE = '/course/y1/downhole/';

/** The course page: an iframe whose src is the page's `src` query value, and `callLab(call,
 * ...args)` which posts a request and resolves to the reply (or null after 3 s). */
const COURSE_PAGE = `<!doctype html>
<meta charset="utf-8"><title>Course page</title>
<h1>Week 3: stick-slip</h1>
<iframe id="lab" title="Downhole lab" width="1000" height="620"></iframe>
<script>
  const replies = {};
  let ready = null;
  let nextId = 1;
  window.addEventListener('message', (e) => {
    if (e.data && e.data.downhole === 'ready') ready = { origin: e.origin, calls: e.data.calls };
    if (e.data && e.data.downhole === 'reply') replies[e.data.id] = { origin: e.origin, ...e.data };
  });
  window.labReady = () => ready;
  window.callLab = (call, ...args) => new Promise((resolve) => {
    const id = nextId++;
    document.getElementById('lab').contentWindow.postMessage({ id, call, args }, '*');
    const t0 = Date.now();
    const poll = () => {
      if (replies[id]) resolve(replies[id]);
      else if (Date.now() - t0 > 3000) resolve(null);
      else setTimeout(poll, 50);
    };
    poll();
  });
  document.getElementById('lab').src = new URLSearchParams(location.search).get('src');
</script>`;

/** A server for the course page on a free port; its origin is http://localhost:PORT. */
async function coursePageServer() {
  const server = http.createServer((req, res) => {
    res.writeHead(200, { 'Content-Type': 'text/html; charset=utf-8', 'Cache-Control': 'no-store' });
    res.end(COURSE_PAGE);
  });
  await new Promise((resolve) => server.listen(0, '127.0.0.1', resolve));
  return { server, origin: `http://localhost:${server.address().port}` };
}

let app;
let courseB;
let courseC;
let browser;
before(async () => {
  app = await h.startServer({ base: APP_BASE });
  courseB = await coursePageServer();
  courseC = await coursePageServer();
  browser = await h.launchBrowser();
});
after(async () => {
  await h.closeBrowser(browser);
  await h.stopServer(app);
  for (const c of [courseB, courseC]) if (c) await new Promise((r) => c.server.close(r));
});

/** Open the course page of `course` embedding the app allowed for `allowed` (an origin). */
async function openCoursePage(course, allowed, label, problems, log) {
  const src = `${app.url}?embed=${encodeURIComponent(allowed)}`;
  const opened = await h.openPage(browser.context, `${course.origin}/?src=${encodeURIComponent(src)}`, label, problems, log);
  // The app's frame, once its JS API is there (read directly: the test is not the page).
  const deadline = Date.now() + h.APP_START_TIMEOUT_MS;
  for (;;) {
    const frame = opened.page.frames().find((f) => f.url().startsWith(app.url));
    const up = frame && (await frame.evaluate(() => !!window.downhole && JSON.parse(window.downhole.status()).t > 0).catch(() => false));
    if (up) return { ...opened, frame };
    if (Date.now() > deadline) throw new Error(`the embedded app did not start: ${JSON.stringify(problems)}`);
    await opened.page.waitForTimeout(250);
  }
}

test('a course page on an allowed origin drives the embedded app through postMessage', { timeout: TEST_TIMEOUT_MS }, async () => {
  const problems = [];
  const { page, frame } = await openCoursePage(courseB, courseB.origin, 'course-b', problems);
  const call = (name, ...args) => page.evaluate(([n, a]) => window.callLab(n, ...a), [name, args]);

  // The app tells its parent page it is ready, with the calls it answers.
  await page.waitForFunction(() => window.labReady() !== null, null, { polling: 100, timeout: 60_000 });
  const ready = await page.evaluate(() => window.labReady());
  assert.equal(ready.origin, new URL(app.url).origin, 'the ready message comes from the app');
  for (const c of ['status', 'set', 'pause', 'map_start', 'lessons', 'lesson_start', 'quiz_start', 'quiz_answer']) {
    assert.ok(ready.calls.includes(c), `the bridge offers ${c}: ${ready.calls}`);
  }

  // status() through the bridge is window.downhole's status().
  let r = await call('status');
  assert.ok(r, 'status() was answered');
  assert.equal(r.call, 'status');
  const s = JSON.parse(r.result);
  assert.equal(s.rpm, 60, 'the default rotary speed');
  // set(): accepted, then seen in the app; a bad value gets window.downhole's error text.
  r = await call('set', 'rpm', 150);
  assert.equal(r.result, null, JSON.stringify(r));
  await h.waitForStatus(frame, (x) => x.rpm === 150, 'rpm 150 set through the bridge');
  r = await call('set', 'rpm', 9999);
  assert.match(r.result, /rpm/, 'the error names the parameter');
  assert.equal(r.result, await frame.evaluate(() => window.downhole.set('rpm', 9999)), 'the same text as window.downhole');
  // Calls added for lessons and the quiz work through the bridge with no list of their own.
  r = await call('lessons');
  assert.ok(JSON.parse(r.result).some((l) => l.id === 'low_side'), r.result);
  r = await call('pause');
  assert.equal(r.result, null);
  await h.waitForStatus(frame, (x) => x.paused, 'paused through the bridge');
  // A name that is not a call: an error listing the calls, and the app keeps running.
  r = await call('fly_to_the_moon');
  assert.match(r.error, /'fly_to_the_moon' is not a call of the API \(calls: status, set/);
  // The address keeps the allow-list when the app rewrites it after set() (on a later frame:
  // wait for it).
  await frame.waitForFunction(() => new URL(location.href).searchParams.get('rpm') === '150', null, { polling: 100, timeout: 60_000 })
    .catch(() => {});
  const href = await frame.evaluate(() => location.href);
  assert.equal(new URL(href).searchParams.get('embed'), courseB.origin, href);
  assert.equal(new URL(href).searchParams.get('rpm'), '150', `the address follows set(): ${href}`);
  await h.screenshot(page, 'embedded');
  assert.deepEqual(problems, [], 'no console errors or page errors');
  await page.close();
});

test('a page on an origin not in ?embed= is ignored, and the app logs it', { timeout: TEST_TIMEOUT_MS }, async () => {
  const problems = [];
  const log = [];
  // Course page C embeds the app, which allows only course page B.
  const { page, frame } = await openCoursePage(courseC, courseB.origin, 'course-c', problems, log);
  const call = (name, ...args) => page.evaluate(([n, a]) => window.callLab(n, ...a), [name, args]);
  const before = await h.status(frame);
  assert.equal(await call('set', 'rpm', 30), null, 'no reply to a refused origin');
  assert.equal(await call('status'), null, 'no status either');
  assert.equal(await page.evaluate(() => window.labReady()), null, 'no ready message to a refused parent');
  const after = await h.status(frame);
  assert.equal(after.rpm, before.rpm, 'the refused set() changed nothing');
  const warned = log.filter((l) => l.includes(`ignored a message from ${courseC.origin}`));
  assert.ok(warned.length >= 2, `the app logs each refused message: ${JSON.stringify(log)}`);
  assert.match(warned[0], /not an origin in \?embed= \(http:\/\/localhost:\d+\)/);
  assert.deepEqual(problems, [], 'no console errors or page errors');
  await page.close();
});
