// SPDX-License-Identifier: GPL-3.0-or-later
// The glossa tongue viewer: one sentence's tongue (a bundle from recipes/steps/make_viewer_bundle.sh)
// played with its sound. The audio element is the clock: the frame shown is always the frame of
// the audio's current time, so picture and sound cannot drift apart.
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';

const base = new URLSearchParams(location.search).get('bundle') || './';
const $ = (id) => document.getElementById(id);

async function fetchJson(name) {
  const r = await fetch(base + name);
  if (!r.ok) throw new Error(`${name}: ${r.status}`);
  return r.json();
}
async function fetchFloats(name) {
  const r = await fetch(base + name);
  if (!r.ok) throw new Error(`${name}: ${r.status}`);
  return new Float32Array(await r.arrayBuffer());
}

// A clock that is the audio's when there is audio, and the page's otherwise.
class Clock {
  constructor(audio, duration) {
    this.audio = audio; this.duration = duration; this.rate = 1;
    this.playing = false; this.origin = 0; this.offset = 0;
  }
  time() {
    if (this.audio) return this.audio.currentTime;
    return this.playing ? Math.min(this.duration, this.offset + (performance.now() - this.origin) / 1000 * this.rate) : this.offset;
  }
  async play() {
    if (this.time() >= this.duration - 1e-3) this.seek(0);
    if (this.audio) { this.audio.playbackRate = this.rate; await this.audio.play(); }
    else { this.origin = performance.now(); }
    this.playing = true;
  }
  pause() {
    if (this.audio) this.audio.pause(); else this.offset = this.time();
    this.playing = false;
  }
  seek(t) {
    t = Math.max(0, Math.min(this.duration, t));
    if (this.audio) this.audio.currentTime = t;
    this.offset = t; this.origin = performance.now();
  }
  setRate(r) { this.offset = this.time(); this.origin = performance.now(); this.rate = r; if (this.audio) this.audio.playbackRate = r; }
}

function makePlot(canvas, m, pred, ref) {
  const W = canvas.width = canvas.clientWidth * devicePixelRatio;
  const H = canvas.height = canvas.clientHeight * devicePixelRatio;
  const back = document.createElement('canvas');
  back.width = W; back.height = H;
  const g = back.getContext('2d');
  const ch = m.tracks.channels, n = ch.length, rate = m.tracks.rate;
  const frames = pred.length / n, duration = m.frames / m.fps;
  const lane = H / n, left = 50 * devicePixelRatio;
  const x = (t) => left + (W - left) * t / duration;
  g.font = `${11 * devicePixelRatio}px sans-serif`;
  for (let c = 0; c < n; c++) {
    let lo = Infinity, hi = -Infinity;
    for (const a of [pred, ref]) if (a) for (let i = c; i < a.length; i += n) { lo = Math.min(lo, a[i]); hi = Math.max(hi, a[i]); }
    const pad = (hi - lo) * 0.1 + 1e-6, y = (v) => lane * (c + 1) - (v - lo + pad) / (hi - lo + 2 * pad) * lane;
    g.fillStyle = '#555'; g.fillText(ch[c], 4, lane * c + lane / 2);
    g.strokeStyle = '#eee'; g.beginPath(); g.moveTo(left, lane * (c + 1)); g.lineTo(W, lane * (c + 1)); g.stroke();
    for (const [a, color] of [[ref, '#222'], [pred, '#c0392b']]) {
      if (!a) continue;
      g.strokeStyle = color; g.lineWidth = devicePixelRatio; g.beginPath();
      for (let i = 0; i < a.length / n; i++) { const px = x(i / rate), py = y(a[i * n + c]); i ? g.lineTo(px, py) : g.moveTo(px, py); }
      g.stroke();
    }
  }
  g.fillStyle = '#c0392b'; g.fillText('predicted', W - 140 * devicePixelRatio, 12 * devicePixelRatio);
  if (ref) { g.fillStyle = '#222'; g.fillText('reference', W - 70 * devicePixelRatio, 12 * devicePixelRatio); }
  const ctx = canvas.getContext('2d');
  return (t) => {
    ctx.drawImage(back, 0, 0);
    ctx.strokeStyle = '#2471a3'; ctx.lineWidth = 2 * devicePixelRatio;
    ctx.beginPath(); ctx.moveTo(x(t), 0); ctx.lineTo(x(t), H); ctx.stroke();
  };
}

async function main() {
  const m = await fetchJson('manifest.json');
  const positions = await fetchFloats(m.positions);
  if (positions.length !== m.frames * m.vertices * 3) throw new Error(`${m.positions}: ${positions.length} values, expected ${m.frames * m.vertices * 3}`);
  const pred = await fetchFloats(m.tracks.predicted);
  const ref = m.tracks.reference ? await fetchFloats(m.tracks.reference) : null;
  $('title').textContent = m.title;
  $('synthetic').hidden = !m.synthetic;
  const duration = m.frames / m.fps;

  const view = $('view');
  const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(devicePixelRatio);
  view.appendChild(renderer.domElement);
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0xffffff);
  scene.add(new THREE.HemisphereLight(0xffffff, 0x888888, 1.6));
  const sun = new THREE.DirectionalLight(0xffffff, 1.4);
  sun.position.set(1, 2, 3);
  scene.add(sun);

  const geometry = new THREE.BufferGeometry();
  const attr = new THREE.BufferAttribute(new Float32Array(m.vertices * 3), 3);
  geometry.setAttribute('position', attr);
  geometry.setIndex(m.faces);
  const tongue = new THREE.Mesh(geometry, new THREE.MeshStandardMaterial({ color: 0xd9777f, roughness: 0.6, side: THREE.DoubleSide }));
  scene.add(tongue);
  const keyNames = Object.keys(m.keys).sort();
  const colours = { T1: 0xe74c3c, T2: 0x27ae60, T3: 0x2471a3 };
  const markers = keyNames.map((k) => {
    // drawn over the tongue: the sensors sit on the midline, inside it seen from the side
    const s = new THREE.Mesh(new THREE.SphereGeometry(1.6, 16, 12),
                             new THREE.MeshBasicMaterial({ color: colours[k] ?? 0x000000, depthTest: false, transparent: true }));
    s.renderOrder = 10;
    scene.add(s);
    return s;
  });
  const context = new THREE.Group();
  for (const c of m.context ?? []) {
    const g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.BufferAttribute(new Float32Array(c.positions), 3));
    g.setIndex(c.faces);
    g.computeVertexNormals();
    context.add(new THREE.Mesh(g, new THREE.MeshStandardMaterial({ color: 0xbbbbbb, transparent: true, opacity: 0.35, side: THREE.DoubleSide, depthWrite: false })));
  }
  scene.add(context);
  $('context-toggle').hidden = !(m.context && m.context.length);
  $('context').onchange = (e) => { context.visible = e.target.checked; draw(); };

  // Cameras: profile looks at the midsagittal plane (x anterior to the right, y up), front from the lips.
  const box = new THREE.Box3().setFromArray(m.rest);
  const centre = box.getCenter(new THREE.Vector3()), size = box.getSize(new THREE.Vector3()).length();
  const camera = new THREE.PerspectiveCamera(35, 1, size / 100, size * 20);
  const controls = new OrbitControls(camera, renderer.domElement);
  function setCamera(kind) {
    const d = size * 1.6;
    camera.up.set(0, 1, 0);
    if (kind === 'front') camera.position.set(centre.x + d, centre.y, centre.z);
    else camera.position.set(centre.x, centre.y, centre.z + d);
    controls.target.copy(centre);
    controls.enabled = kind === 'free';
    controls.update();
    draw();
  }

  const audioEl = $('audio');
  let audio = null;
  if (m.audio) {
    // from memory: a static server without Range requests (python3 -m http.server) would leave it unseekable
    const r = await fetch(base + m.audio);
    if (!r.ok) throw new Error(`${m.audio}: ${r.status}`);
    audioEl.src = URL.createObjectURL(await r.blob());
    await new Promise((ok, fail) => { audioEl.onloadedmetadata = ok; audioEl.onerror = () => fail(new Error(`${m.audio}: cannot be played`)); });
    audio = audioEl;
  }
  const clock = new Clock(audio, duration);
  const plot = makePlot($('plot'), m, pred, ref);
  const frameAt = (t) => Math.max(0, Math.min(m.frames - 1, Math.floor(t * m.fps + 1e-6)));
  let shown = { frame: -1, time: 0 };

  function showFrame(f) {
    attr.array.set(positions.subarray(f * m.vertices * 3, (f + 1) * m.vertices * 3));
    attr.needsUpdate = true;
    geometry.computeVertexNormals();
    geometry.computeBoundingSphere();
    keyNames.forEach((k, i) => markers[i].position.fromBufferAttribute(attr, m.keys[k]));
  }
  function draw() {
    const t = clock.time(), f = frameAt(t);
    if (f !== shown.frame) showFrame(f);
    shown = { frame: f, time: t };
    renderer.render(scene, camera);
    plot(t);
    $('clock').textContent = `${t.toFixed(3)} s`;
    $('scrub').value = String(t / duration);
    $('play').textContent = clock.playing ? 'pause' : 'play';
  }
  function resize() {
    const w = view.clientWidth, h = view.clientHeight;
    renderer.setSize(w, h);
    camera.aspect = w / h;
    camera.updateProjectionMatrix();
    draw();
  }
  let looping = true;
  function loop() {
    if (!looping) return;
    if (clock.playing && clock.time() >= duration - 1e-3 && (!audio || audio.ended || audio.paused)) clock.pause();
    draw();
    requestAnimationFrame(loop);
  }
  if (audio) audio.onended = () => { clock.playing = false; };

  $('play').onclick = () => (clock.playing ? clock.pause() : clock.play());
  $('scrub').oninput = (e) => { clock.seek(Number(e.target.value) * duration); draw(); };
  $('speed').onchange = (e) => clock.setRate(Number(e.target.value));
  $('camera').onchange = (e) => setCamera(e.target.value);
  document.addEventListener('keydown', (e) => { if (e.code === 'Space') { e.preventDefault(); $('play').click(); } });
  controls.addEventListener('change', () => draw());
  addEventListener('resize', resize);
  setCamera('profile');
  resize();
  requestAnimationFrame(loop);

  // For tests and scripts: what is on screen, and the bundle's own numbers to compare it with.
  const project = (v) => {
    const p = v.clone().project(camera);
    return [(p.x + 1) / 2 * view.clientWidth, (1 - p.y) / 2 * view.clientHeight];
  };
  return {
    manifest: m,
    seek(t) { clock.seek(t); draw(); return shown.frame; },
    play: () => clock.play(),
    pause: () => clock.pause(),
    // stop or restart the animation loop (a still page for screenshots)
    freeze(yes) { looping = !yes; if (!yes) requestAnimationFrame(loop); else draw(); },
    setRate: (r) => clock.setRate(r),
    state: () => ({ frame: shown.frame, shownAt: shown.time, clock: clock.time(), audio: audio ? audio.currentTime : null,
                    playing: clock.playing, fps: m.fps, frames: m.frames }),
    // key vertices as rendered: from the mesh's position buffer, and projected to the canvas
    renderedKeys: () => keyNames.map((k) => {
      const v = new THREE.Vector3().fromBufferAttribute(attr, m.keys[k]);
      return { name: k, world: v.toArray(), marker: markers[keyNames.indexOf(k)].position.toArray(), screen: project(v) };
    }),
    dataKeys: (f) => keyNames.map((k) => ({ name: k, world: Array.from(positions.subarray((f * m.vertices + m.keys[k]) * 3, (f * m.vertices + m.keys[k]) * 3 + 3)) })),
    canvasSize: () => [view.clientWidth, view.clientHeight],
    // the colour drawn at a canvas position (CSS pixels), as [r, g, b]
    pixelAt(x, y) {
      const c = document.createElement('canvas');
      c.width = renderer.domElement.width; c.height = renderer.domElement.height;
      const g = c.getContext('2d');
      g.drawImage(renderer.domElement, 0, 0);
      const d = g.getImageData(Math.round(x * devicePixelRatio), Math.round(y * devicePixelRatio), 1, 1).data;
      return [d[0], d[1], d[2]];
    },
    markerColours: () => keyNames.map((k) => { const h = colours[k] ?? 0; return [h >> 16 & 255, h >> 8 & 255, h & 255]; }),
  };
}

window.glossa = main().catch((e) => {
  document.body.insertAdjacentHTML('afterbegin', `<p style="color:#b03a2e;padding:8px">cannot show the bundle: ${e.message}</p>`);
  console.error(e);
  throw e;
});
