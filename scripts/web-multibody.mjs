// The multibody model in the page, in headless Chromium on WebGL2: a student opens the
// paper's routine paper-2, picks "Multibody" in the physics panel and plays it, with the
// mouse on the canvas at the controls' places (the page opened with `?e2e` publishes them,
// as for the walk-through). The page's data-state says the model, the real-time ratio the
// app keeps (simulated over wall time: the page paces its frames by performance.now()) and
// the battery energy used; the robot must move and the energy grow. Screenshots:
// multibody-*.png.

import { click, widgetsReady } from './web-walkthrough.mjs';

export async function runMultibody(h) {
    const { browser, serverUrl, newContext, openPage, waitForState, readState, screenshot, check, must } = h;
    console.log('\n--- multibody (webgl2)');
    const context = await newContext(browser);
    const { page, record } = await openPage(context, 'multibody');
    await page.goto(new URL('?e2e', serverUrl).href, { waitUntil: 'load' });
    const first = await waitForState(page, record);
    must(first.model === 'kinematic', 'multibody: the page opens in the kinematic model', JSON.stringify(first.model));
    check(first.energy === null, 'multibody: the kinematic model reports no battery energy (it has no motors)', JSON.stringify(first.energy));
    check(first.realtime === 1, 'multibody: at rest the real-time ratio is 1', JSON.stringify(first.realtime));
    await widgetsReady(page);

    await click(page, 'Routine');
    await click(page, 'paper-2');
    const loaded = await waitForState(page, record, { until: (s) => s.modules.length === 2 && s.tab === 'Routine', timeoutMs: 10_000 }).catch(() => null);
    must(loaded !== null, 'multibody: paper-2 opens its pair in the Routine tab', JSON.stringify(await readState(page)));
    await click(page, 'Physics: model and parameters');
    await click(page, 'Multibody');
    const picked = await waitForState(page, record, { until: (s) => s.model === 'multibody', timeoutMs: 10_000 }).catch(() => null);
    must(picked !== null, 'multibody: "Multibody" in the physics panel switches the model', JSON.stringify((await readState(page)).model));
    check(picked.energy === 0, 'multibody: the energy count starts at 0 J', JSON.stringify(picked.energy));
    await screenshot(page, 'multibody-picked');
    // Closed again, so the player is on screen as the student left it.
    await click(page, 'Physics: model and parameters');

    await click(page, 'Play');
    const wallStart = Date.now();
    const startFrame = (await readState(page)).frame;
    // A second of routine; software rendering on a busy machine may run it far slower than
    // real time (the state's realtime says how much slower; the check is that it plays).
    const played = await waitForState(page, record, { until: (s) => s.time >= 1, timeoutMs: 120_000 }).catch(() => null);
    const wall = (Date.now() - wallStart) / 1000;
    must(played !== null, 'multibody: Play plays paper-2 for 1 s of routine', JSON.stringify(await readState(page)));
    await screenshot(page, 'multibody-played');
    const moved = Math.hypot(played.pose[0] - picked.pose[0], played.pose[1] - picked.pose[1]);
    const fps = (played.frame - startFrame) / Math.max(wall, 1e-3);
    console.log(
        `  ${played.time.toFixed(2)} s of paper-2 in the multibody model took ${wall.toFixed(1)} s of wall time at ${fps.toFixed(1)} frames/s; ` +
            `the app's real-time ratio ${played.realtime.toFixed(2)}; ${moved.toFixed(1)} mm moved; ${played.energy} J used`,
    );
    check(played.model === 'multibody', 'multibody: the state names the model while it plays', JSON.stringify(played.model));
    check(moved > 20, 'multibody: the robot moves', `${moved.toFixed(1)} mm`);
    check(
        Number.isFinite(played.realtime) && played.realtime > 0 && played.realtime <= 1,
        'multibody: the state gives the real-time ratio (0 to 1)',
        JSON.stringify(played.realtime),
    );
    check(Number.isFinite(played.energy) && played.energy > 0, 'multibody: the battery energy used grows', JSON.stringify(played.energy));
    const later = await waitForState(page, record, { until: (s) => s.time >= played.time + 0.25, timeoutMs: 60_000 }).catch(() => null);
    check(later !== null && later.energy > played.energy, 'multibody: and keeps growing while the routine drives', JSON.stringify([played.energy, later?.energy]));
    check(record.pageErrors.length === 0, 'multibody: no page errors', JSON.stringify(record.pageErrors));
    await context.close();
    return { wallSeconds: wall, framesPerSecond: fps, realtime: played.realtime, energy: played.energy };
}
