// Omnimod's service worker: after the first visit the page works offline.
//
// web-build.sh copies this file to the root of dist/ (beside index.html, so its scope is the
// whole page) and replaces VERSION with a hash of the build. A new build is therefore a new
// sw.js: the browser installs it, it fills a new cache, and the old cache is deleted when
// it takes over (see 'skip-waiting' below). The files it caches are served cache-first;
// anything else goes to the network as usual.

const VERSION = 'dev';
const CACHE = `omnimod-${VERSION}`;
const FILES = [
    './',
    './index.html',
    './web/loader.js',
    './web/style.css',
    './web/icon.svg',
    './pkg/omnimod.js',
    './pkg/omnimod_bg.wasm',
];

self.addEventListener('install', (event) => {
    event.waitUntil(
        (async () => {
            const cache = await caches.open(CACHE);
            // 'no-cache': revalidate with the server (a 304 when the file is unchanged), so a
            // stale copy in the HTTP cache never lands in a new version's cache.
            await cache.addAll(FILES.map((file) => new Request(file, { cache: 'no-cache' })));
        })(),
    );
});

// A new version waits (the browser's default) while a page of the old one may still be
// loading: taking over then could hand that page the old glue and the new wasm. The loader
// sends 'skip-waiting' once its page has everything it needs, so the next load is the new
// version.
self.addEventListener('message', (event) => {
    if (event.data === 'skip-waiting') {
        self.skipWaiting();
    }
});

self.addEventListener('activate', (event) => {
    event.waitUntil(
        (async () => {
            for (const name of await caches.keys()) {
                if (name.startsWith('omnimod-') && name !== CACHE) {
                    await caches.delete(name);
                }
            }
            await self.clients.claim();
        })(),
    );
});

self.addEventListener('fetch', (event) => {
    const request = event.request;
    if (request.method !== 'GET' || new URL(request.url).origin !== self.location.origin) {
        return;
    }
    event.respondWith(
        (async () => {
            const cache = await caches.open(CACHE);
            // The page itself, with any query (the fragment, where shared links keep their
            // #scenario=..., never reaches a service worker), is the cached index.html.
            const path = new URL(request.url).pathname;
            const scope = new URL(self.registration.scope).pathname;
            const page = request.mode === 'navigate' && (path === scope || path === `${scope}index.html`);
            const hit = page
                ? await cache.match('./index.html', { ignoreSearch: true })
                : await cache.match(request);
            return hit ?? fetch(request);
        })(),
    );
});
