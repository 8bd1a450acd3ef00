// Browser test of `swarmplan view` pages (docs/VIEWER.md), in Debian's headless Chromium over
// the DevTools protocol (cdp.mjs). Usage:
//   node --experimental-websocket view_pages.mjs SWARMPLAN_BINARY SCRATCH_DIR
// A short real run (--replay) and a plan: no console errors, no request leaves the file; the
// run page's `score` at #t=0, mid-run and at the end equals trace.csv's collected; a
// screenshot shows each rover's state colour within 3 px of where trace.csv puts it (and not
// 0.6 m beside it); clicking a rover shows its counters as summary.json has them at the end;
// play advances the frame; the plan page shows every part's colour inside that part only;
// the sweep page draws one panel per setting.
import { execFileSync } from 'node:child_process';
import { mkdirSync, readFileSync, rmSync } from 'node:fs';
import { resolve } from 'node:path';
import { pathToFileURL } from 'node:url';
import { foreignRequests, launchBrowser, pageErrors } from './cdp.mjs';

const [binary, scratchArg] = process.argv.slice(2);
if (!binary || !scratchArg) { console.error('usage: view_pages.mjs SWARMPLAN_BINARY SCRATCH_DIR'); process.exit(2); }
const scratch = resolve(scratchArg);
rmSync(scratch, { recursive: true, force: true });
mkdirSync(scratch, { recursive: true });
const run = (...args) => execFileSync(resolve(binary), args, { cwd: scratch, encoding: 'utf8' });

let failures = 0;
const check = (ok, message) => {
  console.log(`${ok ? 'ok  ' : 'FAIL'} ${message}`);
  if (!ok) failures += 1;
};

run('sim', '--scenario', 'swarmathon-prelim-rocks', '--distribution', 'clustered', '--minutes', '4',
    '--seed', '3', '--replay', '--out', 'run');
run('partition', '--field', 'swarmathon-prelim-rocks', '--rovers', '5', '--out', 'plan.json');
run('view', '--plan', 'plan.json', '--out', 'plan.html');
run('sweep', '--strategies', 'random-walk,ddsa', '--rovers', '3', '--seeds', '1-2', '--minutes', '2',
    '--profiles', 'swarmathon,ideal', '--no-plots', '--out', 'sweep');
run('view', '--sweep', 'sweep');

// trace.csv, read here on its own: frames of {t, rows: [{x, y, state, collected}]}.
const lines = readFileSync(`${scratch}/run/trace.csv`, 'utf8').trim().split('\n').slice(1);
const frames = [];
const stateOrder = [];
for (const line of lines) {
  const [t, rover, x, y, , state, , collected] = line.split(',');
  if (!stateOrder.includes(state)) stateOrder.push(state);
  if (!frames.length || frames[frames.length - 1].t !== Number(t)) frames.push({ t: Number(t), rows: [] });
  frames[frames.length - 1].rows[Number(rover)] = { x: Number(x), y: Number(y), state, collected: Number(collected) };
}
const summary = JSON.parse(readFileSync(`${scratch}/run/summary.json`, 'utf8'));
const last = frames[frames.length - 1];
check(last.rows[0].collected === summary.collected && summary.collected > 0,
      `the run collected ${summary.collected} cubes (trace ${last.rows[0].collected})`);

const near = (a, b, tolerance) => Math.abs(a[0] - b[0]) + Math.abs(a[1] - b[1]) + Math.abs(a[2] - b[2]) <= tolerance;
const hex = (h) => [parseInt(h.slice(1, 3), 16), parseInt(h.slice(3, 5), 16), parseInt(h.slice(5, 7), 16)];
const found = (image, px, py, colour, radius) => {
  for (let dy = -radius; dy <= radius; ++dy)
    for (let dx = -radius; dx <= radius; ++dx)
      if (near(image.at(px + dx, py + dy), colour, 24)) return true;
  return false;
};

const browser = await launchBrowser();
try {
  // ------------------------------------------------------------------ the run page
  const runUrl = pathToFileURL(`${scratch}/run/replay.html`).href;
  const page = await browser.newPage(1300, 1100);
  await page.send('Page.navigate', { url: `${runUrl}#t=0` });
  await page.waitFor("document.body && document.body.dataset.ready === '1'");
  const score = () => page.evaluate("document.getElementById('score').textContent");
  check(Number(await score()) === frames[0].rows[0].collected, `#t=0: score ${await score()} = trace ${frames[0].rows[0].collected}`);

  const mid = frames.find((f) => f.rows[0].collected > 0 && f.rows[0].collected < summary.collected) ??
              frames[Math.floor(frames.length / 2)];
  for (const [label, frame] of [['mid-run', mid], ['end', last]]) {
    await page.evaluate(`location.hash = '#t=${frame.t}'`);
    await page.waitFor(`document.body.dataset.time === '${frame.t}'`);
    check(Number(await score()) === frame.rows[0].collected,
          `#t=${frame.t} (${label}): score ${await score()} = trace ${frame.rows[0].collected}`);
  }

  // Opened at a moment: the page starts there.
  const opened = await browser.newPage(1300, 1100);
  await opened.send('Page.navigate', { url: `${runUrl}#t=${mid.t}` });
  await opened.waitFor("document.body && document.body.dataset.ready === '1'");
  check(await opened.evaluate('document.body.dataset.time') === String(mid.t) &&
        Number(await opened.evaluate("document.getElementById('score').textContent")) === mid.rows[0].collected,
        `opened at #t=${mid.t}: shows t = ${await opened.evaluate('document.body.dataset.time')}, score = trace ${mid.rows[0].collected}`);
  check(pageErrors(opened.events).length === 0, 'run page opened at a moment: no console errors');
  await opened.close();
  await page.send('Page.bringToFront');

  // Rovers where trace.csv puts them, at a moment when they are apart.
  const apart = frames.filter((f) => f.rows.every((a, i) => f.rows.every((b, j) => i === j || Math.hypot(a.x - b.x, a.y - b.y) > 1.2)));
  const shot = apart[Math.floor(apart.length / 2)] ?? mid;
  await page.evaluate(`location.hash = '#t=${shot.t}'`);
  await page.waitFor(`document.body.dataset.time === '${shot.t}'`);
  const geometry = await page.evaluate(`(() => { const c = document.getElementById('field'); const r = c.getBoundingClientRect();
    const v = swarmplanViewer.view; return { left: r.left + c.clientLeft, top: r.top + c.clientTop, k: c.clientWidth / c.width, scale: v.scale, ox: v.ox, oy: v.oy }; })()`);
  const toPixel = (x, y) => [geometry.left + geometry.k * (geometry.ox + geometry.scale * x),
                             geometry.top + geometry.k * (geometry.oy - geometry.scale * y)];
  const image = await page.screenshot();
  for (const [i, row] of shot.rows.entries()) {
    const colour = hex(await page.evaluate(`swarmplanViewer.stateColour(${JSON.stringify(row.state)}, ${stateOrder.indexOf(row.state)})`));
    const [px, py] = toPixel(row.x, row.y);
    check(found(image, px, py, colour, 3), `t=${shot.t}: rover ${i} (${row.state}) drawn at (${px.toFixed(0)}, ${py.toFixed(0)})`);
    const [qx, qy] = toPixel(row.x + 0.6, row.y);
    check(!found(image, qx, qy, colour, 1), `t=${shot.t}: rover ${i}'s colour not 0.6 m beside it`);
  }

  // A rover's counters at the end, as summary.json has them.
  await page.evaluate(`location.hash = '#t=${last.t}'`);
  await page.waitFor(`document.body.dataset.time === '${last.t}'`);
  for (const stats of summary.rovers_stats) {
    await page.evaluate(`swarmplanViewer.select(${stats.id})`);
    const counters = await page.evaluate(`Object.fromEntries([...document.querySelectorAll('#rover-counters tr')].map((tr) => [tr.cells[0].textContent, tr.cells[1].textContent]))`);
    check(Number(counters.pickups) === stats.pickups && Number(counters['drop-offs']) === stats.dropoffs &&
          Number(counters['failed grabs']) === stats.failed_grabs,
          `rover ${stats.id}: counters ${JSON.stringify(counters)} match summary.json`);
  }
  // Play from the start at 1000x: the frame advances.
  await page.evaluate(`location.hash = '#t=0'`);
  await page.waitFor(`document.body.dataset.frame === '0'`);
  await page.evaluate(`document.getElementById('speed').value = '1000'; document.getElementById('speed').dispatchEvent(new Event('change')); document.getElementById('play').click()`);
  await page.waitFor(`Number(document.body.dataset.frame) > 5`, 5000).then(() => check(true, 'play advances the frames'),
                                                                            (e) => check(false, `play: ${e.message}`));
  check(pageErrors(page.events).length === 0, `run page: no console errors ${JSON.stringify(pageErrors(page.events))}`);
  check(foreignRequests(page.events, runUrl).length === 0, `run page: no request leaves the file ${JSON.stringify(foreignRequests(page.events, runUrl))}`);

  // ------------------------------------------------------------------ the plan page
  const plan = JSON.parse(readFileSync(`${scratch}/plan.json`, 'utf8'));
  const planUrl = pathToFileURL(`${scratch}/plan.html`).href;
  const planView = await browser.newPage(1300, 1100);
  await planView.send('Page.navigate', { url: planUrl });
  await planView.waitFor("document.body && document.body.dataset.ready === '1'");
  const pg = await planView.evaluate(`(() => { const c = document.getElementById('field'); const r = c.getBoundingClientRect();
    const v = swarmplanViewer.view; return { left: r.left + c.clientLeft, top: r.top + c.clientTop, k: c.clientWidth / c.width, scale: v.scale, ox: v.ox, oy: v.oy }; })()`);
  const planPixel = (x, y) => [pg.left + pg.k * (pg.ox + pg.scale * x), pg.top + pg.k * (pg.oy - pg.scale * y)];
  const planImage = await planView.screenshot();
  const inside = (ring, x, y) => {
    let c = false;
    for (let i = 0, j = ring.length - 1; i < ring.length; j = i++)
      if ((ring[i][1] > y) !== (ring[j][1] > y) && x < ring[i][0] + (ring[j][0] - ring[i][0]) * (y - ring[i][1]) / (ring[j][1] - ring[i][1])) c = !c;
    return c;
  };
  const inPart = (part, x, y) => part.pieces.some((p) => inside(p.outer, x, y) && !(p.holes ?? []).some((h) => inside(h, x, y)));
  // Points 0.08 m or more inside a part (so that no edge pixel blends two parts).
  const deepIn = (part, x, y) => [[0, 0], [0.08, 0], [-0.08, 0], [0, 0.08], [0, -0.08]].every(([dx, dy]) => inPart(part, x + dx, y + dy));
  const xs = plan.field.outer.map((p) => p[0]), ys = plan.field.outer.map((p) => p[1]);
  const samplesOf = (part) => {
    const out = [];
    for (let x = Math.min(...xs); x < Math.max(...xs); x += 0.25)
      for (let y = Math.min(...ys); y < Math.max(...ys); y += 0.25) if (deepIn(part, x, y)) out.push([x, y]);
    return out;
  };
  const colours = [];
  for (let i = 0; i < plan.parts.length; ++i) colours.push(await planView.evaluate(`swarmplanViewer.partColour(${i})`));
  for (const [i, part] of plan.parts.entries()) {
    const own = samplesOf(part).filter(([x, y]) => near(planImage.at(...planPixel(x, y)), colours[i], 6)).length;
    const foreign = plan.parts.filter((_, j) => j !== i).flatMap(samplesOf)
      .filter(([x, y]) => near(planImage.at(...planPixel(x, y)), colours[i], 6)).length;
    check(own > 10 && foreign === 0, `plan part ${i} (rover ${part.rover}): its colour at ${own} points inside it, ${foreign} in other parts`);
  }
  check(await planView.evaluate("document.querySelectorAll('#parts tr').length") === plan.parts.length + 1, 'plan page: a table row per part');
  check(pageErrors(planView.events).length === 0, `plan page: no console errors ${JSON.stringify(pageErrors(planView.events))}`);
  check(foreignRequests(planView.events, planUrl).length === 0, 'plan page: no request leaves the file');

  // ------------------------------------------------------------------ the sweep page
  const sweepSummary = JSON.parse(readFileSync(`${scratch}/sweep/summary.json`, 'utf8'));
  const sweepUrl = pathToFileURL(`${scratch}/sweep/sweep.html`).href;
  const sweepView = await browser.newPage(1300, 1100);
  await sweepView.send('Page.navigate', { url: sweepUrl });
  await sweepView.waitFor("document.body && document.body.dataset.ready === '1'");
  const panels = await sweepView.evaluate("document.querySelectorAll('section.panel').length");
  const rows = await sweepView.evaluate("document.querySelectorAll('section.panel tr').length");
  const settings = new Set(sweepSummary.cells.map((c) => [c.scenario, c.profile, c.behaviour, c.distribution, c.rovers, c.minutes, c.params].join('|')));
  check(settings.size > 0 && panels === settings.size && rows === sweepSummary.cells.length + panels,
        `sweep page: ${panels} panels for ${settings.size} settings, ${rows} table rows for ${sweepSummary.cells.length} cells`);
  const inked = await sweepView.evaluate(`[...document.querySelectorAll('canvas.curves')].every((c) => {
    const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data; let n = 0;
    for (let i = 0; i < d.length; i += 4) n += d[i + 3] > 0 && (d[i] !== d[i + 1] || d[i + 1] !== d[i + 2]);
    return n > 100; })`);
  check(inked, 'sweep page: every panel has coloured curves');
  check(pageErrors(sweepView.events).length === 0, `sweep page: no console errors ${JSON.stringify(pageErrors(sweepView.events))}`);
  check(foreignRequests(sweepView.events, sweepUrl).length === 0, 'sweep page: no request leaves the file');
} finally {
  await browser.close();
}
console.log(failures ? `view_pages: ${failures} check(s) failed` : 'view_pages: all checks passed');
process.exit(failures ? 1 : 0);
