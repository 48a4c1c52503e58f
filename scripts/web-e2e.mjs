// The browser end-to-end test of the web version: the built page (dist/, scripts/web-build.sh)
// served on 127.0.0.1, in headless Chromium (Debian's /usr/bin/chromium, driven by
// playwright-core), once on WebGL2 (SwiftShader) and once on WebGPU (SwiftShader's Vulkan).
//
//   node scripts/web-e2e.mjs [--backend webgl2|webgpu|all] [--dist DIR] [--out DIR] [--bench N] [--bench-contact N]
//                            [--only walkthrough|scorm|multibody]
//
// --bench N runs no checks: it loads the page N times on each backend, each time in a fresh
// profile (no HTTP cache, no service worker), and reports the time from navigation start to
// the app's first state (its first drawn frame), into OUT/bench.json (BENCHMARKS.md).
//
// It starts and stops its own server (scripts/web-serve.py on a free port). Checks, on each
// backend:
//   - the page loads and draws with no console errors and no page errors, the wasm is served
//     as application/wasm, the loading text goes away;
//   - the canvas is not blank (a screenshot with many colours and contrast);
//   - holding W for a second drives the robot forward: the picture changes and the state's
//     pose x grows;
//   - the state's shared link opens, in a fresh browser profile, the same modules; so does a
//     link made here with another chain;
//   - a damaged link (#scenario=!!!) still starts the app, with the default modules and the
//     state's `error` set;
//   - after the first visit the page starts with the server stopped (the service worker).
// And once, on WebGL2: the multibody model picked in the physics panel and a preset played
// (scripts/web-multibody.mjs: the state's model, real-time ratio and battery energy); the SCORM package of a set in a stand-in LMS (scripts/web-scorm.mjs:
// scorm-again's API, the score, status and suspend data it is told, a resumed session); a new build on the server while the old one is cached is picked up
// whole (the old build at the next load, the new one at the load after, no errors); and a
// browser with neither WebGPU nor WebGL2 gets the message and no wasm download.
//
// The app's state is the JSON the app writes into the canvas's data-state attribute every
// frame it draws: {"frame", "modules", "rank", "kind", "wheels", "model", "realtime" (simulated over wall time, 1
// when keeping up), "energy" (J, null in the kinematic model), "pose": [x_mm, y_mm, theta], "link": "#scenario=...",
// "error": null | "..."}. Screenshots and timings go to target/web-e2e/.

import { spawn } from 'node:child_process';
import { cpSync, existsSync, mkdirSync, mkdtempSync, readFileSync, readdirSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { inflateRawSync, inflateSync } from 'node:zlib';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';
import { runMultibody } from './web-multibody.mjs';
import { runScorm } from './web-scorm.mjs';
import { runWalkthrough } from './web-walkthrough.mjs';

const root = resolve(dirname(fileURLToPath(import.meta.url)), '..');

const args = parseArgs(process.argv.slice(2));
const DIST = resolve(root, args.dist ?? 'dist');
const OUT = resolve(root, args.out ?? 'target/web-e2e');
const BACKENDS = args.backend === undefined || args.backend === 'all' ? ['webgl2', 'webgpu'] : [args.backend];
const CHROMIUM = process.env.CHROMIUM ?? '/usr/bin/chromium';
// The wasm is large and SwiftShader is slow: the first frame can take a while.
const FIRST_FRAME_TIMEOUT_MS = 60_000;
// The whole run, the multibody model and the SCORM session in a stand-in LMS included (about 13
// minutes on a busy 2-core machine); a hung browser must not hang CI.
const TOTAL_TIMEOUT_MS = 16 * 60_000;
const VIEWPORT = { width: 1280, height: 800 };

// Flags from shared/spec/PLATFORM.md. The network is closed, so nothing phones home.
const COMMON_FLAGS = [
    '--no-sandbox',
    '--disable-quic',
    '--no-first-run',
    '--disable-background-networking',
    '--disable-component-update',
    '--disable-sync',
];
const FLAGS = {
    // eframe asks for WebGPU first, finds no adapter, and falls back to WebGL2 on ANGLE/SwiftShader.
    webgl2: ['--disable-gpu', '--enable-unsafe-swiftshader'],
    // Exactly this set; others render a blank page while wgpu claims WebGPU.
    webgpu: [
        '--enable-unsafe-webgpu',
        '--enable-features=Vulkan',
        '--use-angle=vulkan',
        '--use-vulkan=swiftshader',
        '--enable-unsafe-swiftshader',
    ],
    // Neither WebGL nor a WebGPU adapter: the page's "cannot draw" message.
    none: ['--disable-gpu', '--disable-3d-apis', '--disable-features=WebGPU,Vulkan'],
};

function parseArgs(argv) {
    const out = {};
    for (let i = 0; i < argv.length; i++) {
        const name = argv[i].replace(/^--/, '');
        if (!['backend', 'dist', 'out', 'bench', 'bench-contact', 'only'].includes(name) || i + 1 >= argv.length) {
            console.error(`web-e2e: unknown or incomplete argument ${argv[i]}`);
            process.exit(2);
        }
        out[name] = argv[++i];
    }
    if (out.bench !== undefined && !(Number.parseInt(out.bench, 10) > 0)) {
        console.error(`web-e2e: --bench takes a number of page loads, not ${out.bench}`);
        process.exit(2);
    }
    if (out.backend !== undefined && !['webgl2', 'webgpu', 'all'].includes(out.backend)) {
        console.error(`web-e2e: --backend is webgl2, webgpu or all, not ${out.backend}`);
        process.exit(2);
    }
    return out;
}

// ---------------------------------------------------------------------------------------------
// Checks and reporting

const failures = [];
const timings = {};

function check(ok, what, detail = '') {
    if (ok) {
        console.log(`  ok    ${what}`);
    } else {
        console.log(`  FAIL  ${what}${detail ? `: ${detail}` : ''}`);
        failures.push(what);
    }
    return ok;
}

class Abort extends Error {}

// A check the rest of a run depends on.
function must(ok, what, detail = '') {
    if (!check(ok, what, detail)) {
        throw new Abort(what);
    }
}

// ---------------------------------------------------------------------------------------------
// PNG screenshots: decoding (8-bit RGB or RGBA, not interlaced, what Chromium writes) and statistics

function decodePng(buffer) {
    const signature = '89504e470d0a1a0a';
    if (buffer.subarray(0, 8).toString('hex') !== signature) {
        throw new Error('not a PNG');
    }
    let offset = 8;
    let width = 0;
    let height = 0;
    let channels = 0;
    const idat = [];
    while (offset < buffer.length) {
        const length = buffer.readUInt32BE(offset);
        const type = buffer.toString('latin1', offset + 4, offset + 8);
        const data = buffer.subarray(offset + 8, offset + 8 + length);
        if (type === 'IHDR') {
            width = data.readUInt32BE(0);
            height = data.readUInt32BE(4);
            const [depth, colour, , , interlace] = data.subarray(8, 13);
            channels = { 2: 3, 6: 4 }[colour];
            if (depth !== 8 || channels === undefined || interlace !== 0) {
                throw new Error(`unsupported PNG: depth ${depth}, colour type ${colour}, interlace ${interlace}`);
            }
        } else if (type === 'IDAT') {
            idat.push(data);
        } else if (type === 'IEND') {
            break;
        }
        offset += 12 + length;
    }
    const raw = inflateSync(Buffer.concat(idat));
    const stride = width * channels;
    const pixels = Buffer.alloc(height * stride);
    for (let y = 0; y < height; y++) {
        const filter = raw[y * (stride + 1)];
        const line = raw.subarray(y * (stride + 1) + 1, (y + 1) * (stride + 1));
        const out = pixels.subarray(y * stride, (y + 1) * stride);
        const prev = y > 0 ? pixels.subarray((y - 1) * stride, y * stride) : Buffer.alloc(stride);
        for (let x = 0; x < stride; x++) {
            const a = x >= channels ? out[x - channels] : 0;
            const b = prev[x];
            const c = x >= channels ? prev[x - channels] : 0;
            let v = line[x];
            if (filter === 1) v += a;
            else if (filter === 2) v += b;
            else if (filter === 3) v += (a + b) >> 1;
            else if (filter === 4) {
                const p = a + b - c;
                const pa = Math.abs(p - a);
                const pb = Math.abs(p - b);
                const pc = Math.abs(p - c);
                v += pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
            } else if (filter !== 0) throw new Error(`bad PNG filter ${filter}`);
            out[x] = v & 0xff;
        }
    }
    return { width, height, channels, pixels };
}

// How varied a picture is: distinct colours (to 5 bits a channel) and the spread of grey (0..1).
function pictureStats(png) {
    const { pixels, channels } = png;
    const colours = new Set();
    let sum = 0;
    let sumSq = 0;
    const n = pixels.length / channels;
    for (let i = 0; i < pixels.length; i += channels) {
        const r = pixels[i];
        const g = pixels[i + 1];
        const b = pixels[i + 2];
        colours.add(((r >> 3) << 10) | ((g >> 3) << 5) | (b >> 3));
        const grey = (0.299 * r + 0.587 * g + 0.114 * b) / 255;
        sum += grey;
        sumSq += grey * grey;
    }
    const mean = sum / n;
    return { colours: colours.size, greyStdDev: Math.sqrt(Math.max(0, sumSq / n - mean * mean)) };
}

// The share of pixels that differ by more than a little between two pictures of one size.
function changedShare(a, b) {
    if (a.width !== b.width || a.height !== b.height) {
        return 1;
    }
    let changed = 0;
    const n = a.width * a.height;
    for (let i = 0; i < n; i++) {
        const ia = i * a.channels;
        const ib = i * b.channels;
        const d =
            Math.abs(a.pixels[ia] - b.pixels[ib]) +
            Math.abs(a.pixels[ia + 1] - b.pixels[ib + 1]) +
            Math.abs(a.pixels[ia + 2] - b.pixels[ib + 2]);
        if (d > 24) changed++;
    }
    return changed / n;
}

function notBlank(stats) {
    // A drawn UI has text, panels and a scene; a blank canvas is one or two flat colours.
    return stats.colours >= 32 && stats.greyStdDev > 0.03;
}

async function screenshot(page, name) {
    const path = join(OUT, `${name}.png`);
    const buffer = await page.screenshot({ path });
    const png = decodePng(buffer);
    const stats = pictureStats(png);
    return { path, png, stats };
}

// ---------------------------------------------------------------------------------------------
// The server

async function startServer(dir = DIST) {
    const server = spawn('python3', [join(root, 'scripts/web-serve.py'), '--dir', dir, '--port', '0', '--quiet'], {
        stdio: ['ignore', 'pipe', 'pipe'],
    });
    let log = '';
    server.stderr.on('data', (d) => (log += d));
    const url = await new Promise((resolveUrl, reject) => {
        const timer = setTimeout(() => reject(new Error(`the server did not start: ${log}`)), 15_000);
        let out = '';
        server.stdout.on('data', (d) => {
            out += d;
            const m = out.match(/serving (http:\/\/127\.0\.0\.1:\d+\/)/);
            if (m) {
                clearTimeout(timer);
                resolveUrl(m[1]);
            }
        });
        server.on('exit', (code) => {
            clearTimeout(timer);
            reject(new Error(`the server exited with ${code}: ${log}`));
        });
    });
    const stop = async () => {
        if (server.exitCode !== null || server.signalCode !== null) {
            return;
        }
        const exited = new Promise((r) => server.once('exit', r));
        server.kill('SIGTERM');
        await exited;
    };
    return { url, stop };
}

// ---------------------------------------------------------------------------------------------
// Pages

// A page with its console errors, page errors, failed requests and responses recorded.
async function openPage(context, label) {
    const page = await context.newPage();
    const record = { label, consoleErrors: [], consoleLog: [], pageErrors: [], badResponses: [], wasm: [] };
    page.on('console', (msg) => {
        const line = `[${msg.type()}] ${msg.text()}`;
        record.consoleLog.push(line);
        if (msg.type() === 'error') {
            record.consoleErrors.push(msg.text());
        }
    });
    page.on('pageerror', (err) => record.pageErrors.push(String(err)));
    page.on('requestfailed', (req) => record.badResponses.push(`${req.url()}: ${req.failure()?.errorText}`));
    page.on('response', (res) => {
        if (res.status() >= 400) {
            record.badResponses.push(`${res.url()}: HTTP ${res.status()}`);
        }
        if (res.url().endsWith('.wasm')) {
            record.wasm.push({ url: res.url(), type: res.headers()['content-type'], status: res.status() });
        }
    });
    page.on('request', (req) => {
        if (req.url().endsWith('.wasm')) {
            record.wasmRequested = true;
        }
    });
    // Before any of the page's scripts: when the first state appears (ms since navigation start),
    // and any Content-Security-Policy violation.
    await page.addInitScript(() => {
        window.__e2e = { firstStateMs: null, cspViolations: [] };
        document.addEventListener('securitypolicyviolation', (e) => {
            window.__e2e.cspViolations.push(`${e.violatedDirective} ${e.blockedURI}`);
        });
        const watch = () => {
            const canvas = document.getElementById('omnimod_canvas');
            if (!canvas) {
                return false;
            }
            new MutationObserver((_, observer) => {
                if (canvas.hasAttribute('data-state')) {
                    window.__e2e.firstStateMs = performance.now();
                    observer.disconnect();
                }
            }).observe(canvas, { attributes: true, attributeFilter: ['data-state'] });
            return true;
        };
        if (!watch()) {
            document.addEventListener('DOMContentLoaded', watch, { once: true });
        }
    });
    return { page, record };
}

async function readState(page) {
    const text = await page.evaluate(() => document.getElementById('omnimod_canvas')?.getAttribute('data-state'));
    if (text === null || text === undefined) {
        return null;
    }
    try {
        return JSON.parse(text);
    } catch (err) {
        return { unparsable: text, why: String(err) };
    }
}

// Waits for a state (optionally one that satisfies `until`), polling.
async function waitForState(page, record, { until = () => true, timeoutMs = FIRST_FRAME_TIMEOUT_MS } = {}) {
    const deadline = Date.now() + timeoutMs;
    for (;;) {
        const state = await readState(page);
        if (state && !state.unparsable && until(state)) {
            return state;
        }
        if (Date.now() > deadline || record.pageErrors.length > 0) {
            const phase = await page.evaluate(() => document.getElementById('omnimod_status')?.dataset.phase);
            const why = state?.unparsable
                ? `data-state is not JSON: ${state.why}: ${state.unparsable.slice(0, 200)}`
                : state
                  ? `the last state was ${JSON.stringify(state)}`
                  : `no data-state on the canvas (loader phase: ${phase})`;
            const waited = record.pageErrors.length > 0 ? 'the page failed while waiting' : `waited ${timeoutMs / 1000} s`;
            const log = record.consoleLog.slice(-30).map((l) => (l.length > 400 ? `${l.slice(0, 400)}…` : l));
            throw new Abort(
                `${record.label}: ${waited} for the app's state: ${why}\n` +
                    `  page errors: ${JSON.stringify(record.pageErrors)}\n  console (last lines):\n    ${log.join('\n    ')}`,
            );
        }
        await page.waitForTimeout(100);
    }
}

function isState(s) {
    return (
        Number.isInteger(s.frame) &&
        Array.isArray(s.modules) &&
        s.modules.length > 0 &&
        s.modules.every((m) => typeof m === 'string' && m.length > 0) &&
        Number.isInteger(s.rank) &&
        Array.isArray(s.pose) &&
        s.pose.length === 3 &&
        s.pose.every(Number.isFinite) &&
        typeof s.link === 'string' &&
        s.link.startsWith('#scenario=') &&
        (s.error === null || typeof s.error === 'string')
    );
}

// How far the robot went along its heading (the robot frame's x), in mm, from pose a to pose b.
function forward(a, b) {
    const theta = (a[2] + b[2]) / 2;
    return (b[0] - a[0]) * Math.cos(theta) + (b[1] - a[1]) * Math.sin(theta);
}

function fmtPose(p) {
    return `(${p[0].toFixed(1)} mm, ${p[1].toFixed(1)} mm, ${p[2].toFixed(3)} rad)`;
}

function sameModules(a, b) {
    return JSON.stringify(a) === JSON.stringify(b);
}

// A link's value: `z.` and the deflated file in base64url, or (links made before
// deflate, which still open) the file's base64url alone.
function base64urlDecode(text) {
    const deflated = text.startsWith('z.');
    const bytes = Buffer.from((deflated ? text.slice(2) : text).replace(/-/g, '+').replace(/_/g, '/'), 'base64');
    return (deflated ? inflateRawSync(bytes) : bytes).toString('utf8');
}

function base64urlEncode(text) {
    return Buffer.from(text, 'utf8').toString('base64').replace(/\+/g, '-').replace(/\//g, '_').replace(/=+$/, '');
}

function cleanRecord(record, { allowConsoleErrors = false } = {}) {
    if (!allowConsoleErrors) {
        check(record.consoleErrors.length === 0, `${record.label}: no console errors`, JSON.stringify(record.consoleErrors));
    } else if (record.consoleErrors.length > 0) {
        console.log(`  note  ${record.label}: console errors (allowed here): ${JSON.stringify(record.consoleErrors)}`);
    }
    check(record.pageErrors.length === 0, `${record.label}: no page errors`, JSON.stringify(record.pageErrors));
    check(record.badResponses.length === 0, `${record.label}: every request succeeded`, JSON.stringify(record.badResponses));
}

// ---------------------------------------------------------------------------------------------
// One backend

async function launch(flags) {
    return chromium.launch({
        executablePath: CHROMIUM,
        headless: true,
        args: [...COMMON_FLAGS, ...flags],
    });
}

async function newContext(browser) {
    return browser.newContext({ viewport: VIEWPORT, deviceScaleFactor: 1 });
}

async function runBackend(backend) {
    console.log(`\n--- ${backend}`);
    const server = await startServer();
    const browser = await launch(FLAGS[backend]);
    const result = { backend, chromium: browser.version() };
    let page = null;
    try {
        // 1. The page loads and draws.
        const context = await newContext(browser);
        const opened = await openPage(context, `${backend} page`);
        page = opened.page;
        const record = opened.record;
        const navigationStart = Date.now();
        await page.goto(server.url, { waitUntil: 'load' });
        const first = await waitForState(page, record);
        result.firstStateWallMs = Date.now() - navigationStart;
        result.firstStateMs = await page.evaluate(() => window.__e2e.firstStateMs);
        result.marks = await page.evaluate(() =>
            Object.fromEntries(
                performance.getEntriesByType('mark').filter((m) => m.name.startsWith('omnimod:')).map((m) => [m.name, Math.round(m.startTime)]),
            ),
        );
        result.gpuAdapter = await page.evaluate(async () => {
            const adapter = navigator.gpu ? await navigator.gpu.requestAdapter().catch(() => null) : null;
            if (!adapter) return null;
            const info = adapter.info ?? {};
            return `${info.vendor ?? ''} ${info.architecture ?? ''} ${info.description ?? ''}`.trim() || 'an adapter';
        });
        console.log(
            `  first state ${Math.round(result.firstStateMs)} ms after navigation start (${result.firstStateWallMs} ms wall); ` +
                `WebGPU adapter: ${result.gpuAdapter ?? 'none (so WebGL2)'}`,
        );
        if (backend === 'webgpu') {
            must(result.gpuAdapter !== null, 'webgpu: navigator.gpu has an adapter (so eframe draws with WebGPU)');
        }
        must(isState(first), `${backend}: the state has the contract's fields`, JSON.stringify(first));
        check(first.error === null, `${backend}: no error in the state of a plain page`, JSON.stringify(first.error));
        const defaults = first.modules;
        console.log(`  default modules ${JSON.stringify(defaults)}, rank ${first.rank}`);
        const phase = await page.evaluate(() => ({
            phase: document.getElementById('omnimod_status').dataset.phase,
            hidden: document.getElementById('omnimod_status').hidden,
        }));
        check(phase.phase === 'running' && phase.hidden, `${backend}: the loading text is gone once the app draws`, JSON.stringify(phase));
        check(
            record.wasm.length > 0 && record.wasm.every((w) => w.type === 'application/wasm'),
            `${backend}: the wasm is served as application/wasm`,
            JSON.stringify(record.wasm),
        );

        // 2. The canvas is not blank. A few frames first, so the layout has settled.
        await waitForState(page, record, { until: (s) => s.frame >= first.frame + 2, timeoutMs: 10_000 }).catch(() => {});
        const before = await screenshot(page, backend);
        check(notBlank(before.stats), `${backend}: the canvas is not blank (${before.path})`, JSON.stringify(before.stats));
        console.log(`  ${before.stats.colours} colours, grey standard deviation ${before.stats.greyStdDev.toFixed(3)}`);

        // 3. Holding W drives forward. The same second without a key is the baseline (the page
        // opens at rest, so it must not move); "forward" is along the robot's heading
        // (x in the robot frame), which is world x while the heading is near 0.
        await page.focus('#omnimod_canvas');
        const idle0 = await readState(page);
        await page.waitForTimeout(1000);
        const idle1 = await readState(page);
        await page.keyboard.down('w');
        await page.waitForTimeout(1000);
        // A slow software renderer may draw only a few frames a second: hold on (up to 3 s in
        // all) until at least 3 frames have seen the key.
        let held = await readState(page);
        for (let waited = 1000; held.frame < idle1.frame + 3 && waited < 3000; waited += 100) {
            await page.waitForTimeout(100);
            held = await readState(page);
        }
        await page.keyboard.up('w');
        // A frame after the key is released.
        const s2 = await waitForState(page, record, { until: (s) => s.frame > held.frame, timeoutMs: 10_000 }).catch(() => held);
        const after = await screenshot(page, `${backend}-after-w`);
        const share = changedShare(before.png, after.png);
        check(share > 0.002, `${backend}: holding W changes the picture`, `${(share * 100).toFixed(3)} % of pixels changed`);
        const baseline = forward(idle0.pose, idle1.pose);
        const driven = forward(idle1.pose, held.pose);
        console.log(
            `  ${(share * 100).toFixed(2)} % of pixels changed; pose ${fmtPose(idle1.pose)} -> ${fmtPose(held.pose)} with W ` +
                `(${driven.toFixed(1)} mm forward; ${baseline.toFixed(1)} mm in the second before, without a key); ` +
                `frames ${idle1.frame} -> ${held.frame}`,
        );
        check(
            idle0.pose.every((v, i) => Math.abs(v - idle1.pose[i]) < 1e-6),
            `${backend}: the page opens at rest (the robot does not drive itself)`,
            `${fmtPose(idle0.pose)} -> ${fmtPose(idle1.pose)}`,
        );
        check(held.frame > idle1.frame, `${backend}: the app draws while W is held`, `frame ${idle1.frame} -> ${held.frame}`);
        check(held.pose[0] > idle1.pose[0] + 1, `${backend}: holding W drives forward: pose x grows`, `${fmtPose(idle1.pose)} -> ${fmtPose(held.pose)}`);
        check(driven > baseline + 5, `${backend}: holding W drives forward: along the heading, more than without W`, `${driven.toFixed(1)} mm vs ${baseline.toFixed(1)} mm`);
        check(sameModules(held.modules, defaults), `${backend}: driving keeps the modules`);

        // 4. The shared link opens the same modules, in a fresh profile (no saved state, no service worker).
        const link = s2.link;
        {
            const fresh = await newContext(browser);
            const { page: linked, record: linkedRecord } = await openPage(fresh, `${backend} shared link`);
            await linked.goto(new URL(link, server.url).href, { waitUntil: 'load' });
            const s = await waitForState(linked, linkedRecord);
            check(sameModules(s.modules, s2.modules), `${backend}: the shared link opens the same modules`, `${JSON.stringify(s.modules)} vs ${JSON.stringify(s2.modules)}`);
            check(s.error === null, `${backend}: the shared link opens without an error`, JSON.stringify(s.error));
            cleanRecord(linkedRecord);
            await fresh.close();
        }
        // A link with another chain, written in the links' first format (base64url of the
        // scenario file, no deflate): the app must take its modules from the link.
        let scenario = null;
        try {
            scenario = JSON.parse(base64urlDecode(link.slice('#scenario='.length)));
        } catch (err) {
            check(false, `${backend}: the link holds a scenario file in base64url`, String(err));
        }
        if (scenario) {
            scenario.chain = ['II', 'I', 'II'];
            const crafted = `#scenario=${base64urlEncode(JSON.stringify(scenario))}`;
            const fresh = await newContext(browser);
            const { page: linked, record: linkedRecord } = await openPage(fresh, `${backend} link II,I,II`);
            await linked.goto(new URL(crafted, server.url).href, { waitUntil: 'load' });
            const s = await waitForState(linked, linkedRecord);
            check(sameModules(s.modules, scenario.chain), `${backend}: a link with chain II,I,II opens modules II,I,II`, JSON.stringify(s.modules));
            check(s.error === null, `${backend}: that link opens without an error`, JSON.stringify(s.error));
            cleanRecord(linkedRecord);
            await fresh.close();
        }
        // A link with a module design of its own beside a gallery design (scenario version 3):
        // the design travels in the link, and the chain's J is the designs' (omni wheels
        // turned 45 deg in front of the gallery's omni module: 4 wheels, holonomic).
        if (scenario) {
            const own = {
                name: 'my-omni',
                wheels: [
                    { kind: 'swedish', x: 0, y: 66, beta: -Math.PI / 4, gamma: 0, radius: 27.3 },
                    { kind: 'swedish', x: 0, y: -66, beta: Math.PI / 4, gamma: 0, radius: 27.3 },
                ],
            };
            const designed = { ...scenario, version: 3, chain: ['my-omni', 'omni'], designs: [own], routine: [] };
            const crafted = `#scenario=${base64urlEncode(JSON.stringify(designed))}`;
            const fresh = await newContext(browser);
            const { page: linked, record: linkedRecord } = await openPage(fresh, `${backend} link with a design`);
            await linked.goto(new URL(crafted, server.url).href, { waitUntil: 'load' });
            const s = await waitForState(linked, linkedRecord);
            check(sameModules(s.modules, ['my-omni', 'omni']), `${backend}: a link with a design of its own opens its modules`, JSON.stringify(s.modules));
            check(s.kind === 'holonomic' && s.rank === 3 && s.wheels === 4, `${backend}: that chain of omni-wheel modules is holonomic`, JSON.stringify([s.kind, s.rank, s.wheels]));
            check(s.error === null, `${backend}: that link opens without an error`, JSON.stringify(s.error));
            cleanRecord(linkedRecord);
            await fresh.close();
        }
        // A link to a docking lesson in the contact model: a lone module behind a pair, the
        // physics model and its parameters travel with the link.
        if (scenario) {
            const lesson = {
                ...scenario,
                chain: ['I', 'II'],
                robots: [{ chain: ['I'], pose: { x: -350, y: 0, theta: 0 } }],
                model: 'contact',
                contact: { ...(scenario.contact ?? {}), backlash: 3 },
            };
            const crafted = `#scenario=${base64urlEncode(JSON.stringify(lesson))}`;
            const fresh = await newContext(browser);
            const { page: linked, record: linkedRecord } = await openPage(fresh, `${backend} contact lesson`);
            await linked.goto(new URL(crafted, server.url).href, { waitUntil: 'load' });
            const s = await waitForState(linked, linkedRecord);
            check(s.model === 'contact', `${backend}: a contact-model link opens in the contact model`, JSON.stringify(s.model));
            check(s.robots === 2, `${backend}: that link puts both robots on the floor`, JSON.stringify(s.robots));
            check(s.error === null, `${backend}: that link opens without an error`, JSON.stringify(s.error));
            cleanRecord(linkedRecord);
            await fresh.close();
        }
        // A teacher's link to a set of exercises: the known ones open as the set, the
        // unknown one is named in the message.
        {
            const fresh = await newContext(browser);
            const { page: set, record: setRecord } = await openPage(fresh, `${backend} teacher's set`);
            await set.goto(new URL('?exercises=lone-rank,parallel-park,no-such-one', server.url).href, { waitUntil: 'load' });
            const s = await waitForState(set, setRecord);
            const ids = s.exercise_progress?.teacher_set ?? [];
            check(JSON.stringify(ids) === JSON.stringify(['lone-rank', 'parallel-park']), `${backend}: ?exercises= opens the teacher's set`, JSON.stringify(s.exercise_progress));
            check(typeof s.error === 'string' && s.error.includes('no-such-one'), `${backend}: an unknown exercise in the link is named`, JSON.stringify(s.error));
            check(s.exercise_progress?.exercises >= 12, `${backend}: the built-in exercises are there`, JSON.stringify(s.exercise_progress));
            cleanRecord(setRecord);
            await fresh.close();
        }

        // 5. A damaged link: the app runs, says what is wrong, and starts with the default modules.
        {
            const fresh = await newContext(browser);
            const { page: bad, record: badRecord } = await openPage(fresh, `${backend} damaged link`);
            await bad.goto(new URL('#scenario=!!!', server.url).href, { waitUntil: 'load' });
            const s = await waitForState(bad, badRecord);
            check(typeof s.error === 'string' && s.error.length > 0, `${backend}: a damaged link sets the state's error`, JSON.stringify(s.error));
            console.log(`  the app says: ${JSON.stringify(s.error)}`);
            check(sameModules(s.modules, defaults), `${backend}: a damaged link gives the default modules`, JSON.stringify(s.modules));
            const shot = await screenshot(bad, `${backend}-damaged-link`);
            check(notBlank(shot.stats), `${backend}: the app draws with a damaged link (${shot.path})`, JSON.stringify(shot.stats));
            // The app may log the bad link; an uncaught error is what must not happen.
            cleanRecord(badRecord, { allowConsoleErrors: true });
            await fresh.close();
        }

        // The first page's record, now that all its interaction is done.
        const csp = await page.evaluate(() => window.__e2e.cspViolations);
        check(csp.length === 0, `${backend}: no Content-Security-Policy violations`, JSON.stringify(csp));
        cleanRecord(record);

        // 6. Offline: the service worker has cached the page; stop the server and reload.
        const cached = await page.evaluate(async () => {
            const registration = await Promise.race([navigator.serviceWorker.ready, new Promise((r) => setTimeout(() => r(null), 20_000))]);
            if (!registration) return { ready: false };
            // The cache is filled during install; wait until the worker is active.
            const names = await caches.keys();
            const files = [];
            for (const name of names) {
                for (const req of await (await caches.open(name)).keys()) files.push(new URL(req.url).pathname);
            }
            return { ready: true, names, files };
        });
        check(
            cached.ready && cached.files.some((f) => f.endsWith('.wasm')) && cached.files.some((f) => f.endsWith('/index.html')),
            `${backend}: the service worker caches the page and the wasm`,
            JSON.stringify(cached),
        );
        await server.stop();
        const offlineRecord = { ...record, label: `${backend} offline`, consoleErrors: [], pageErrors: [], badResponses: [], consoleLog: [] };
        page.removeAllListeners('console');
        page.on('console', (msg) => {
            offlineRecord.consoleLog.push(`[${msg.type()}] ${msg.text()}`);
            if (msg.type() === 'error') offlineRecord.consoleErrors.push(msg.text());
        });
        page.on('pageerror', (err) => offlineRecord.pageErrors.push(String(err)));
        await page.reload({ waitUntil: 'load' });
        const offline = await waitForState(page, offlineRecord);
        // The loader's update check runs after the first frame and fails offline: quietly.
        await page.waitForTimeout(1000);
        const shot = await screenshot(page, `${backend}-offline`);
        check(notBlank(shot.stats) && offline.frame >= 0, `${backend}: with the server stopped the page still starts and draws (${shot.path})`, JSON.stringify(shot.stats));
        check(offlineRecord.consoleErrors.length === 0, `${backend} offline: no console errors`, JSON.stringify(offlineRecord.consoleErrors));
        check(offlineRecord.pageErrors.length === 0, `${backend} offline: no page errors`, JSON.stringify(offlineRecord.pageErrors));
        await context.close();
    } catch (err) {
        if (!(err instanceof Abort)) {
            throw err;
        }
        if (!failures.includes(err.message)) {
            failures.push(err.message);
            console.log(`  FAIL  ${err.message}`);
        }
        // What the page showed when the run stopped.
        if (page && !page.isClosed()) {
            await page.screenshot({ path: join(OUT, `${backend}-failed.png`) }).catch(() => {});
            console.log(`  the page as it was: ${join(OUT, `${backend}-failed.png`)}`);
        }
    } finally {
        await browser.close();
        await server.stop();
    }
    timings[backend] = result;
}

// A new build on the server while the old one is in the service worker's cache: the next load
// is still the old build, whole; the new worker then takes over and the load after that is the
// new build. A copy of dist/ stands in for the server, and "rebuilding" changes its title and
// the cache version in sw.js (what web-build.sh changes when anything changes).
async function runUpdate() {
    console.log('\n--- a new build while the old one is cached (WebGL2)');
    const copy = mkdtempSync(join(tmpdir(), 'omnimod-e2e-dist-'));
    cpSync(DIST, copy, { recursive: true });
    const server = await startServer(copy);
    const browser = await launch(FLAGS.webgl2);
    const cacheNames = (page) => page.evaluate(async () => (await caches.keys()).filter((n) => n.startsWith('omnimod-')));
    // Chromium (here, under playwright) starts the new worker about a minute after the
    // update check: wait up to two.
    const waitForCaches = async (page, until, timeoutMs = 120_000) => {
        const deadline = Date.now() + timeoutMs;
        for (;;) {
            const names = await cacheNames(page);
            if (until(names) || Date.now() > deadline) return names;
            await page.waitForTimeout(250);
        }
    };
    try {
        const context = await newContext(browser);
        const { page, record } = await openPage(context, 'update');
        await page.goto(server.url, { waitUntil: 'load' });
        await waitForState(page, record);
        await page.evaluate(() => navigator.serviceWorker.ready);
        const before = await waitForCaches(page, (n) => n.length === 1, 20_000);
        must(before.length === 1, 'update: the first visit fills one cache', JSON.stringify(before));

        const sw = join(copy, 'sw.js');
        const text = readFileSync(sw, 'utf8');
        const updated = text.replace(/^const VERSION = '([^']*)';$/m, "const VERSION = '$1-e2e-update';");
        must(updated !== text, 'update: dist/sw.js has a VERSION line to change');
        writeFileSync(sw, updated);
        const index = join(copy, 'index.html');
        writeFileSync(index, readFileSync(index, 'utf8').replace('<title>Omnimod</title>', '<title>Omnimod (e2e update)</title>'));

        await page.reload({ waitUntil: 'load' });
        await waitForState(page, record);
        check((await page.title()) === 'Omnimod', 'update: the load after a rebuild is still the old build', await page.title());
        const after = await waitForCaches(page, (n) => n.length === 1 && n[0] !== before[0]);
        check(
            after.length === 1 && after[0] === `${before[0]}-e2e-update`,
            "update: the new worker takes over and drops the old build's cache",
            `${JSON.stringify(before)} -> ${JSON.stringify(after)}`,
        );
        await page.reload({ waitUntil: 'load' });
        const s = await waitForState(page, record);
        check((await page.title()) === 'Omnimod (e2e update)', 'update: the load after that is the new build', await page.title());
        const shot = await screenshot(page, 'updated');
        check(notBlank(shot.stats) && s.error === null, `update: the new build draws (${shot.path})`, JSON.stringify(shot.stats));
        cleanRecord(record);
    } catch (err) {
        if (!(err instanceof Abort)) throw err;
        if (!failures.includes(err.message)) failures.push(err.message);
    } finally {
        await browser.close();
        await server.stop();
        rmSync(copy, { recursive: true, force: true });
    }
}

// Neither WebGPU nor WebGL2: the message, and no wasm download.
async function runUnsupported() {
    console.log('\n--- no WebGPU, no WebGL2');
    const server = await startServer();
    const browser = await launch(FLAGS.none);
    try {
        const context = await newContext(browser);
        const { page, record } = await openPage(context, 'unsupported');
        await page.goto(server.url, { waitUntil: 'load' });
        await page.waitForFunction(() => document.getElementById('omnimod_status')?.dataset.phase !== 'loading', null, { timeout: 20_000 }).catch(() => {});
        const status = await page.evaluate(() => ({
            phase: document.getElementById('omnimod_status').dataset.phase,
            hidden: document.getElementById('omnimod_status').hidden,
            text: document.getElementById('omnimod_message').textContent,
            webgl2: document.createElement('canvas').getContext('webgl2') !== null,
        }));
        if (status.webgl2) {
            console.log('  note  this Chromium still offers WebGL2 with these flags; the check is skipped');
        } else {
            check(status.phase === 'unsupported' && !status.hidden, 'unsupported: the page says it cannot draw', JSON.stringify(status));
            check(/WebGPU/.test(status.text) && /WebGL2/.test(status.text), 'unsupported: the message names WebGPU and WebGL2', status.text);
            await page.waitForTimeout(500);
            check(!record.wasmRequested, 'unsupported: the wasm is not downloaded');
            cleanRecord(record);
            await screenshot(page, 'unsupported');
        }
    } finally {
        await browser.close();
        await server.stop();
    }
}

// --bench-contact N: the contact model's speed in the page's wasm. The app measures it at
// start when its address ends in #bench-contact and publishes it in data-state.
async function runContactBench(n) {
    const server = await startServer();
    const browser = await launch(FLAGS.webgl2);
    const runs = [];
    try {
        for (let i = 0; i < n; i++) {
            const context = await newContext(browser);
            const { page, record } = await openPage(context, `contact bench ${i + 1}`);
            await page.goto(`${server.url}#bench-contact`, { waitUntil: 'load' });
            const state = await waitForState(page, record, { until: (s) => Array.isArray(s.contact_bench) });
            runs.push(state.contact_bench);
            await context.close();
        }
    } finally {
        await browser.close();
        await server.stop();
    }
    const sizes = runs[0].map((r) => r.modules);
    const summary = sizes.map((modules, k) => {
        const v = runs.map((run) => run[k].steps_per_s).sort((a, b) => a - b);
        const median = v[Math.floor(v.length / 2)];
        return { modules, steps_per_s: Math.round(median), realtime: Number((median * 0.001).toFixed(2)) };
    });
    for (const s of summary) {
        console.log(`wasm contact model, ${s.modules} modules: ${s.steps_per_s} steps/s, ${s.realtime}x real time (median of ${n})`);
    }
    return { loads: n, summary, runs };
}

// --bench: time to the first frame, N fresh loads per backend.
async function runBench(backend, n) {
    const server = await startServer();
    const browser = await launch(FLAGS[backend]);
    const samples = [];
    try {
        for (let i = 0; i < n; i++) {
            const context = await newContext(browser);
            const { page, record } = await openPage(context, `${backend} load ${i + 1}`);
            await page.goto(server.url, { waitUntil: 'load' });
            await waitForState(page, record);
            const t = await page.evaluate(() => ({
                firstState: window.__e2e.firstStateMs,
                marks: Object.fromEntries(
                    performance.getEntriesByType('mark').filter((m) => m.name.startsWith('omnimod:')).map((m) => [m.name, m.startTime]),
                ),
                wasm: performance.getEntriesByType('resource').find((r) => r.name.endsWith('.wasm'))?.responseEnd,
            }));
            samples.push({ firstState: t.firstState, wasmLoaded: t.wasm ?? null, wasmStarted: t.marks['omnimod:wasm-started'] ?? null });
            await context.close();
        }
    } finally {
        await browser.close();
        await server.stop();
    }
    const summary = {};
    for (const key of ['wasmLoaded', 'wasmStarted', 'firstState']) {
        const v = samples.map((s) => s[key]).filter((x) => x !== null).sort((a, b) => a - b);
        summary[key] = { median: Math.round(v[Math.floor(v.length / 2)]), min: Math.round(v[0]), max: Math.round(v[v.length - 1]) };
    }
    console.log(
        `${backend}: ${n} fresh loads, ms from navigation start (median, min-max): ` +
            `wasm downloaded ${fmt(summary.wasmLoaded)}, wasm instantiated and main run ${fmt(summary.wasmStarted)}, ` +
            `first frame (first data-state) ${fmt(summary.firstState)}`,
    );
    return { backend, loads: n, summary, samples };
}

function fmt(s) {
    return `${s.median} (${s.min}-${s.max})`;
}

// The first-use walk-through (scripts/web-walkthrough.mjs), on WebGL2: what school laptops have.
async function walkThrough() {
    const server = await startServer();
    const browser = await launch(FLAGS.webgl2);
    try {
        await runWalkthrough({ browser, serverUrl: server.url, newContext, openPage, waitForState, readState, screenshot, check, must });
    } catch (err) {
        check(false, 'walk-through: ran to the end', err instanceof Abort ? err.message : String(err.stack ?? err));
    } finally {
        await browser.close();
        await server.stop();
    }
}

// The multibody model picked and played (scripts/web-multibody.mjs), on WebGL2.
async function multibody() {
    const server = await startServer();
    const browser = await launch(FLAGS.webgl2);
    try {
        timings.multibody = await runMultibody({ browser, serverUrl: server.url, newContext, openPage, waitForState, readState, screenshot, check, must });
    } catch (err) {
        check(false, 'multibody: ran to the end', err instanceof Abort ? err.message : String(err.stack ?? err));
    } finally {
        await browser.close();
        await server.stop();
    }
}

// The SCORM package in a stand-in LMS (scripts/web-scorm.mjs), on WebGL2.
async function scormInLms() {
    const browser = await launch(FLAGS.webgl2);
    try {
        await runScorm({ browser, root, dist: DIST, out: OUT, startServer, newContext, openPage, waitForState, screenshot, check, must });
    } catch (err) {
        check(false, 'scorm: ran to the end', err instanceof Abort ? err.message : String(err.stack ?? err));
    } finally {
        await browser.close();
    }
}

async function main() {
    if (!existsSync(join(DIST, 'index.html')) || !existsSync(join(DIST, 'pkg/omnimod_bg.wasm'))) {
        console.error(`web-e2e: ${DIST} has no built page; run scripts/web-build.sh first`);
        process.exit(2);
    }
    if (!existsSync(CHROMIUM)) {
        console.error(`web-e2e: no Chromium at ${CHROMIUM} (apt-get install chromium, or set CHROMIUM)`);
        process.exit(2);
    }
    mkdirSync(OUT, { recursive: true });
    // This run's pictures only: an old webgl2-failed.png must not outlive its failure.
    if (args.bench === undefined && args['bench-contact'] === undefined) {
        for (const name of readdirSync(OUT)) {
            if (name.endsWith('.png') || name === 'timings.json') {
                rmSync(join(OUT, name));
            }
        }
    }
    const timer = setTimeout(() => {
        console.error(`web-e2e: gave up after ${TOTAL_TIMEOUT_MS / 60_000} minutes`);
        process.exit(1);
    }, TOTAL_TIMEOUT_MS);
    if (args['bench-contact'] !== undefined) {
        const result = await runContactBench(Math.max(1, Number.parseInt(args['bench-contact'], 10) || 1));
        clearTimeout(timer);
        writeFileSync(join(OUT, 'bench-contact.json'), `${JSON.stringify(result, null, 2)}\n`);
        console.log(`bench-contact.json in ${OUT}`);
        return;
    }
    if (args.bench !== undefined) {
        const results = [];
        for (const backend of BACKENDS) {
            results.push(await runBench(backend, Number.parseInt(args.bench, 10)));
        }
        clearTimeout(timer);
        writeFileSync(join(OUT, 'bench.json'), `${JSON.stringify(results, null, 2)}\n`);
        console.log(`bench.json in ${OUT}`);
        return;
    }
    if (args.only === 'walkthrough') {
        await walkThrough();
    } else if (args.only === 'scorm') {
        await scormInLms();
    } else if (args.only === 'multibody') {
        await multibody();
    } else {
        for (const backend of BACKENDS) {
            await runBackend(backend);
        }
        if (BACKENDS.includes('webgl2')) {
            await walkThrough();
            await multibody();
            await scormInLms();
        }
        await runUpdate();
        await runUnsupported();
    }
    clearTimeout(timer);
    writeFileSync(join(OUT, 'timings.json'), `${JSON.stringify(timings, null, 2)}\n`);
    console.log(`\nscreenshots and timings.json in ${OUT}`);
    if (failures.length > 0) {
        console.log(`\nweb-e2e: ${failures.length} check(s) failed:\n  ${failures.join('\n  ')}`);
        process.exit(1);
    }
    console.log('\nweb-e2e: all checks passed');
}

main().catch((err) => {
    console.error(`web-e2e: ${err.stack ?? err}`);
    process.exit(1);
});
