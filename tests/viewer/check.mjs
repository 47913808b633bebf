// SPDX-License-Identifier: GPL-3.0-or-later
// The viewer in headless Chromium (Debian's, driven by playwright-core): loads a bundle without
// console errors, shows the right frame after a seek (the key vertices drawn where the bundle
// puts them, in the markers' colours), keeps the frame on the audio clock while playing, and
// leaves a screenshot. Prints one line per check; exits 1 on the first failure.
//
//   node check.mjs URL SCREENSHOT.png [--no-play]
//
// --no-play: loading, seeking and the screenshot only (a bundle whose drawing speed in software
// WebGL says nothing about the viewer, e.g. a finer mesh).
import { chromium } from 'playwright-core';

const [url, screenshot, mode] = process.argv.slice(2);
const play = mode !== '--no-play';
const fail = (msg) => { console.log(`FAIL ${msg}`); process.exitCode = 1; throw new Error(msg); };
const base = ['--no-sandbox', '--autoplay-policy=no-user-gesture-required', '--enable-unsafe-swiftshader', '--use-angle=swiftshader'];
// Without these three, headless Chromium runs no animation frames at all; with them, it takes
// no screenshots: so the checks run in one browser and the screenshot is taken in another.
const animating = ['--disable-gpu-vsync', '--disable-frame-rate-limit', '--run-all-compositor-stages-before-draw'];
const launch = (args) => chromium.launch({ executablePath: process.env.CHROMIUM || '/usr/bin/chromium', args });
const browser = await launch([...base, ...animating]);
try {
  const page = await browser.newPage({ viewport: { width: 1000, height: 800 } });
  const errors = [];
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  page.on('pageerror', (e) => errors.push(e.message));
  await page.goto(url);
  await page.waitForFunction(() => window.glossa !== undefined, null, { polling: 100 });
  const info = await page.evaluate(async () => { const g = await window.glossa; return { fps: g.manifest.fps, frames: g.manifest.frames }; });
  await page.waitForTimeout(300);
  if (errors.length) fail(`console errors: ${errors.join(' | ')}`);
  console.log(`ok loaded: ${info.frames} frames at ${info.fps} fps, no console errors`);

  // Seeking: the frame for the time, its key vertices as the bundle has them, drawn in place.
  const duration = info.frames / info.fps;
  for (const t of [0, 0.37, duration / 2, duration - 0.01]) {
    const r = await page.evaluate(async (time) => {
      const g = await window.glossa;
      const f = g.seek(time);
      const keys = g.renderedKeys();
      return { f, keys, data: g.dataKeys(f), colours: g.markerColours(), pixels: keys.map((k) => g.pixelAt(k.screen[0], k.screen[1])), size: g.canvasSize() };
    }, t);
    const want = Math.min(info.frames - 1, Math.floor(t * info.fps + 1e-6));
    if (r.f !== want) fail(`seek ${t}: frame ${r.f}, expected ${want}`);
    r.keys.forEach((k, i) => {
      const d = Math.hypot(...k.world.map((v, j) => v - r.data[i].world[j]));
      const dm = Math.hypot(...k.marker.map((v, j) => v - r.data[i].world[j]));
      if (d > 1e-4 || dm > 1e-4) fail(`seek ${t}: ${k.name} drawn ${d.toFixed(6)} mm (marker ${dm.toFixed(6)}) from the bundle's frame ${want}`);
      const [x, y] = k.screen;
      if (!(x >= 0 && y >= 0 && x < r.size[0] && y < r.size[1])) fail(`seek ${t}: ${k.name} off screen at ${x}, ${y}`);
      const px = r.pixels[i], c = r.colours[i];
      if (Math.hypot(px[0] - c[0], px[1] - c[1], px[2] - c[2]) > 60) fail(`seek ${t}: pixel under ${k.name} is ${px}, marker colour ${c}`);
    });
    console.log(`ok seek ${t.toFixed(3)} s -> frame ${r.f}; keys drawn at the bundle's positions in their colours`);
  }

  // Playing: the frame on screen is the frame of the audio clock. Every sample checks that the
  // frame drawn is the frame of the audio time it was drawn at (exactly), and measures how far the
  // audio has moved on since (the drawing latency). Software WebGL on a shared machine stalls now
  // and then, so the latency is judged by its median (at most one frame) and the share within one
  // frame and the worst are reported. Sampling starts after the audio has settled.
  // Headless Chromium sometimes stops running animation frames for a second or more; such a run
  // says nothing about the viewer, so the measurement is repeated up to five times.
  const playOnce = async () => {
    await page.evaluate(async () => { const g = await window.glossa; g.pause(); g.seek(0); await g.play(); });
    await page.waitForTimeout(300);
    let worst = 0, within = 0, n = 0, first = null, last = null;
    const lags = [];
    for (let i = 0; i < 20; i++) {
      await page.waitForTimeout(70);
      const s = await page.evaluate(async () => (await window.glossa).state());
      if (!s.playing) break;
      const clockFrame = Math.min(info.frames - 1, Math.floor((s.audio ?? s.clock) * info.fps + 1e-6));
      const drawnFrame = Math.min(info.frames - 1, Math.floor(s.shownAt * info.fps + 1e-6));
      if (drawnFrame !== s.frame) fail(`frame ${s.frame} drawn for audio time ${s.shownAt}`);
      const lag = Math.abs(clockFrame - s.frame);
      worst = Math.max(worst, lag); within += lag <= 1; n++; lags.push(lag);
      first ??= s; last = s;
    }
    if (n < 5) return { stopped: n };
    if (!(last.audio > first.audio)) fail(`the audio clock did not advance (${first.audio} -> ${last.audio})`);
    lags.sort((x, y) => x - y);
    return { median: lags[Math.floor(lags.length / 2)], within, n, worst, from: first.audio, to: last.audio };
  };
  // A run that stopped early (the page stalled past the end of the 2.9 s of audio) is a stall
  // like a long lag: tried again, up to five times in all.
  let r, good = !play;
  for (let attempt = 1; attempt <= 5 && !good; attempt++) {
    r = await playOnce();
    if (r.stopped !== undefined) {
      console.log(`-- playing (attempt ${attempt}): stopped after ${r.stopped} samples`);
      continue;
    }
    good = r.median <= 1;
    console.log(`${good ? 'ok' : '--'} playing (attempt ${attempt}): audio ${r.from.toFixed(3)} -> ${r.to.toFixed(3)} s; every frame drawn for its audio time; median lag ${r.median} frame, within one in ${r.within} of ${r.n} samples (worst ${r.worst})`);
  }
  if (!play) console.log('-- playing not checked (--no-play)');
  if (!good) fail(r.stopped !== undefined ? `playing stopped after ${r.stopped} samples in five attempts`
                                          : `median lag of the frame behind the audio clock ${r.median} frames in five attempts`);
  await page.evaluate(async () => (await window.glossa).pause());
  if (errors.length) fail(`console errors: ${errors.join(' | ')}`);
} finally {
  await browser.close();
}
const still = await launch(base);
try {
  const page = await still.newPage({ viewport: { width: 1000, height: 800 } });
  await page.goto(url);
  await page.waitForFunction(() => window.glossa !== undefined, null, { polling: 100 });
  await page.evaluate(async () => { const g = await window.glossa; g.freeze(true); g.seek(0.5); });
  await page.screenshot({ path: screenshot });
  console.log(`ok screenshot ${screenshot}`);
} finally {
  await still.close();
}
