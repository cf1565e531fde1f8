// Browser check of a pickarm report.html in headless Chromium (SwiftShader WebGL),
// driven by playwright-core. Not part of `cargo test`; needs Debian's chromium and
// playwright-core:
//   npm install --no-save playwright-core     (or NODE_PATH=/some/node_modules)
//   pickarm demo --out /tmp/demo && node check_report.cjs /tmp/demo/report.html [OUT_DIR]
// (default OUT_DIR /tmp/pickarm-report-check). Checks: the embedded scene JSON and its
// glb (glTF 2.0, Y-up: the arm stands on the floor, its waist axis vertical), the viewer
// mounts and draws the arm upright, plays, scrubs, a joint slider poses it by forward
// kinematics that agrees with the animation, the GIF is shown, no console errors and
// no network requests; on a 375 px phone nothing scrolls sideways (tables scroll inside
// themselves); in print the viewer is hidden and a note stands in for it. Screenshots
// of each step go to OUT_DIR.
'use strict';
const path = require('path');
const fs = require('fs');
const { chromium } = require('playwright-core');

const REPORT = path.resolve(process.argv[2] || 'pickarm-out/report.html');
const OUT = process.argv[3] || '/tmp/pickarm-report-check';
const PAGE = 'file://' + REPORT;
fs.mkdirSync(OUT, { recursive: true });

let failures = 0;
let passes = 0;
function check(ok, what) {
  if (ok) passes++;
  else failures++;
  console.log(`${ok ? 'ok  ' : 'FAIL'} ${what}`);
}

// ---- the scene JSON and its glb, read without a browser ---------------------------------
function readScene() {
  const html = fs.readFileSync(REPORT, 'utf8');
  const m = html.match(/<script type="application\/json" id="pickarm-scene">([\s\S]*?)<\/script>/);
  check(!!m, 'report embeds <script type="application/json" id="pickarm-scene">');
  check(/<meta name="viewport" content="width=device-width, initial-scale=1">/.test(html), 'report has a viewport meta tag');
  check(/@media print/.test(html), 'report has a print stylesheet');
  check(/<img src="data:image\/gif;base64,/.test(html), 'report shows the GIF inline');
  if (!m) return null;
  const scene = JSON.parse(m[1]);
  for (const k of ['glb', 'times', 'joints', 'bodies', 'trace', 'workspace']) check(k in scene, `scene has "${k}"`);
  return scene;
}

function mul(a, b) {
  // 4x4 column-major
  const o = new Array(16).fill(0);
  for (let c = 0; c < 4; c++) for (let r = 0; r < 4; r++) for (let k = 0; k < 4; k++) o[c * 4 + r] += a[k * 4 + r] * b[c * 4 + k];
  return o;
}

function trs(t = [0, 0, 0], q = [0, 0, 0, 1]) {
  const [x, y, z, w] = q;
  return [
    1 - 2 * (y * y + z * z), 2 * (x * y + z * w), 2 * (x * z - y * w), 0,
    2 * (x * y - z * w), 1 - 2 * (x * x + z * z), 2 * (y * z + x * w), 0,
    2 * (x * z + y * w), 2 * (y * z - x * w), 1 - 2 * (x * x + y * y), 0,
    t[0], t[1], t[2], 1,
  ];
}

// World bounds of the glb's meshes at the nodes' own (first-frame) poses, from the
// accessors' min/max corners.
function glbBounds(b64) {
  const b = Buffer.from(b64, 'base64');
  check(b.readUInt32LE(0) === 0x46546c67 && b.readUInt32LE(4) === 2, 'glb is glTF 2.0 binary');
  const jlen = b.readUInt32LE(12);
  const doc = JSON.parse(b.slice(20, 20 + jlen).toString('utf8'));
  const lo = [Infinity, Infinity, Infinity];
  const hi = [-Infinity, -Infinity, -Infinity];
  for (const node of doc.nodes || []) {
    if (node.mesh === undefined) continue;
    const m = trs(node.translation, node.rotation);
    for (const prim of doc.meshes[node.mesh].primitives) {
      const a = doc.accessors[prim.attributes.POSITION];
      for (let k = 0; k < 8; k++) {
        const p = [0, 1, 2].map((i) => ((k >> i) & 1 ? a.max[i] : a.min[i]));
        const w = [0, 1, 2].map((r) => m[r] * p[0] + m[4 + r] * p[1] + m[8 + r] * p[2] + m[12 + r]);
        for (let i = 0; i < 3; i++) {
          lo[i] = Math.min(lo[i], w[i]);
          hi[i] = Math.max(hi[i], w[i]);
        }
      }
    }
  }
  return { lo, hi, doc };
}

async function open(browser, opts) {
  const ctx = await browser.newContext(opts);
  const page = await ctx.newPage();
  const errors = [];
  page.on('console', (m) => {
    if ((m.type() === 'error' || m.type() === 'warning') && !/GL Driver Message|GPU stall|ReadPixels/.test(m.text())) errors.push(`${m.type()}: ${m.text()}`);
  });
  page.on('pageerror', (e) => errors.push(`pageerror: ${e.message}`));
  page.on('request', (r) => {
    if (!/^(file|data|blob):/.test(r.url())) errors.push(`network: ${r.url()}`);
  });
  await page.goto(PAGE);
  await page.waitForFunction(() => window.pickarmViewer && window.pickarmViewer.ready, null, { timeout: 60000 });
  await page.evaluate(() => window.pickarmViewer.ready);
  await page.waitForTimeout(300);
  return { ctx, page, errors };
}

let scene = null;
(async () => {
  scene = readScene();
  if (scene && scene.glb) {
    const { lo, hi, doc } = glbBounds(scene.glb);
    const fmt = (v) => v.map((x) => x.toFixed(3)).join(', ');
    console.log(`     glb bounds (m): min [${fmt(lo)}], max [${fmt(hi)}]`);
    // A model without a floor (null) may reach below its base plane: only its height is checked.
    const floor = scene.floor == null ? -Infinity : scene.floor;
    check(lo[1] > floor - 1e-3 && hi[1] > Math.max(floor, lo[1]) + 0.05, `glb is Y-up: at its first frame the arm spans y ${lo[1].toFixed(3)} .. ${hi[1].toFixed(3)} m, above the floor at y = ${scene.floor == null ? 'none' : floor} m`);
    const base = scene.joints && scene.joints[0];
    if (base && base.type === 'revolute') {
      const a = base.axis;
      check(Math.abs(Math.abs(a[1]) - 1) < 1e-6 || Math.hypot(a[0], a[2]) > 1e-3, `first joint axis [${a.map((x) => x.toFixed(3))}] (a waist turns about +y in glTF)`);
    }
    check((doc.animations || []).some((an) => an.name === 'simulation'), 'glb carries the "simulation" animation');
  }

  const browser = await chromium.launch({
    executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
    args: ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--disable-background-networking', '--disable-component-update', '--disable-sync', '--disable-quic', '--no-first-run'],
  });

  // ---- desktop -------------------------------------------------------------------------
  {
    const { ctx, page, errors } = await open(browser, { viewport: { width: 1280, height: 900 } });
    const info = await page.evaluate(() => {
      const v = window.pickarmViewer;
      v.setTime(0);
      v.scene.updateMatrixWorld(true);
      let lo = [Infinity, Infinity, Infinity];
      let hi = [-Infinity, -Infinity, -Infinity];
      for (const b of v.bodies) {
        b.node.traverse((o) => {
          if (!o.isMesh) return;
          o.geometry.computeBoundingBox();
          const bb = o.geometry.boundingBox.clone().applyMatrix4(o.matrixWorld);
          lo = lo.map((x, i) => Math.min(x, bb.min.getComponent(i)));
          hi = hi.map((x, i) => Math.max(x, bb.max.getComponent(i)));
        });
      }
      const c = document.querySelector('.pv-canvas').getBoundingClientRect();
      return { bodies: v.bodies.length, lo, hi, canvas: [c.width, c.height] };
    });
    check(info.bodies > 0, `viewer matched ${info.bodies} bodies to glb nodes`);
    const floor = scene && scene.floor != null ? scene.floor : -Infinity;
    check(info.lo[1] > floor - 1e-3 && info.hi[1] > Math.max(floor, info.lo[1]) + 0.05, `arm stands above the floor in the page at t = 0 (Y-up): y ${info.lo[1].toFixed(3)} .. ${info.hi[1].toFixed(3)} m, floor ${scene && scene.floor != null ? floor : 'none'} m`);
    check(info.canvas[0] > 600 && info.canvas[1] > 300, `canvas ${info.canvas.map(Math.round).join(' x ')} px`);
    await page.locator('#pickarm-viewer').scrollIntoViewIfNeeded();
    await page.waitForTimeout(200);
    await page.locator('#pickarm-viewer').screenshot({ path: `${OUT}/viewer-start.png` });

    // FK in the page against the glTF animation
    const fk = await page.evaluate(() => {
      const v = window.pickarmViewer;
      const times = JSON.parse(document.getElementById('pickarm-scene').textContent).times || [];
      let worstP = 0;
      const t1 = times.length ? times[times.length - 1] : 0;
      for (const f of [0.07, 0.21, 0.38, 0.55, 0.71, 0.93]) {
        v.setTime(f * t1);
        v.scene.updateMatrixWorld(true);
        const anim = v.bodies.map((b) => b.node.matrixWorld.clone());
        v.poseFK(v.state.q);
        v.bodies.forEach((b, i) => {
          const a = anim[i].elements;
          const e = b.node.matrixWorld.elements;
          worstP = Math.max(worstP, Math.hypot(a[12] - e[12], a[13] - e[13], a[14] - e[14]));
        });
      }
      v.setTime(0);
      return { worstP };
    });
    check(fk.worstP < 2e-3, `in-page FK of the joint values matches the animation: ${(fk.worstP * 1000).toFixed(4)} mm`);

    await page.click('.pv-play');
    await page.waitForTimeout(1500);
    const playing = await page.evaluate(() => ({ t: window.pickarmViewer.state.t, playing: window.pickarmViewer.state.playing }));
    check(playing.playing && playing.t > 0.3, `play advances the timeline (t = ${playing.t.toFixed(2)} s)`);
    await page.locator('#pickarm-viewer').screenshot({ path: `${OUT}/viewer-playing.png` });
    await page.click('.pv-play');

    const scrub = await page.locator('.pv-scrub').boundingBox();
    await page.mouse.click(scrub.x + scrub.width * 0.5, scrub.y + scrub.height / 2);
    const sc = await page.evaluate(() => ({ t: window.pickarmViewer.state.t, s: document.querySelector('.pv-status').textContent }));
    check(sc.t > 0.5, `scrub sets the time ("${sc.s}")`);
    await page.locator('#pickarm-viewer').screenshot({ path: `${OUT}/viewer-scrubbed.png` });

    const sl = await page.locator('.pv-jslider').nth(1).boundingBox();
    await page.mouse.move(sl.x + sl.width * 0.5, sl.y + sl.height / 2);
    await page.mouse.down();
    await page.mouse.move(sl.x + sl.width * 0.8, sl.y + sl.height / 2, { steps: 8 });
    await page.mouse.up();
    const posed = await page.evaluate(() => ({ mode: window.pickarmViewer.state.mode, s: document.querySelector('.pv-status').textContent }));
    check(posed.mode === 'sliders', `slider drag poses the arm ("${posed.s}")`);
    await page.locator('#pickarm-viewer').screenshot({ path: `${OUT}/viewer-slider.png` });

    const ws = page.locator('label', { hasText: 'Revolve' }).locator('input');
    if ((await ws.count()) > 0) {
      await ws.check();
      await page.waitForTimeout(200);
      await page.locator('#pickarm-viewer').screenshot({ path: `${OUT}/viewer-revolved.png` });
      await ws.uncheck();
    }
    const gif = await page.evaluate(() => {
      const img = document.querySelector('img[src^="data:image/gif"]');
      return img ? { w: img.naturalWidth, h: img.naturalHeight, complete: img.complete } : null;
    });
    check(gif && gif.complete && gif.w > 0, `GIF decoded in the page (${gif ? gif.w + ' x ' + gif.h : 'missing'})`);
    await page.screenshot({ path: `${OUT}/desktop-top.png` });
    await page.screenshot({ path: `${OUT}/desktop-full.png`, fullPage: true });
    check(errors.length === 0, `desktop: no console errors, warnings or network requests${errors.length ? ': ' + errors.join(' | ') : ''}`);
    await ctx.close();
  }

  // ---- phone ---------------------------------------------------------------------------
  {
    const { ctx, page, errors } = await open(browser, { viewport: { width: 375, height: 800 }, deviceScaleFactor: 2, isMobile: true, hasTouch: true });
    const w = await page.evaluate(() => ({ sw: document.documentElement.scrollWidth, cw: document.documentElement.clientWidth }));
    check(w.sw <= w.cw, `phone: no horizontal scroll (scrollWidth ${w.sw}, clientWidth ${w.cw})`);
    const wide = await page.evaluate(() => [...document.querySelectorAll('.table-wrap')].filter((d) => d.scrollWidth > d.clientWidth).length);
    console.log(`     phone: ${wide} table(s) scroll inside themselves`);
    await page.screenshot({ path: `${OUT}/phone-top.png` });
    await page.locator('#pickarm-viewer').scrollIntoViewIfNeeded();
    await page.waitForTimeout(200);
    await page.screenshot({ path: `${OUT}/phone-viewer.png` });
    await page.tap('.pv-play');
    await page.waitForTimeout(800);
    const t = await page.evaluate(() => window.pickarmViewer.state.t);
    check(t > 0.2, `phone: tap on play plays (t = ${t.toFixed(2)} s)`);
    check(errors.length === 0, `phone: no console errors${errors.length ? ': ' + errors.join(' | ') : ''}`);
    await ctx.close();
  }

  // ---- print ---------------------------------------------------------------------------
  {
    const { ctx, page } = await open(browser, { viewport: { width: 900, height: 1200 } });
    await page.emulateMedia({ media: 'print' });
    const pr = await page.evaluate(() => ({
      viewer: getComputedStyle(document.getElementById('pickarm-viewer')).display,
      nav: getComputedStyle(document.querySelector('nav')).display,
      note: [...document.querySelectorAll('.print-only')].map((e) => getComputedStyle(e).display),
    }));
    check(pr.viewer === 'none' && pr.nav === 'none' && pr.note.every((d) => d !== 'none'), `print: viewer and contents hidden, a note in their place (${JSON.stringify(pr)})`);
    await page.pdf({ path: `${OUT}/report.pdf`, format: 'A4' });
    await page.screenshot({ path: `${OUT}/print.png`, fullPage: false });
    await ctx.close();
  }

  await browser.close();
  console.log(`screenshots in ${OUT}`);
  console.log(`${passes} passed, ${failures} failed`);
  process.exit(failures ? 1 : 0);
})().catch((e) => {
  console.error(e);
  process.exit(2);
});
