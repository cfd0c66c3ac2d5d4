// Downhole service worker: offline after the first visit.
// The cache name is stamped at every `trunk build` by web/stamp-sw.sh (post_build hook), so
// a new build gets a new cache and the old one is deleted on activation. The name ends with
// the worker's scope: two copies of the app under different paths of one server (say
// /course/y1/downhole/ and /course/y2/downhole/) keep their own caches and delete only their
// own old ones.
const SCOPE = self.registration.scope;
const CACHE = 'downhole-__BUILD_STAMP__ ' + SCOPE;
const ours = (k) => k.startsWith('downhole-') && (k.endsWith(' ' + SCOPE) || !k.includes(' '));
const ASSETS = [__ASSETS__];

self.addEventListener('install', (event) => {
  event.waitUntil(
    caches.open(CACHE).then((cache) => cache.addAll(ASSETS)).then(() => self.skipWaiting())
  );
});

self.addEventListener('activate', (event) => {
  event.waitUntil(
    caches.keys()
      .then((keys) => Promise.all(keys.filter((k) => ours(k) && k !== CACHE)
        .map((k) => caches.delete(k))))
      .then(() => self.clients.claim())
  );
});

self.addEventListener('fetch', (event) => {
  const req = event.request;
  if (req.method !== 'GET' || new URL(req.url).origin !== self.location.origin) return;
  if (req.mode === 'navigate') {
    // The page itself: network first (new builds show up), the cached copy when offline.
    event.respondWith(
      fetch(req).then((resp) => {
        const copy = resp.clone();
        caches.open(CACHE).then((c) => c.put('./index.html', copy));
        return resp;
      }).catch(() => caches.match('./index.html', { ignoreSearch: true }))
    );
    return;
  }
  // Files without a content hash in their name (the map worker's loader, script and wasm,
  // the manifest, the icon) could be a previous build's: network first, the cache offline,
  // so a new app never talks to an old worker.
  if (!/-[0-9a-f]{16}(_bg)?\.(js|wasm)$/.test(new URL(req.url).pathname)) {
    event.respondWith(
      fetch(req).then((resp) => {
        if (resp.ok) {
          const copy = resp.clone();
          caches.open(CACHE).then((c) => c.put(req, copy));
        }
        return resp;
      }).catch(() => caches.match(req, { ignoreSearch: true }))
    );
    return;
  }
  // Hashed assets: cache first.
  event.respondWith(
    caches.match(req, { ignoreSearch: true }).then((hit) => hit || fetch(req).then((resp) => {
      if (resp.ok) {
        const copy = resp.clone();
        caches.open(CACHE).then((c) => c.put(req, copy));
      }
      return resp;
    }))
  );
});
