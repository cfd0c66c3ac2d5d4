'use strict';
// Offline (issue 3): after the first visit the service worker has cached the bundle, and the
// app starts and runs with the server gone, regime map workers included (issue 4). Same server and Chromium launch as app.test.js.
// Run: node --test tests/e2e/offline.test.js   (after `trunk build --release`)

const { test, after } = require('node:test');
const assert = require('node:assert/strict');
const h = require('./helpers');

let browser;
after(() => h.closeBrowser(browser));

test('after the first visit the app starts and runs without the server', { timeout: 400_000 }, async (t) => {
  const srv = await h.startServer();
  browser = await h.launchBrowser();
  const first = await h.openPage(browser.context, srv.url, 'online');
  await h.waitForRunningApp(first);
  // The service worker takes control and has cached every asset of this build.
  const cached = await first.page.evaluate(async () => {
    const reg = await navigator.serviceWorker.ready;
    for (let i = 0; i < 600 && !navigator.serviceWorker.controller; i++) {
      await new Promise((r) => setTimeout(r, 100));
    }
    const names = (await caches.keys()).filter((k) => k.startsWith('downhole-'));
    const urls = [];
    for (const n of names) {
      for (const req of await (await caches.open(n)).keys()) urls.push(new URL(req.url).pathname);
    }
    return { active: !!reg.active, controlled: !!navigator.serviceWorker.controller, names, urls, scope: reg.scope };
  });
  // The worker's scope is the folder the app is served from (a sub-path with DOWNHOLE_E2E_BASE),
  // and its cache is named for that scope only.
  assert.equal(cached.scope, srv.url, 'the service worker is scoped to the app\'s folder');
  assert.ok(cached.names.every((n) => n.endsWith(` ${srv.url}`)), `cache named for its scope: ${cached.names}`);
  assert.ok(cached.urls.every((u) => u.startsWith(new URL(srv.url).pathname)), `every cached asset is under ${srv.url}`);
  t.diagnostic(`service worker caches ${JSON.stringify(cached.names)}: ${cached.urls.length} entries`);
  assert.ok(cached.active && cached.controlled, `service worker not in control: ${JSON.stringify(cached)}`);
  assert.equal(cached.names.length, 1, 'exactly one cache of this build');
  assert.ok(cached.urls.some((u) => u.endsWith('.wasm')), `the wasm is not cached: ${cached.urls}`);
  assert.ok(cached.urls.some((u) => u.endsWith('.js')), `the JS glue is not cached: ${cached.urls}`);
  await first.page.close();

  // The network goes away: the server stops, nothing answers on its port.
  await new Promise((resolve) => srv.server.close(resolve));
  srv.server.closeAllConnections?.();
  const problems = [];
  const second = await h.openPage(browser.context, `${srv.url}?rpm=80`, 'offline', problems);
  const ms = await h.waitForRunningApp(second);
  const s0 = await h.status(second.page);
  await h.waitForStatus(second.page, (s) => s.t > s0.t + 0.5, 'simulated time advancing offline');
  const s = await h.status(second.page);
  t.diagnostic(`offline start in ${ms} ms; t = ${s.t.toFixed(2)} s, rpm = ${s.rpm}`);
  assert.equal(s.rpm, 80, 'the URL parameters still apply offline');
  // The regime map's Web Workers load from the cache too (a coarse map of 4 s cells).
  assert.equal(await second.page.evaluate(() => window.downhole.map_start('coarse', 4)), '');
  await second.page.waitForFunction(() => JSON.parse(window.downhole.map_status()).progress === 1, null, {
    polling: 250,
    timeout: 120_000,
  });
  const map = await h.mapStatus(second.page);
  t.diagnostic(`offline map: ${map.done} cells in ${map.elapsed_s.toFixed(2)} s on ${map.workers} workers`);
  assert.ok(map.workers >= 1, 'the map ran on Web Workers offline');
  assert.equal(map.compute_s, 0, 'no cell fell back to the UI thread');
  await h.screenshot(second.page, 'offline');
  assert.deepEqual(problems, [], 'no console errors or page errors offline');
});
