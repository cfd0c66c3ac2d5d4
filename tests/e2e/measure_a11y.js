'use strict';
// Print the accessibility tree counts of the bundle in DOWNHOLE_DIST (default dist/): all AX
// nodes, those not ignored, those named, measured with CDP Accessibility.getFullAXTree once
// the app runs. Compare two bundles: DOWNHOLE_DIST=/path/to/other/dist node measure_a11y.js

const { DIST, startServer, launchBrowser, closeBrowser, stopServer, openPage, waitForRunningApp, axTree, axCounts } =
  require('./helpers');

(async () => {
  const srv = await startServer();
  const browser = await launchBrowser(['--force-renderer-accessibility']);
  try {
    const opened = await openPage(browser.context, srv.url, 'measure');
    await waitForRunningApp(opened);
    await opened.page.waitForTimeout(3000);
    const counts = axCounts(await axTree(opened.page));
    console.log(JSON.stringify({ dist: DIST, ...counts }));
  } finally {
    await closeBrowser(browser);
    await stopServer(srv);
  }
})().catch((e) => {
  console.error(e);
  process.exit(1);
});
