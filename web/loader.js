// Omnimod's page loader (index.html loads it as a module; the page allows no inline script).
//
// 1. Checks that the browser can draw: WebGL2, or WebGPU with an adapter. If it can do
//    neither it says so and does not download the wasm.
// 2. Loads the wasm-bindgen glue and the wasm; the app's `main` (app/src/web.rs) starts
//    eframe on <canvas id="omnimod_canvas">.
// 3. Hides the loading text when the app has drawn its first frame: the app writes a JSON
//    summary into the canvas's `data-state` attribute every frame it draws.
// 4. Registers the service worker (sw.js, beside index.html) so the page works offline
//    after its first load.
//
// The loader's progress is in #omnimod_status's data-phase (loading, starting, running,
// unsupported, failed) and in performance marks named "omnimod:...", for tests.

const CANVAS_ID = 'omnimod_canvas';
// The wasm-bindgen output, relative to this file (web-build.sh puts it in pkg/).
const GLUE = new URL('../pkg/omnimod.js', import.meta.url);
const SERVICE_WORKER = new URL('../sw.js', import.meta.url);
// How long to wait for navigator.gpu.requestAdapter(), which can hang on broken drivers.
const ADAPTER_TIMEOUT_MS = 5000;

const canvas = document.getElementById(CANVAS_ID);
const status = document.getElementById('omnimod_status');
const message = document.getElementById('omnimod_message');

function setPhase(phase, text) {
    performance.mark(`omnimod:${phase}`);
    if (!status || !message) {
        // A page without the status line (not index.html): the console is all there is.
        console.error(`omnimod: ${phase}${text ? `: ${text}` : ''}`);
        return;
    }
    status.dataset.phase = phase;
    if (text !== undefined) {
        message.textContent = text;
    }
    status.hidden = phase === 'running';
}

function fail(text) {
    // A failure after the first frame still has to be seen, so the status comes back.
    setPhase('failed', text);
}

function hasWebGl2() {
    // A throw-away canvas: a context, once made, belongs to its canvas, and the app's canvas
    // must stay free for whichever API eframe picks.
    try {
        const gl = document.createElement('canvas').getContext('webgl2');
        if (!gl) {
            return false;
        }
        gl.getExtension('WEBGL_lose_context')?.loseContext();
        return true;
    } catch {
        return false;
    }
}

async function hasWebGpu() {
    if (!navigator.gpu) {
        return false;
    }
    try {
        const timeout = new Promise((resolve) => setTimeout(() => resolve(null), ADAPTER_TIMEOUT_MS));
        const adapter = await Promise.race([navigator.gpu.requestAdapter(), timeout]);
        return adapter !== null && adapter !== undefined;
    } catch {
        return false;
    }
}

// Resolves when the app has drawn its first frame (its first data-state).
function firstFrame() {
    return new Promise((resolve) => {
        if (canvas.hasAttribute('data-state')) {
            resolve();
            return;
        }
        const observer = new MutationObserver(() => {
            if (canvas.hasAttribute('data-state')) {
                observer.disconnect();
                resolve();
            }
        });
        observer.observe(canvas, { attributes: true, attributeFilter: ['data-state'] });
    });
}

// Called once the app runs, so the page has loaded all it needs from the current worker.
async function registerServiceWorker() {
    if (!('serviceWorker' in navigator) || !window.isSecureContext) {
        return;
    }
    let registration;
    try {
        // Its scope is the folder of index.html. updateViaCache 'none': a new build's sw.js (a
        // new cache version) is seen at the next load, not when the HTTP cache expires.
        registration = await navigator.serviceWorker.register(SERVICE_WORKER, { updateViaCache: 'none' });
    } catch (err) {
        console.warn(`omnimod: offline use is off, the service worker did not register: ${err}`);
        return;
    }
    // A new build's worker waits until told: this page is loaded, so it may take over now and
    // the next load gets the new build whole (sw.js says why it waits). The browser may have
    // found the new build before this page asked, so look at every stage.
    const takeOverWhenInstalled = (worker) => {
        if (!worker) {
            return;
        }
        if (worker.state === 'installed') {
            worker.postMessage('skip-waiting');
            return;
        }
        worker.addEventListener('statechange', () => {
            if (worker.state === 'installed') {
                worker.postMessage('skip-waiting');
            }
        });
    };
    takeOverWhenInstalled(registration.waiting);
    takeOverWhenInstalled(registration.installing);
    registration.addEventListener('updatefound', () => takeOverWhenInstalled(registration.installing));
    // register() does not look for a new sw.js when one is registered, and a reload may not
    // either: ask once per load (one small request; offline it just fails).
    registration.update().catch(() => {});
}

function describe(err) {
    if (err instanceof Error) {
        return `${err.name}: ${err.message}`;
    }
    return String(err);
}

window.addEventListener('error', (event) => {
    fail(`Omnimod stopped with an error:\n${describe(event.error ?? event.message)}\n\nReload the page to start again.`);
});
window.addEventListener('unhandledrejection', (event) => {
    fail(`Omnimod stopped with an error:\n${describe(event.reason)}\n\nReload the page to start again.`);
});

async function main() {
    if (!canvas || !status || !message) {
        throw new Error(`index.html lacks #${CANVAS_ID} or #omnimod_status`);
    }
    const webgl2 = hasWebGl2();
    const webgpu = webgl2 ? null : await hasWebGpu();
    if (!webgl2 && !webgpu) {
        setPhase(
            'unsupported',
            'Omnimod needs WebGPU or WebGL2 to draw, and this browser offers neither.\n' +
                'Try a recent Firefox, Chrome, Edge or Safari, and check that hardware ' +
                'acceleration (the GPU) is switched on in its settings.',
        );
        return;
    }
    setPhase('starting', 'Loading Omnimod…');
    const drawn = firstFrame().then(() => {
        setPhase('running');
        // Keyboard driving (W, A, S, D, Q, E) goes to the canvas.
        canvas.focus();
        registerServiceWorker().catch((err) => console.warn(`omnimod: service worker: ${err}`));
    });
    const glue = await import(GLUE.href);
    // Instantiating runs the app's main, which starts eframe on the canvas.
    await glue.default();
    performance.mark('omnimod:wasm-started');
    await drawn;
}

main().catch((err) => fail(`Omnimod could not start:\n${describe(err)}\n\nReload the page to try again.`));
