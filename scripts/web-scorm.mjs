// The SCORM package in a stand-in LMS, in headless Chromium on WebGL2: the package is built
// from the web build with `omnimod-sim exercise scorm`, unpacked beside a page whose window
// holds scorm-again's SCORM 1.2 API as `window.API` (as an LMS's player frame does), and its
// launch page is opened in an iframe there. A student solves the set's two questions through
// the UI; the test checks what the LMS was told (score, status, suspend data, commits, finish),
// then starts a second session on a browser with no storage left and checks that the progress
// came back from the LMS's suspend data.

import { spawnSync } from 'node:child_process';
import { copyFileSync, existsSync, mkdirSync, rmSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { click, widgetsReady } from './web-walkthrough.mjs';

const SET = ['lone-rank', 'order-matters'];
const STUDENT = 'Lovelace, Ada';

// The LMS's player page: scorm-again as window.API, created afresh for each session with
// what the LMS kept from the last one, and the SCO in a frame filling the window.
const LMS_PAGE = `<!doctype html>
<html lang="en">
<head><meta charset="utf-8"><title>LMS stand-in</title>
<style>html, body { margin: 0; height: 100%; } iframe { border: 0; width: 100%; height: 100%; display: block; }</style>
<script src="scorm12.js"></script>
<script>
window.lms = { sessions: 0 };
window.newSession = function (kept) {
    const api = new Scorm12API({ autocommit: false, logLevel: 5 });
    if (kept) api.loadFromJSON(kept);
    const session = { initialized: 0, commits: 0, finished: 0, sets: [] };
    api.on('LMSInitialize', () => session.initialized++);
    api.on('LMSCommit', () => session.commits++);
    api.on('LMSFinish', () => session.finished++);
    api.on('LMSSetValue.cmi.*', (element, value) => session.sets.push([element, String(value)]));
    window.API = api;
    window.lms.session = session;
    window.lms.sessions++;
};
// What the LMS holds now, as it would store it; the write-only elements as last set.
window.lmsData = function () {
    const c = window.API.cmi;
    const s = window.lms.session;
    const last = (element) => s.sets.filter(([e]) => e === element).map(([, v]) => v).pop() ?? null;
    return {
        raw: c.core.score.raw, min: c.core.score.min, max: c.core.score.max,
        status: c.core.lesson_status, suspend: c.suspend_data,
        exit: last('cmi.core.exit'), sessionTime: last('cmi.core.session_time'), ...s,
    };
};
</script>
</head>
<body><iframe id="sco" title="Omnimod" src="about:blank"></iframe></body>
</html>
`;

export async function runScorm(h) {
    const { browser, root, dist, out, startServer, newContext, openPage, waitForState, screenshot, check, must } = h;
    console.log('\n--- SCORM package in an LMS (webgl2, scorm-again)');
    const dir = join(out, 'scorm');
    rmSync(dir, { recursive: true, force: true });
    mkdirSync(join(dir, 'lms'), { recursive: true });
    const zip = join(dir, 'set.zip');

    // The teacher's command, on the web build the rest of the test runs.
    const made = spawnSync(
        'cargo',
        ['run', '-q', '--locked', '-p', 'omnimod-sim', '--', 'exercise', 'scorm', '--set', SET.join(','), '--app', dist, '--out', zip],
        { cwd: root, encoding: 'utf8' },
    );
    must(made.status === 0, 'scorm: omnimod-sim exercise scorm packages the web build', made.stderr);
    const course = join(dir, 'lms', 'course');
    const unpacked = spawnSync('python3', ['-m', 'zipfile', '-e', zip, course], { encoding: 'utf8' });
    must(unpacked.status === 0 && existsSync(join(course, 'imsmanifest.xml')), 'scorm: the package unzips with its manifest', unpacked.stderr);
    copyFileSync(join(root, 'node_modules/scorm-again/dist/scorm12.js'), join(dir, 'lms', 'scorm12.js'));
    writeFileSync(join(dir, 'lms', 'lms.html'), LMS_PAGE);

    const server = await startServer(join(dir, 'lms'));
    const context = await newContext(browser);
    try {
        const { page, record } = await openPage(context, 'scorm');
        await page.goto(new URL('lms.html', server.url).href, { waitUntil: 'load' });

        // Session 1: a first visit.
        await page.evaluate((name) => window.newSession({ core: { student_name: name } }), STUDENT);
        const frame = await launch(page);
        const view = frameView(page, frame);
        const first = await waitForState(view, record, { until: (s) => s.exercise?.id === SET[0] });
        check(first.exercise.variant > 0, "scorm: the LMS's student name gives the student their variant (no name typed)", JSON.stringify(first.exercise));
        const start = await waitForLms(page, (d) => d.commits >= 1);
        check(
            start?.initialized === 1 && start.raw === '0' && start.max === '6' && start.min === '0' && start.status === 'incomplete',
            'scorm: LMSInitialize, then score 0 of 6, "incomplete", committed',
            JSON.stringify(start),
        );

        await widgetsReady(view);
        await click(view, 'Exercises');
        await solve(view, '2');
        const one = await waitForState(view, record, { until: (s) => s.exercise?.best_stars === 3, timeoutMs: 30_000 }).catch(() => null);
        must(one !== null, 'scorm: "Why a lone module cannot strafe" solved through the UI (3 stars)', JSON.stringify(await readAll(view)));
        const after1 = await waitForLms(page, (d) => d.raw === '3');
        check(
            after1 !== null && after1.max === '6' && after1.status === 'incomplete' && after1.commits > start.commits,
            'scorm: after the check the LMS has score 3 of 6, "incomplete", committed again',
            JSON.stringify(after1),
        );
        check(after1 !== null && after1.suspend.length > 0 && after1.suspend.length <= 4096, 'scorm: suspend data within 4096 characters', after1?.suspend);
        await screenshot(page, 'scorm-1-solved');

        await click(view, 'Module order changes the rank');
        await solve(view, 'II, I');
        const after2 = await waitForLms(page, (d) => d.raw === '6');
        check(after2 !== null && after2.status === 'passed', 'scorm: both exercises solved: score 6 of 6, "passed"', JSON.stringify(after2));
        check(after2?.exit === 'suspend', 'scorm: cmi.core.exit "suspend", so the LMS keeps the data for the next session', JSON.stringify(after2?.sets?.slice(-8)));

        // Leaving the page finishes the session.
        await page.evaluate(() => (document.getElementById('sco').src = 'about:blank'));
        const ended = await waitForLms(page, (d) => d.finished >= 1);
        check(ended?.finished === 1 && /^\d{2,4}:\d\d:\d\d(\.\d{1,2})?$/.test(ended.sessionTime), 'scorm: leaving the page calls LMSFinish once, with the session time', JSON.stringify(ended));

        // Session 2, on "another computer": no storage of the app's left, only what the LMS kept.
        await page.evaluate(() => localStorage.clear());
        const kept = ended ?? after2;
        await page.evaluate(
            ({ name, suspend, status }) => window.newSession({ core: { student_name: name, lesson_status: status }, suspend_data: suspend }),
            { name: STUDENT, suspend: kept?.suspend ?? '', status: kept?.status ?? '' },
        );
        const again = frameView(page, await launch(page));
        const resumed = await waitForState(again, record, { until: (s) => s.exercise?.id === SET[0] });
        check(
            resumed.exercise.best_stars === 3 && resumed.exercise.attempts >= 1 && resumed.exercise_progress.stars === 6,
            'scorm: a new session resumes from the suspend data (3 stars shown, 6 in all)',
            JSON.stringify({ exercise: resumed.exercise, progress: resumed.exercise_progress }),
        );
        const back = await waitForLms(page, (d) => d.commits >= 1);
        check(back?.raw === '6' && back.status === 'passed', 'scorm: the resumed session reports 6 of 6, "passed"', JSON.stringify(back));
        await screenshot(page, 'scorm-2-resumed');
        check(record.pageErrors.length === 0, 'scorm: no page errors', JSON.stringify(record.pageErrors));
    } finally {
        await context.close();
        await server.stop();
    }
}

// Opens the package's launch page in the LMS's frame (with `?e2e`, which it passes on, for the
// map of the app's controls); resolves with the app's frame once the
// launch page has sent it on to the app.
async function launch(page) {
    await page.evaluate(() => (document.getElementById('sco').src = 'course/scorm.html?e2e'));
    for (let i = 0; i < 300; i++) {
        const frame = page.frames().find((f) => f.url().includes('course/index.html?exercises='));
        if (frame) return frame;
        await page.waitForTimeout(100);
    }
    throw new Error(`the launch page did not open the app; frames: ${page.frames().map((f) => f.url())}`);
}

// The app's frame as the walk-through's helpers drive a page: the frame's document, the
// page's mouse and keyboard (coordinates are the page's, and the frame fills it).
function frameView(page, frame) {
    return {
        evaluate: (...a) => frame.evaluate(...a),
        locator: (...a) => frame.locator(...a),
        waitForTimeout: (ms) => page.waitForTimeout(ms),
        mouse: page.mouse,
        keyboard: page.keyboard,
    };
}

// Types the answer into its field (no Enter, which would check it too) and presses Check.
async function solve(view, answer) {
    await click(view, 'Your answer');
    await view.keyboard.press('Control+A');
    await view.keyboard.type(answer);
    await click(view, 'Check');
}

async function readAll(view) {
    return view.evaluate(() => document.getElementById('omnimod_canvas')?.getAttribute('data-state'));
}

// Polls what the LMS holds until `until` says so (up to 20 s); null if it never does.
async function waitForLms(page, until) {
    let data = null;
    for (let i = 0; i < 200; i++) {
        data = await page.evaluate(() => window.lmsData());
        if (until(data)) return data;
        await page.waitForTimeout(100);
    }
    console.log(`  note  the LMS's data when the wait ended: ${JSON.stringify(data)}`);
    return null;
}
