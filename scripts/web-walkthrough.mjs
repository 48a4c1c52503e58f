// A first-time student's walk-through of the page (issue 19), in headless Chromium on WebGL2:
// build a pair from a lone module, put a second lone module on the floor and dock it behind
// the pair by keyboard alone (W/S/Q/E, Shift to go slowly), play the paper's routine paper-3,
// solve the exercise "Drive a lone module" by typing its routine, and hand it in (the
// download is graded by `omnimod-sim exercise grade`, built beside the page). Every step is done
// with the mouse and keyboard on the canvas, at the controls' places: the page opened with
// `?e2e` publishes each control's accessible name and rectangle (data-widgets), the names
// a screen reader and the kittest tests use. Screenshots of each step are kept (walk-*.png).

import { execFileSync } from 'node:child_process';
import { resolve } from 'node:path';
import { inflateRawSync } from 'node:zlib';

// How often the keyboard controller looks before it gives up (each look is a key tap).
const MAX_TAPS = 400;

export async function runWalkthrough(h) {
    const { browser, serverUrl, newContext, openPage, waitForState, readState, screenshot, check, must } = h;
    console.log('\n--- walk-through (webgl2)');
    const context = await newContext(browser);
    const { page, record } = await openPage(context, 'walk-through');

    // The page as a teacher's link for a lone module I opens it, with the controls' map on.
    await page.goto(new URL('?e2e', serverUrl).href, { waitUntil: 'load' });
    const first = await waitForState(page, record);
    const scenario = JSON.parse(decodeLink(first.link));
    scenario.chain = ['I'];
    scenario.routine = [];
    scenario.robots = [];
    // A new document: a change of the fragment alone would not reload the page.
    await page.goto('about:blank');
    await page.goto(new URL(`?e2e#scenario=${encodeLink(JSON.stringify(scenario))}`, serverUrl).href, { waitUntil: 'load' });
    const opened = await waitForState(page, record, { until: (s) => s.modules.join() === 'I' });
    await page.waitForTimeout(1500);
    const still = await readState(page);
    check(
        samePose(opened.pose, still.pose),
        'walk-through: the link opens at rest (nothing drives the robot before the student does)',
        `${JSON.stringify(opened.pose)} -> ${JSON.stringify(still.pose)}`,
    );
    await widgetsReady(page);
    await screenshot(page, 'walk-0-opened');

    // 1. Build a pair.
    await click(page, 'Add II at rear');
    const pair = await waitForState(page, record, { until: (s) => s.modules.join() === 'I,II', timeoutMs: 10_000 }).catch(() => null);
    check(pair !== null && pair.rank === 3, 'walk-through: "Add II at rear" builds the holonomic pair I+II (rank 3)', JSON.stringify(pair?.modules));
    await screenshot(page, 'walk-1-pair');

    // 2. A lone module on the floor, docked behind the pair by keyboard.
    await click(page, 'Lone I');
    const lone = await waitForState(page, record, { until: (s) => s.robots === 2 && s.modules.join() === 'I', timeoutMs: 10_000 }).catch(() => null);
    must(lone !== null, 'walk-through: "Lone I" puts a lone module on the floor, selected');
    const docked = await dockByKeyboard(page, record, h);
    check(docked.inCapture, 'walk-through: driving by keyboard brings the lone module into capture behind robot 1', docked.detail);
    await screenshot(page, 'walk-2-capture');
    if (docked.inCapture) {
        await click(page, 'behind robot 1');
        const locked = await waitForState(page, record, { until: (s) => s.robots === 1 && s.modules.length === 3, timeoutMs: 30_000 }).catch(() => null);
        check(locked !== null, 'walk-through: "behind robot 1" docks it: one robot of three modules', JSON.stringify(await readState(page)));
        const said = (await readState(page)).notice ?? '';
        check(!/modules? \d/.test(said), 'walk-through: the messages name modules as the panel does (M1, M2, ...)', said);
        await screenshot(page, 'walk-3-docked');
    }

    // 3. Play the paper's routine paper-3: it says what it replaced, and Undo is one click away.
    await click(page, 'Routine');
    await click(page, 'paper-3');
    const loaded = await waitForState(page, record, { until: (s) => (s.notice ?? '').includes('paper-3'), timeoutMs: 10_000 }).catch(() => null);
    check(loaded !== null && loaded.notice.includes('replaced'), 'walk-through: loading paper-3 says what it replaced', JSON.stringify(loaded?.notice));
    check(loaded !== null && !loaded.playing && loaded.time === 0, 'walk-through: paper-3 opens paused at its start', JSON.stringify(loaded && { playing: loaded.playing, time: loaded.time }));
    await click(page, 'Play');
    const played = await waitForState(page, record, { until: (s) => s.time > 3, timeoutMs: 60_000 }).catch(() => null);
    check(played !== null && !samePose(played.pose, loaded?.pose ?? [0, 0, 0]), 'walk-through: Play plays paper-3', JSON.stringify(played?.pose));
    await screenshot(page, 'walk-4-paper-3');
    await click(page, 'Pause');

    // 4. Solve "Drive a lone module": the student types their name, reads their own
    // variant's task, and types two twist segments into the routine's boxes.
    await click(page, 'Exercises');
    await click(page, 'Drive a lone module');
    await type(page, 'Your name', 'Ana Lopez');
    const named = await waitForState(page, record, { until: (s) => s.exercise?.id === 'lone-drive' && s.exercise.variant > 0, timeoutMs: 10_000 }).catch(() => null);
    check(named !== null, 'walk-through: a name gives the student their variant', JSON.stringify(named?.exercise));
    await click(page, 'Start');
    const started = await waitForState(page, record, { until: (s) => s.exercise?.id === 'lone-drive' && s.exercise.started, timeoutMs: 10_000 }).catch(() => null);
    const task = started?.exercise?.task ?? '';
    const dx = Number((task.match(/x = (\d+) mm/) ?? [])[1] ?? NaN);
    const left = task.includes('facing left');
    check(Number.isFinite(dx) && (left || task.includes('facing right')), 'walk-through: the task names the distance and the side', task);
    await click(page, '+ Twist segment');
    await click(page, '+ Twist segment');
    await type(page, 'segment 1 vx (mm/s)', '80');
    await type(page, 'segment 1 duration (s)', String(dx / 80));
    await type(page, 'segment 2 vx (mm/s)', '0');
    await type(page, 'segment 2 omega (rad/s)', left ? '0.5' : '-0.5');
    await type(page, 'segment 2 duration (s)', '3.1416');
    await screenshot(page, 'walk-5-routine');
    await click(page, 'Check');
    const verdict = await waitForState(page, record, { until: (s) => s.exercise?.passed !== null && s.exercise?.passed !== undefined, timeoutMs: 60_000 }).catch(() => null);
    check(verdict?.exercise?.passed === true, 'walk-through: the typed routine solves "Drive a lone module"', JSON.stringify(verdict?.exercise));
    await screenshot(page, 'walk-6-solved');

    // 5. Hand in: the page downloads the student's file, and the teachers' CLI grades it
    // by simulating the attempt again against her variant.
    const download = page.waitForEvent('download', { timeout: 15_000 });
    await click(page, 'Hand in…');
    const file = resolve('target/web-e2e/walk-hand-in.json');
    try {
        const d = await download;
        check(d.suggestedFilename() === 'ana-lopez-hand-in.json', 'walk-through: the hand-in is named after the student', d.suggestedFilename());
        await d.saveAs(file);
        const cli = resolve('target/debug/omnimod-sim');
        const graded = JSON.parse(execFileSync(cli, ['exercise', 'grade', file], { encoding: 'utf8' }));
        const mine = graded.students?.[0]?.exercises?.find((e) => e.id === 'lone-drive');
        check(
            graded.students?.[0]?.student === 'Ana Lopez' && mine?.passed === true && mine?.tampered === false,
            'walk-through: the hand-in made in the page grades as passed with `omnimod-sim exercise grade`',
            JSON.stringify(graded),
        );
    } catch (err) {
        check(false, 'walk-through: Hand in downloads a file the CLI grades', String(err.stack ?? err));
    }
    check(record.pageErrors.length === 0, 'walk-through: no page errors', JSON.stringify(record.pageErrors));
    await context.close();
}

// ---------------------------------------------------------------------------------------------
// The controls' map

async function widgets(page) {
    const text = await page.evaluate(() => document.getElementById('omnimod_canvas')?.getAttribute('data-widgets'));
    if (!text) return [];
    return JSON.parse(text).map(([role, name, x, y, w, hgt, enabled]) => ({ role, name, x, y, w, h: hgt, enabled }));
}

export async function widgetsReady(page) {
    for (let i = 0; i < 100; i++) {
        if ((await widgets(page)).length > 0) return;
        await page.waitForTimeout(100);
    }
    throw new Error('the page published no map of its controls (data-widgets)');
}

// The control named `name`, once it is on screen and enabled (the topmost of several).
async function find(page, name, timeoutMs = 15_000) {
    const deadline = Date.now() + timeoutMs;
    for (;;) {
        const all = (await widgets(page)).filter((w) => w.name === name && w.enabled && w.w > 0 && w.h > 0);
        const box = await page.locator('#omnimod_canvas').boundingBox();
        const visible = all.filter((w) => w.y + w.h / 2 > 0 && w.y + w.h / 2 < box.height);
        if (visible.length > 0) {
            visible.sort((a, b) => a.y - b.y);
            return { ...visible[0], box };
        }
        if (all.length > 0) {
            // Below (or above) the fold: scroll its panel with the wheel, as a student does.
            const w = all[0];
            await page.mouse.move(box.x + w.x + Math.min(w.w / 2, 20), box.y + box.height / 2);
            await page.mouse.wheel(0, Math.max(-400, Math.min(400, w.y + w.h / 2 - box.height / 2)));
            await frames(page, 2);
            continue;
        }
        if (Date.now() > deadline) {
            const names = (await widgets(page)).map((w) => w.name);
            throw new Error(`no enabled control named ${JSON.stringify(name)} on screen; there are ${JSON.stringify(names)}`);
        }
        await page.waitForTimeout(100);
    }
}

export async function click(page, name) {
    const w = await find(page, name);
    await page.mouse.click(w.box.x + w.x + w.w / 2, w.box.y + w.y + w.h / 2);
    await frames(page, 2);
}

// Clicks a number box, selects what it holds, types `text` and presses Enter.
async function type(page, name, text) {
    await click(page, name);
    await page.keyboard.press('Control+A');
    await page.keyboard.type(text);
    await page.keyboard.press('Enter');
    await frames(page, 2);
}

// Waits for `n` more frames, or `timeoutMs`: an app at rest draws only on input.
async function frames(page, n, timeoutMs = 1500) {
    const start = (await readFrame(page)) ?? 0;
    for (let i = 0; i < timeoutMs / 50; i++) {
        const f = await readFrame(page);
        if (f !== null && f >= start + n) return;
        await page.waitForTimeout(50);
    }
}

async function readFrame(page) {
    const text = await page.evaluate(() => document.getElementById('omnimod_canvas')?.getAttribute('data-state'));
    try {
        return JSON.parse(text).frame;
    } catch {
        return null;
    }
}

// ---------------------------------------------------------------------------------------------
// Docking by keyboard, as the refusal's advice and the docking guide tell a student: face the
// pair's way and back up well behind it, turn 45 deg towards the socket's axis, drive until
// the module's centre is on the axis, turn back, then creep in with Shift held, steering
// the male tip onto the axis, until the coupler's tolerances are met.
//
// The state gives the tip's place in the socket's frame (gap to go, lateral offset, left
// positive) and the heading difference; the tip is `reach` mm ahead of the module's centre,
// measured from the tip's own move while the module turns on the spot.

async function dockByKeyboard(page, record, h) {
    await page.focus('#omnimod_canvas');
    const limits = { lateral: 6, heading: 5, gap: 12 };
    const capture = async () => ((await h.readState(page)).captures ?? []).find((x) => x.behind === 1);
    const log = (what, c) => console.log(`  ..    ${what}: gap ${c.gap.toFixed(1)} mm, lateral ${c.lateral.toFixed(1)} mm, heading ${c.heading.toFixed(1)} deg`);
    let taps = 0;
    const turnTo = async (want, fine) => {
        for (let c = await capture(); c && Math.abs(want - c.heading) > (fine ? 0.8 : 2) && taps < MAX_TAPS; c = await capture()) {
            const error = want - c.heading;
            await tap_(page, [error > 0 ? 'q' : 'e'], Math.abs(error) > 15 ? 300 : 100, fine || Math.abs(error) < 6);
            taps++;
        }
        return capture();
    };
    let c = await capture();
    if (!c) return { inCapture: false, detail: 'no capture measure in the state' };
    log('start', c);
    // 1. Face the pair's way, and back up well behind it.
    c = await turnTo(0, false);
    while (c.gap < Math.abs(c.lateral) + 250 && taps < MAX_TAPS) {
        await tap_(page, ['s'], 400);
        taps++;
        c = await capture();
    }
    log('behind', c);
    // 2. Turn towards the axis; the tip's move gives its reach ahead of the centre.
    const before = c;
    const slant = c.lateral > 0 ? -45 : 45;
    c = await turnTo(slant, false);
    const turned = ((c.heading - before.heading) * Math.PI) / 180;
    const moved = Math.hypot(c.gap - before.gap, c.lateral - before.lateral);
    const reach = moved / Math.max(1e-3, 2 * Math.abs(Math.sin(turned / 2)));
    console.log(`  ..    the male tip is ${reach.toFixed(0)} mm ahead of the centre`);
    // 3. Drive until the centre is on the axis: the tip is then reach * sin(heading) off it.
    const centreOff = (x) => x.lateral - reach * Math.sin((x.heading * Math.PI) / 180);
    while (Math.abs(centreOff(c)) > 4 && taps < MAX_TAPS) {
        await tap_(page, ['w'], Math.abs(centreOff(c)) > 60 ? 300 : 100, Math.abs(centreOff(c)) < 40);
        taps++;
        c = await capture();
        if (Math.sign(centreOff(c)) !== Math.sign(centreOff(before)) && Math.abs(centreOff(c)) > 4) break;
    }
    log('on the axis', c);
    // 4. Turn back, then 5. creep in, steering the tip onto the axis.
    c = await turnTo(0, true);
    log('turned back', c);
    while (taps < MAX_TAPS) {
        c = await capture();
        if (Math.abs(c.lateral) <= limits.lateral * 0.7 && Math.abs(c.heading) <= limits.heading * 0.7 && Math.abs(c.gap) <= limits.gap * 0.8) {
            log('in capture', c);
            return { inCapture: true, detail: JSON.stringify(c) };
        }
        if (c.gap < -limits.gap * 0.8) {
            return { inCapture: false, detail: `went past the seat: ${JSON.stringify(c)}` };
        }
        // Straight on while the tip is well inside the tolerance; otherwise aim at a spot
        // 150 mm ahead on the axis (a nearer one makes the tip swing across it).
        const want = Math.abs(c.lateral) <= limits.lateral * 0.4 ? 0 : (Math.atan2(-c.lateral, Math.max(150, c.gap)) * 180) / Math.PI;
        const aim = Math.max(-limits.heading * 0.5, Math.min(limits.heading * 0.5, want));
        if (Math.abs(aim - c.heading) > 0.8) {
            await tap_(page, [aim > c.heading ? 'q' : 'e'], 60, true);
        } else {
            // Briskly while far, slowly (Shift) for the last few centimetres.
            await tap_(page, ['w'], c.gap > 80 ? 150 : 60, c.gap <= 80);
        }
        taps++;
        if (taps % 20 === 0) log(`creeping (${taps} taps)`, c);
    }
    return { inCapture: false, detail: `gave up after ${MAX_TAPS} taps at ${JSON.stringify(c)}` };
}

// Holds `keys` for about `ms` (at least two frames), with Shift if `fine`, then lets go
// and waits a frame so the state has seen the robot stop.
async function tap_(page, keys, ms, fine = false) {
    if (fine) await page.keyboard.down('Shift');
    for (const k of keys) await page.keyboard.down(k);
    const start = await readFrame(page);
    await page.waitForTimeout(ms);
    for (let i = 0; i < 40 && (await readFrame(page)) < start + 2; i++) await page.waitForTimeout(25);
    const held = await readFrame(page);
    for (const k of keys) await page.keyboard.up(k);
    if (fine) await page.keyboard.up('Shift');
    // The key's release is input: at least one frame follows it, and the robot stops there.
    for (let i = 0; i < 40 && (await readFrame(page)) <= held; i++) await page.waitForTimeout(25);
    await page.waitForTimeout(30);
}

// ---------------------------------------------------------------------------------------------

function samePose(a, b) {
    return a.every((v, i) => Math.abs(v - b[i]) < 1e-6);
}

// A link's value: `z.` and the deflated file in base64url, or the file's base64url alone.
function decodeLink(link) {
    const text = link.slice('#scenario='.length);
    const deflated = text.startsWith('z.');
    const bytes = Buffer.from((deflated ? text.slice(2) : text).replace(/-/g, '+').replace(/_/g, '/'), 'base64');
    return (deflated ? inflateRawSync(bytes) : bytes).toString('utf8');
}

function encodeLink(text) {
    return Buffer.from(text, 'utf8').toString('base64').replace(/\+/g, '-').replace(/\//g, '_').replace(/=+$/, '');
}
