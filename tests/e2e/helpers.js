'use strict';
// Helpers for the end-to-end tests: a static file server for dist/, the headless Chromium
// launch, waiting for the app's JS API, and a small PNG decoder for screenshot checks.

const fs = require('node:fs');
const fsp = require('node:fs/promises');
const http = require('node:http');
const os = require('node:os');
const path = require('node:path');
const zlib = require('node:zlib');

const ROOT = path.resolve(__dirname, '..', '..');
const DIST = path.resolve(process.env.DOWNHOLE_DIST || path.join(ROOT, 'dist'));
const ARTIFACTS = path.join(__dirname, 'artifacts');
const CHROMIUM = process.env.CHROMIUM_BIN || '/usr/bin/chromium';

// Software rendering (SwiftShader) is slow: about 12 frames/s, and the wasm takes a while to
// compile on a loaded 2-core machine. Every wait is generous.
const APP_START_TIMEOUT_MS = Number(process.env.DOWNHOLE_E2E_START_TIMEOUT_MS || 120_000);

const MIME = {
  '.html': 'text/html; charset=utf-8',
  '.js': 'text/javascript; charset=utf-8',
  '.mjs': 'text/javascript; charset=utf-8',
  '.wasm': 'application/wasm',
  '.css': 'text/css; charset=utf-8',
  '.json': 'application/json; charset=utf-8',
  '.webmanifest': 'application/manifest+json; charset=utf-8',
  '.png': 'image/png',
  '.svg': 'image/svg+xml',
  '.ico': 'image/x-icon',
  '.jpg': 'image/jpeg',
  '.jpeg': 'image/jpeg',
  '.txt': 'text/plain; charset=utf-8',
  '.map': 'application/json; charset=utf-8',
  '.woff2': 'font/woff2',
  '.ttf': 'font/ttf',
};

/** Serve DIST on 127.0.0.1 at a free port. Resolves to { server, url, requests, notFound }. */
async function startServer() {
  if (!fs.existsSync(path.join(DIST, 'index.html'))) {
    throw new Error(`${DIST}/index.html not found: build the web bundle first (trunk build --release)`);
  }
  const requests = [];
  const notFound = [];
  const server = http.createServer(async (req, res) => {
    const urlPath = decodeURIComponent(new URL(req.url, 'http://x').pathname);
    requests.push(urlPath);
    let file = path.normalize(path.join(DIST, urlPath));
    if (!file.startsWith(DIST)) {
      res.writeHead(403).end('forbidden');
      return;
    }
    try {
      let st = await fsp.stat(file);
      if (st.isDirectory()) {
        file = path.join(file, 'index.html');
        st = await fsp.stat(file);
      }
      const type = MIME[path.extname(file).toLowerCase()] || 'application/octet-stream';
      res.writeHead(200, { 'Content-Type': type, 'Content-Length': st.size, 'Cache-Control': 'no-store' });
      if (req.method === 'HEAD') {
        res.end();
      } else {
        fs.createReadStream(file).pipe(res);
      }
    } catch {
      notFound.push(urlPath);
      res.writeHead(404, { 'Content-Type': 'text/plain' }).end('not found');
    }
  });
  await new Promise((resolve, reject) => {
    server.once('error', reject);
    server.listen(0, '127.0.0.1', resolve);
  });
  const { port } = server.address();
  return { server, url: `http://127.0.0.1:${port}/`, requests, notFound };
}

const CHROMIUM_ARGS = [
  '--no-sandbox',
  '--enable-unsafe-swiftshader',
  '--use-angle=swiftshader',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
  '--disable-quic',
  '--no-first-run',
  // Keep timers and rAF running at full speed in every page.
  '--disable-background-timer-throttling',
  '--disable-renderer-backgrounding',
  '--disable-backgrounding-occluded-windows',
];

/**
 * Launch headless Debian Chromium with a fresh user-data-dir, with `extraArgs` after the usual
 * flags (e.g. `--force-renderer-accessibility`). Resolves to { context, userDataDir }.
 */
async function launchBrowser(extraArgs = []) {
  const { chromium } = require('playwright-core');
  if (!fs.existsSync(CHROMIUM)) {
    throw new Error(`${CHROMIUM} not found: install Debian's chromium (bash scripts/install-deps.sh)`);
  }
  const userDataDir = await fsp.mkdtemp(path.join(os.tmpdir(), 'downhole-e2e-chromium-'));
  const context = await chromium.launchPersistentContext(userDataDir, {
    executablePath: CHROMIUM,
    headless: true,
    args: [...CHROMIUM_ARGS, ...extraArgs],
    viewport: { width: 1280, height: 720 },
  });
  return { context, userDataDir };
}

/**
 * Open a page and record everything that goes wrong on it: console errors, page errors
 * (uncaught exceptions, panics), failed requests, appended to `problems` and `log`.
 * Returns { page, problems, log, navigationStart }.
 */
async function openPage(context, url, label, problems = [], log = []) {
  const page = await context.newPage();
  page.on('console', (msg) => {
    const text = `[${label}] console.${msg.type()}: ${msg.text()}`;
    log.push(text);
    if (msg.type() === 'error') problems.push(text);
  });
  page.on('pageerror', (err) => problems.push(`[${label}] pageerror: ${err.stack || err.message || err}`));
  page.on('crash', () => problems.push(`[${label}] page crashed`));
  page.on('requestfailed', (req) => log.push(`[${label}] request failed: ${req.url()} ${req.failure()?.errorText}`));
  const t0 = Date.now();
  await page.goto(url, { waitUntil: 'load', timeout: APP_START_TIMEOUT_MS });
  return { page, problems, log, navigationStart: t0 };
}

/** Read and parse window.downhole.status(). */
async function status(page) {
  const s = await page.evaluate(() => window.downhole.status());
  return JSON.parse(s);
}

/**
 * Wait until window.downhole exists and status().t > 0 (the first frame with the physics
 * running). Returns the milliseconds since navigation started.
 */
async function waitForRunningApp(opened) {
  const { page, navigationStart } = opened;
  try {
    await page.waitForFunction(
      () => {
        if (!window.downhole || typeof window.downhole.status !== 'function') return false;
        try {
          return JSON.parse(window.downhole.status()).t > 0;
        } catch {
          return false;
        }
      },
      null,
      { polling: 50, timeout: APP_START_TIMEOUT_MS },
    );
  } catch (err) {
    const hasApi = await page.evaluate(() => typeof window.downhole).catch(() => 'unknown');
    const body = await page.evaluate(() => document.body && document.body.innerText.slice(0, 500)).catch(() => '');
    throw new Error(
      `the app did not start within ${APP_START_TIMEOUT_MS} ms (typeof window.downhole = ${hasApi}; ` +
        `page text: ${JSON.stringify(body)}; problems: ${JSON.stringify(opened.problems)}): ${err.message}`,
    );
  }
  return Date.now() - navigationStart;
}

/**
 * Wait until the regime map's hooks (window.downhole.map_start / map_status, installed by
 * crates/downhole-app/src/platform/web/js_api.rs with the rest of the JS API) exist.
 */
async function waitForMapApi(page) {
  await page.waitForFunction(() => typeof window.downhole.map_start === 'function', null, {
    polling: 100,
    timeout: 60_000,
  });
}

/** Read and parse window.downhole.map_status(). */
async function mapStatus(page) {
  return JSON.parse(await page.evaluate(() => window.downhole.map_status()));
}

/** Poll status() until pred(status) holds; returns that status or throws with the last one. */
async function waitForStatus(page, pred, what, timeoutMs = 180_000, intervalMs = 250) {
  const deadline = Date.now() + timeoutMs;
  let last;
  while (Date.now() < deadline) {
    last = await status(page);
    if (pred(last)) return last;
    await page.waitForTimeout(intervalMs);
  }
  throw new Error(`timed out after ${timeoutMs} ms waiting for ${what}; last status: ${JSON.stringify(last)}`);
}

async function screenshot(page, name) {
  await fsp.mkdir(ARTIFACTS, { recursive: true });
  const file = path.join(ARTIFACTS, `${name}.png`);
  const buf = await page.screenshot({ path: file });
  return { file, png: decodePng(buf) };
}

// ---- PNG decoding (8-bit greyscale/RGB/RGBA, non-interlaced: what Chromium writes) ----------

function decodePng(buf) {
  const sig = '89504e470d0a1a0a';
  if (buf.subarray(0, 8).toString('hex') !== sig) throw new Error('not a PNG');
  let off = 8;
  let width, height, bitDepth, colorType, interlace;
  const idat = [];
  while (off < buf.length) {
    const len = buf.readUInt32BE(off);
    const type = buf.toString('ascii', off + 4, off + 8);
    const data = buf.subarray(off + 8, off + 8 + len);
    if (type === 'IHDR') {
      width = data.readUInt32BE(0);
      height = data.readUInt32BE(4);
      bitDepth = data[8];
      colorType = data[9];
      interlace = data[12];
    } else if (type === 'IDAT') {
      idat.push(data);
    } else if (type === 'IEND') {
      break;
    }
    off += 12 + len;
  }
  const channels = { 0: 1, 2: 3, 4: 2, 6: 4 }[colorType];
  if (bitDepth !== 8 || !channels || interlace !== 0) {
    throw new Error(`unsupported PNG: bit depth ${bitDepth}, colour type ${colorType}, interlace ${interlace}`);
  }
  const raw = zlib.inflateSync(Buffer.concat(idat));
  const stride = width * channels;
  const out = Buffer.alloc(height * stride);
  for (let y = 0; y < height; y++) {
    const filter = raw[y * (stride + 1)];
    const line = raw.subarray(y * (stride + 1) + 1, (y + 1) * (stride + 1));
    const cur = out.subarray(y * stride, (y + 1) * stride);
    const prev = y > 0 ? out.subarray((y - 1) * stride, y * stride) : null;
    for (let i = 0; i < stride; i++) {
      const a = i >= channels ? cur[i - channels] : 0;
      const b = prev ? prev[i] : 0;
      const c = prev && i >= channels ? prev[i - channels] : 0;
      let v = line[i];
      switch (filter) {
        case 0: break;
        case 1: v += a; break;
        case 2: v += b; break;
        case 3: v += (a + b) >> 1; break;
        case 4: {
          const p = a + b - c;
          const pa = Math.abs(p - a), pb = Math.abs(p - b), pc = Math.abs(p - c);
          v += pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
          break;
        }
        default: throw new Error(`bad PNG filter ${filter}`);
      }
      cur[i] = v & 0xff;
    }
  }
  return { width, height, channels, pixels: out };
}

/** Number of distinct RGB colours in a decoded PNG. */
function distinctColours(img) {
  const seen = new Set();
  const { pixels, channels } = img;
  for (let i = 0; i < pixels.length; i += channels) {
    const r = pixels[i], g = channels >= 3 ? pixels[i + 1] : r, b = channels >= 3 ? pixels[i + 2] : r;
    seen.add((r << 16) | (g << 8) | b);
  }
  return seen.size;
}

/** Fraction of pixels whose RGB differs between two decoded PNGs of the same size. */
function changedFraction(a, b) {
  if (a.width !== b.width || a.height !== b.height || a.channels !== b.channels) return 1;
  const { channels } = a;
  let changed = 0;
  const n = a.pixels.length / channels;
  for (let i = 0; i < a.pixels.length; i += channels) {
    for (let k = 0; k < Math.min(3, channels); k++) {
      if (a.pixels[i + k] !== b.pixels[i + k]) {
        changed++;
        break;
      }
    }
  }
  return changed / n;
}

/** Close a browser from launchBrowser() and delete its profile directory (null is fine). */
async function closeBrowser(browser) {
  if (!browser) return;
  await browser.context.close().catch(() => {});
  fs.rmSync(browser.userDataDir, { recursive: true, force: true });
}

/** Stop a server from startServer() if it is still listening (null is fine). */
async function stopServer(srv) {
  if (!srv || !srv.server.listening) return;
  await new Promise((resolve) => srv.server.close(resolve));
}

/**
 * One server and one Chromium for a whole test file: registers `before` and `after` hooks
 * (node:test's, passed in) and returns `{ srv, browser }`, filled in once `before` has run.
 * `beforeClose` (optional, async) runs in `after` before the browser and server stop;
 * `extraArgs` go to Chromium.
 */
function sharedSession(before, after, beforeClose, extraArgs = []) {
  const session = { srv: null, browser: null };
  before(async () => {
    session.srv = await startServer();
    session.browser = await launchBrowser(extraArgs);
  });
  after(async () => {
    if (beforeClose) await beforeClose();
    await closeBrowser(session.browser);
    await stopServer(session.srv);
  });
  return session;
}

/**
 * The page's whole accessibility tree as Chromium exposes it to assistive technology (CDP
 * `Accessibility.getFullAXTree`; the browser needs `--force-renderer-accessibility`).
 */
async function axTree(page) {
  const cdp = await page.context().newCDPSession(page);
  try {
    const { nodes } = await cdp.send('Accessibility.getFullAXTree');
    return nodes;
  } finally {
    await cdp.detach().catch(() => {});
  }
}

/** Counts of an AX tree: all nodes, those not ignored, and those with a non-empty name. */
function axCounts(nodes) {
  return {
    nodes: nodes.length,
    not_ignored: nodes.filter((n) => !n.ignored).length,
    named: nodes.filter((n) => !n.ignored && n.name && String(n.name.value || '').trim() !== '').length,
  };
}

module.exports = {
  axTree,
  axCounts,
  sharedSession,
  closeBrowser,
  stopServer,
  ARTIFACTS,
  DIST,
  APP_START_TIMEOUT_MS,
  startServer,
  launchBrowser,
  openPage,
  status,
  waitForRunningApp,
  waitForStatus,
  waitForMapApi,
  mapStatus,
  screenshot,
  decodePng,
  distinctColours,
  changedFraction,
};
