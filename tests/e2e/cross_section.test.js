'use strict';
// The cross-section as drawn: in a horizontal well (90°) the collar lies on the low side of
// the hole, in a vertical one (0°) it is centred. The hole is found on the 0° screenshot (its
// wall is the one ring drawn in grey 170, unbroken when nothing touches it) and the same
// layout is used for both. At the middle of the low-side gap that a centred collar leaves,
// the 0° picture shows the hole's background, the 90° one the collar (or the wall force drawn
// there); the middle of the high-side gap is background in both.
// Run: node --test --test-concurrency=1 tests/e2e/cross_section.test.js (after trunk build --release)

const { test, before, after } = require('node:test');
const assert = require('node:assert/strict');
const h = require('./helpers');

const TEST_TIMEOUT_MS = 300_000;
// Default geometry: hole 215.9 mm, collar 165.1 mm: radial clearance 25.4 mm.
const HOLE_R = 0.2159 / 2;
const CLEARANCE = (0.2159 - 0.1651) / 2;
const problems = [];
const session = h.sharedSession(before, after);

const rgb = (img, x, y) => {
  const i = (y * img.width + x) * img.channels;
  return [img.pixels[i], img.pixels[i + 1], img.pixels[i + 2]];
};

/** Mean RGB of the 5 × 5 pixels around (x, y). */
function patch(img, x, y) {
  const sum = [0, 0, 0];
  for (let dy = -2; dy <= 2; dy++) {
    for (let dx = -2; dx <= 2; dx++) {
      const p = rgb(img, Math.round(x) + dx, Math.round(y) + dy);
      for (let k = 0; k < 3; k++) sum[k] += p[k] / 25;
    }
  }
  return sum;
}

const distance = (a, b) => Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);

/** The hole's wall: the largest square-bounded connected set of grey-170 pixels. */
function findHole(img) {
  const { width, height } = img;
  const wall = new Uint8Array(width * height);
  for (let y = 0; y < height; y++) {
    for (let x = 0; x < width; x++) {
      const [r, g, b] = rgb(img, x, y);
      if (Math.abs(r - 170) <= 8 && Math.abs(g - 170) <= 8 && Math.abs(b - 170) <= 8) wall[y * width + x] = 1;
    }
  }
  let best = null;
  const stack = [];
  for (let start = 0; start < wall.length; start++) {
    if (wall[start] !== 1) continue;
    let n = 0, x0 = width, x1 = -1, y0 = height, y1 = -1;
    wall[start] = 2;
    stack.push(start);
    while (stack.length) {
      const i = stack.pop();
      const x = i % width, y = (i - x) / width;
      n++;
      x0 = Math.min(x0, x); x1 = Math.max(x1, x); y0 = Math.min(y0, y); y1 = Math.max(y1, y);
      for (const [dx, dy] of [[1, 0], [-1, 0], [0, 1], [0, -1], [1, 1], [-1, -1], [1, -1], [-1, 1]]) {
        const nx = x + dx, ny = y + dy;
        if (nx < 0 || ny < 0 || nx >= width || ny >= height) continue;
        const j = ny * width + nx;
        if (wall[j] === 1) { wall[j] = 2; stack.push(j); }
      }
    }
    const w = x1 - x0 + 1, hgt = y1 - y0 + 1;
    if (w >= 60 && Math.abs(w - hgt) <= 4 && (!best || n > best.n)) best = { n, x0, x1, y0, y1 };
  }
  if (!best) return null;
  return { cx: (best.x0 + best.x1) / 2, cy: (best.y0 + best.y1) / 2, radius: (best.x1 - best.x0 + 1) / 2 - 1.5 };
}

/** Open `query`, run 3 s of simulated time, pause, and return the screenshot. */
async function pausedShot(query, label) {
  const opened = await h.openPage(session.browser.context, session.srv.url + query, label, problems);
  await h.waitForRunningApp(opened);
  const { page } = opened;
  await h.waitForStatus(page, (s) => s.t >= 3, `t >= 3 s at ${query}`);
  await page.evaluate(() => window.downhole.pause());
  await h.waitForStatus(page, (s) => s.paused, 'paused', 30_000);
  await page.waitForTimeout(1000);
  const shot = await h.screenshot(page, `cross-section-${label}`);
  await page.close();
  return shot.png;
}

test('the collar lies on the low side at 90° and is centred at 0°', { timeout: TEST_TIMEOUT_MS }, async () => {
  const vertical = await pausedShot('?alpha_deg=0', 'alpha0');
  const horizontal = await pausedShot('?alpha_deg=90', 'alpha90');
  const hole = findHole(vertical);
  assert.ok(hole, 'no hole wall (a grey-170 ring) in the 0° picture');
  const gap = (CLEARANCE / HOLE_R) * hole.radius;
  const at = (img) => ({
    low: patch(img, hole.cx, hole.cy + hole.radius - gap / 2),
    high: patch(img, hole.cx, hole.cy - hole.radius + gap / 2),
  });
  const v = at(vertical), z = at(horizontal);
  console.log(`hole at (${hole.cx}, ${hole.cy}), radius ${hole.radius} px, gap ${gap.toFixed(1)} px; ` +
    `0°: low ${v.low.map(Math.round)}, high ${v.high.map(Math.round)}; 90°: low ${z.low.map(Math.round)}, high ${z.high.map(Math.round)}`);
  assert.ok(gap >= 8, `the clearance is drawn ${gap} px wide: too small to sample`);
  assert.ok(distance(v.low, v.high) < 12, 'at 0° the low-side gap is background like the high-side one');
  assert.ok(distance(z.low, z.high) > 30, 'at 90° the collar covers the low-side gap');
  assert.ok(distance(z.low, v.low) > 30, 'the low-side gap differs between 90° and 0°');
  assert.ok(distance(z.high, v.high) < 12, 'the high-side gap is background in both');
  assert.deepEqual(problems.filter((p) => /page error|panic|crash/i.test(p)), []);
});
