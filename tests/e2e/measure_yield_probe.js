'use strict';
// Probe (not a test): the standard map's time under a flag set, with the live view running or
// paused, and which graphics API the page got. Usage: node measure_yield_probe.js FLAGS PAUSE
// FLAGS: default | swiftshader | default+nogpu ; PAUSE: 0 | 1
const h = require('./helpers');
(async () => {
  const [flags = 'default', pause = '0'] = process.argv.slice(2);
  const extra = flags === 'default+nogpu' ? ['--disable-features=WebGPU', '--disable-webgpu'] : flags === 'default+throttle' ? ['--disable-background-timer-throttling', '--disable-renderer-backgrounding', '--disable-backgrounding-occluded-windows'] : [];
  const srv = await h.startServer();
  const b = await h.launchBrowser(extra, { defaultFlags: flags.startsWith('default') });
  try {
    const o = await h.openPage(b.context, srv.url, 'probe');
    await h.waitForRunningApp(o);
    const api = await o.page.evaluate(async () => {
      let webgpu = false;
      try { webgpu = !!(navigator.gpu && (await navigator.gpu.requestAdapter())); } catch {}
      return { webgpu };
    });
    if (pause === '1') await o.page.evaluate(() => window.downhole.pause());
    await o.page.waitForTimeout(1000);
    const f0 = (await h.status(o.page)).frames;
    await o.page.evaluate(() => window.downhole.map_start());
    for (;;) {
      await o.page.waitForTimeout(500);
      const m = await h.mapStatus(o.page);
      if (m.progress === 1) {
        const f1 = (await h.status(o.page)).frames;
        console.log(JSON.stringify({ flags, pause, ...api, map_s: m.elapsed_s, frames: f1 - f0, workers: m.workers }));
        break;
      }
    }
  } finally {
    await h.closeBrowser(b);
    await h.stopServer(srv);
  }
})();
