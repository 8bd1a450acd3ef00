// Measures the replay page in Debian's headless Chromium (software rendering: --disable-gpu):
// page size, time from navigation to the first drawn frame, the time one redraw takes (in the
// page, at successive times) and the interval between animation frames during playback at
// 10x, for a run folder made with `swarmplan sim --replay`. docs/PERFORMANCE.md
// has the figures and the commands. Usage:
//   node bench/viewer_pages.mjs RUN_DIR [FRAMES]
import { statSync } from 'node:fs';
import { resolve } from 'node:path';
import { pathToFileURL } from 'node:url';
import { launchBrowser, pageErrors } from '../tests/browser/cdp.mjs';

const [dir, framesArg] = process.argv.slice(2);
if (!dir) { console.error('usage: viewer_pages.mjs RUN_DIR [FRAMES]'); process.exit(2); }
const file = resolve(dir, 'replay.html');
const url = pathToFileURL(file).href;
const browser = await launchBrowser();
try {
  const page = await browser.newPage(1300, 1100);
  const started = Date.now();
  await page.send('Page.navigate', { url });
  await page.waitFor("document.body && document.body.dataset.ready === '1'", 120000);
  const openMs = Date.now() - started;
  // Redraws at successive times (as playback does, frame by frame), timed in the page; then
  // real playback at 10x for two seconds, counting animation frames.
  const result = await page.evaluate(`(async () => {
    const v = swarmplanViewer, frames = ${Number(framesArg ?? 300)};
    const end = Number(document.getElementById('seek').max);
    const times = [];
    for (let i = 0; i < frames; ++i) {
      const t0 = performance.now();
      v.seek(end * i / frames);
      await new Promise((r) => requestAnimationFrame(r));
      times.push(performance.now() - t0);
    }
    const work = [];
    for (let i = 0; i < frames; ++i) {
      const t0 = performance.now();
      v.seek(end * i / frames);
      work.push(performance.now() - t0);
    }
    work.sort((a, b) => a - b); times.sort((a, b) => a - b);
    const q = (a, p) => a[Math.min(a.length - 1, Math.floor(p * a.length))];
    return { redrawMedian: q(work, 0.5), redrawP95: q(work, 0.95), frameMedian: q(times, 0.5), frameP95: q(times, 0.95) };
  })()`);
  // Playback as a user sees it: 10x from the start for three seconds, every animation frame's
  // interval (the redraw plus Chromium's own work; 16.7 ms is 60 frames per second).
  const playback = await page.evaluate(`(async () => {
    swarmplanViewer.seek(0);
    document.getElementById('play').click();
    const gaps = [];
    let last = await new Promise((r) => requestAnimationFrame(r));
    const end = last + 3000;
    while (last < end) { const now = await new Promise((r) => requestAnimationFrame(r)); gaps.push(now - last); last = now; }
    document.getElementById('play').click();
    gaps.sort((a, b) => a - b);
    return { playbackFrames: gaps.length, playbackMedianMs: gaps[gaps.length >> 1], playbackP95Ms: gaps[Math.floor(gaps.length * 0.95)] };
  })()`);
  Object.assign(result, playback);
  const rovers = await page.evaluate("JSON.parse(document.getElementById('meta').textContent).rovers");
  console.log(JSON.stringify({ file, bytes: statSync(file).size, rovers, openMs, ...result,
                               errors: pageErrors(page.events) }, null, 1));
} finally {
  await browser.close();
}
