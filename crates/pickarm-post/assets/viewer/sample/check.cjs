// Browser check of sample.html in headless Chromium (SwiftShader WebGL), driven by
// playwright-core. Not part of the build; needs Debian's chromium and playwright-core:
//   npm install --no-save playwright-core     (or NODE_PATH=/some/node_modules)
//   node sample/check.cjs [OUT_DIR]            (default /tmp/pickarm-viewer-check)
// Takes screenshots (desktop and 375 px phone), plays, scrubs, drags a joint slider,
// hovers a fruit, checks the in-page forward kinematics against the glTF animation,
// the no-WebGL message, and that the console stays free of errors.
'use strict';
const path = require('path');
const fs = require('fs');
const { chromium } = require('playwright-core');

const OUT = process.argv[2] || '/tmp/pickarm-viewer-check';
const PAGE = 'file://' + path.resolve(__dirname, 'sample.html');
fs.mkdirSync(OUT, { recursive: true });

let failures = 0;
let passes = 0;
function check(ok, what) {
  if (ok) passes++;
  else failures++;
  console.log(`${ok ? 'ok  ' : 'FAIL'} ${what}`);
}

async function open(browser, opts) {
  const ctx = await browser.newContext(opts);
  const page = await ctx.newPage();
  const errors = [];
  page.on('console', (m) => {
    if (m.type() === 'error' || m.type() === 'warning') {
      // SwiftShader's driver chatter is not ours
      if (!/GL Driver Message|GPU stall|ReadPixels/.test(m.text())) errors.push(`${m.type()}: ${m.text()}`);
    }
  });
  page.on('pageerror', (e) => errors.push(`pageerror: ${e.message}`));
  page.on('request', (r) => {
    if (!r.url().startsWith('file:') && !r.url().startsWith('data:') && !r.url().startsWith('blob:')) errors.push(`network: ${r.url()}`);
  });
  await page.goto(PAGE);
  return { ctx, page, errors };
}

(async () => {
  const browser = await chromium.launch({
    executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
    args: ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--disable-background-networking', '--disable-component-update', '--disable-sync', '--disable-quic', '--no-first-run'],
  });

  // ---- desktop -------------------------------------------------------------------------
  {
    const { ctx, page, errors } = await open(browser, { viewport: { width: 1200, height: 900 } });
    await page.waitForFunction(() => window.pickarmViewer && window.pickarmViewer.ready);
    await page.evaluate(() => window.pickarmViewer.ready);
    await page.waitForTimeout(300);
    await page.screenshot({ path: `${OUT}/desktop-start.png` });

    // FK in the page against the glTF animation, at a spread of times
    const fk = await page.evaluate(() => {
      const v = window.pickarmViewer;
      let worstP = 0;
      let worstR = 0;
      const dur = v.state.t; // t0
      const times = [0.37, 0.8, 1.23, 2.05, 2.9, 3.61, 4.44, 4.99];
      for (const t of times) {
        v.setTime(t);
        v.scene.updateMatrixWorld(true);
        const anim = v.bodies.map((b) => b.node.matrixWorld.clone());
        v.poseFK(v.state.q);
        v.bodies.forEach((b, i) => {
          const a = anim[i].elements;
          const f = b.node.matrixWorld.elements;
          worstP = Math.max(worstP, Math.hypot(a[12] - f[12], a[13] - f[13], a[14] - f[14]));
          for (const k of [0, 1, 2, 4, 5, 6, 8, 9, 10]) worstR = Math.max(worstR, Math.abs(a[k] - f[k]));
        });
      }
      v.setTime(dur);
      return { worstP, worstR, bodies: v.bodies.length };
    });
    check(fk.bodies === 5, `5 bodies matched to glb nodes (${fk.bodies})`);
    check(fk.worstP < 2e-3 && fk.worstR < 1e-2, `FK(values(t)) matches the animation: ${(fk.worstP * 1000).toFixed(3)} mm, rotation-matrix entries ${fk.worstR.toExponential(2)}`);

    // play for a while
    await page.click('.pv-play');
    await page.waitForTimeout(1500);
    const playing = await page.evaluate(() => ({ t: window.pickarmViewer.state.t, playing: window.pickarmViewer.state.playing, label: document.querySelector('.pv-play').textContent }));
    check(playing.playing && playing.t > 0.3 && /Pause/.test(playing.label), `play advances the timeline (t = ${playing.t.toFixed(2)} s, button "${playing.label}")`);
    await page.screenshot({ path: `${OUT}/desktop-playing.png` });
    await page.click('.pv-play');

    // scrub to 2.0 s with the mouse
    const scrub = await page.locator('.pv-scrub').boundingBox();
    await page.mouse.click(scrub.x + scrub.width * 0.4, scrub.y + scrub.height / 2);
    const sc = await page.evaluate(() => ({ t: window.pickarmViewer.state.t, q: window.pickarmViewer.state.q.slice(), s: document.querySelector('.pv-status').textContent, vals: [...document.querySelectorAll('.pv-jval')].map((e) => e.textContent) }));
    check(Math.abs(sc.t - 2.0) < 0.3, `scrub sets the time (t = ${sc.t.toFixed(3)}, status "${sc.s}")`);
    check(sc.vals.length === 4 && sc.vals.every((x) => /°$/.test(x)), `joint readouts follow the timeline: ${sc.vals.join(', ')}`);
    await page.screenshot({ path: `${OUT}/desktop-scrub-2s.png` });

    // drag the shoulder slider
    const sh = await page.locator('.pv-jslider').nth(1).boundingBox();
    await page.mouse.move(sh.x + sh.width * 0.5, sh.y + sh.height / 2);
    await page.mouse.down();
    await page.mouse.move(sh.x + sh.width * 0.75, sh.y + sh.height / 2, { steps: 5 });
    await page.mouse.move(sh.x + sh.width * 0.85, sh.y + sh.height / 2, { steps: 5 });
    await page.mouse.up();
    const dragged = await page.evaluate(() => ({ mode: window.pickarmViewer.state.mode, q1: window.pickarmViewer.state.q[1], s: document.querySelector('.pv-status').textContent, follow: document.querySelector('.pv-follow').disabled, ee: window.pickarmViewer.bodies.find((b) => b.node.name === 'end_effector').node.getWorldPosition(new window.pickarmViewer.camera.position.constructor()).toArray() }));
    check(dragged.mode === 'sliders' && dragged.q1 > 0.9 && !dragged.follow, `slider drag poses the arm (shoulder ${(dragged.q1 * 180 / Math.PI).toFixed(1)} deg, "${dragged.s}", end effector at ${dragged.ee.map((x) => x.toFixed(3))})`);
    check(dragged.ee[1] > 0.6, 'raising the shoulder lifts the end effector above the shoulder');
    await page.screenshot({ path: `${OUT}/desktop-slider.png` });
    await page.click('.pv-follow');
    const back = await page.evaluate(() => window.pickarmViewer.state.mode);
    check(back === 'timeline', 'follow timeline returns to the animation');

    // picked fruit vanish; tooltips on the rest
    await page.evaluate(() => window.pickarmViewer.setTime(4.5));
    const vis = await page.evaluate(() => {
      const out = {};
      window.pickarmViewer.scene.traverse((o) => o.userData.fruit && (out[o.userData.fruit.id] = o.visible));
      return out;
    });
    check(!vis.f1 && !vis.f4 && vis.f5 && vis.f6, `at t = 4.5 s picked fruit are hidden: ${JSON.stringify(vis)}`);
    await page.evaluate(() => window.pickarmViewer.setTime(0));
    const tipAt = await page.evaluate(() => {
      const v = window.pickarmViewer;
      let f = null;
      v.scene.traverse((o) => o.userData.fruit && o.userData.fruit.id === 'f5' && (f = o));
      const p = f.getWorldPosition(v.camera.position.clone()).project(v.camera);
      const r = document.querySelector('.pv-canvas').getBoundingClientRect();
      return { x: r.left + ((p.x + 1) / 2) * r.width, y: r.top + ((1 - p.y) / 2) * r.height };
    });
    await page.mouse.move(tipAt.x, tipAt.y);
    await page.waitForTimeout(100);
    const tip = await page.evaluate(() => ({ hidden: document.querySelector('.pv-tooltip').hidden, text: document.querySelector('.pv-tooltip').textContent }));
    check(!tip.hidden && /f5: unreachable/.test(tip.text), `hover tooltip on an unreachable fruit: "${tip.text}"`);
    await page.screenshot({ path: `${OUT}/desktop-tooltip.png` });
    await page.mouse.move(5, 5);

    // revolve the workspace; hide picking
    await page.locator('label', { hasText: 'Revolve' }).locator('input').check();
    await page.locator('label', { hasText: 'Picking' }).locator('input').uncheck();
    await page.evaluate(() => window.pickarmViewer.setTime(1.0));
    await page.waitForTimeout(200);
    await page.screenshot({ path: `${OUT}/desktop-revolved.png` });
    await page.locator('label', { hasText: 'Picking' }).locator('input').check();
    await page.locator('label', { hasText: 'Revolve' }).locator('input').uncheck();

    // orbit with the mouse, then reset view
    const cv = await page.locator('.pv-canvas').boundingBox();
    const cam0 = await page.evaluate(() => window.pickarmViewer.camera.position.toArray());
    await page.mouse.move(cv.x + cv.width / 2, cv.y + cv.height / 2);
    await page.mouse.down();
    await page.mouse.move(cv.x + cv.width / 2 + 200, cv.y + cv.height / 2 + 60, { steps: 10 });
    await page.mouse.up();
    await page.waitForTimeout(400);
    const cam1 = await page.evaluate(() => window.pickarmViewer.camera.position.toArray());
    await page.screenshot({ path: `${OUT}/desktop-orbited.png` });
    await page.click('.pv-reset');
    await page.waitForTimeout(600);
    const cam2 = await page.evaluate(() => window.pickarmViewer.camera.position.toArray());
    const d = (a, b) => Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
    check(d(cam0, cam1) > 0.1 && d(cam0, cam2) < 0.05, `orbit moves the camera (${d(cam0, cam1).toFixed(2)} m), reset view brings it back (${d(cam0, cam2).toFixed(3)} m)`);

    check(errors.length === 0, `desktop: no console errors, warnings or network requests${errors.length ? ': ' + errors.join(' | ') : ''}`);
    await ctx.close();
  }

  // ---- phone ---------------------------------------------------------------------------
  {
    const { ctx, page, errors } = await open(browser, { viewport: { width: 375, height: 800 }, deviceScaleFactor: 2, isMobile: true, hasTouch: true });
    await page.evaluate(() => window.pickarmViewer.ready);
    await page.waitForTimeout(300);
    await page.screenshot({ path: `${OUT}/phone.png` });
    await page.screenshot({ path: `${OUT}/phone-full.png`, fullPage: true });
    const w = await page.evaluate(() => ({ sw: document.documentElement.scrollWidth, cw: document.documentElement.clientWidth }));
    check(w.sw <= w.cw, `phone: no horizontal scroll (scrollWidth ${w.sw}, clientWidth ${w.cw})`);
    await page.tap('.pv-play');
    await page.waitForTimeout(1000);
    const t = await page.evaluate(() => window.pickarmViewer.state.t);
    check(t > 0.2, `phone: tap on play plays (t = ${t.toFixed(2)} s)`);
    check(errors.length === 0, `phone: no console errors${errors.length ? ': ' + errors.join(' | ') : ''}`);
    await ctx.close();
  }

  // ---- variants of the scene: no glb, planar workspace, prismatic joint; empty; bad glb
  {
    const html = fs.readFileSync(path.resolve(__dirname, 'sample.html'), 'utf8');
    const re = /(<script type="application\/json" id="pickarm-scene">)([\s\S]*?)(<\/script>)/;
    const base = JSON.parse(html.match(re)[2]);
    const variant = (name, scene) => {
      const file = path.join(OUT, `variant-${name}.html`);
      const json = JSON.stringify(scene).replace(/<\//g, '<\\/');
      fs.writeFileSync(file, html.replace(re, (_, a, __, c) => a + json + c));
      return 'file://' + file;
    };
    const noGlb = JSON.parse(JSON.stringify(base));
    noGlb.glb = null;
    noGlb.bodies = [];
    noGlb.picking = null;
    noGlb.workspace.kind = 'planar';
    noGlb.joints.push({ name: 'slide', type: 'prismatic', axis: [0, 1, 0], point: [0, 0, 0], limits: [0, 0.5], values: noGlb.times.map((t) => 0.06 * t) });
    noGlb.joints[0].limits = null;
    const cases = [
      ['no-glb', noGlb, async (page) => {
        await page.evaluate(() => window.pickarmViewer.setTime(2.5));
        const r = await page.evaluate(() => ({ vals: [...document.querySelectorAll('.pv-jval')].map((e) => e.textContent), revolve: !!document.evaluate("//label[contains(., 'Revolve')]", document, null, 9, null).singleNodeValue, waistMax: document.querySelectorAll('.pv-jslider')[0].max }));
        check(r.vals[4] === '150.0 mm', `prismatic readout in mm at t = 2.5 s: "${r.vals[4]}"`);
        check(!r.revolve, 'planar workspace: no revolve toggle');
        check(Math.abs(parseFloat(r.waistMax) - Math.PI) < 1e-9, `unlimited joint: slider spans [-pi, pi] (max ${r.waistMax})`);
      }],
      ['empty', {}, null],
      ['bad-glb', Object.assign({}, base, { glb: 'bm90IGEgZ2xi' }), async (page) => {
        const note = await page.evaluate(() => (document.querySelector('.pv-note') || {}).textContent || '');
        check(/could not be read/.test(note), `bad glb: note "${note.slice(0, 70)}..."`);
      }],
    ];
    for (const [name, scene, more] of cases) {
      const ctx = await browser.newContext({ viewport: { width: 900, height: 700 } });
      const page = await ctx.newPage();
      const errors = [];
      page.on('pageerror', (e) => errors.push(`pageerror: ${e.message}`));
      page.on('console', (m) => {
        if ((m.type() === 'error' || m.type() === 'warning') && !/GL Driver Message|GPU stall|ReadPixels/.test(m.text())) errors.push(`${m.type()}: ${m.text()}`);
      });
      await page.goto(variant(name, scene));
      await page.waitForFunction(() => window.pickarmViewer && window.pickarmViewer.ready);
      await page.evaluate(() => window.pickarmViewer.ready);
      await page.waitForTimeout(200);
      if (more) await more(page);
      await page.screenshot({ path: `${OUT}/variant-${name}.png` });
      const expected = name === 'bad-glb' ? errors.filter((e) => !/could not read the glb/.test(e)) : errors;
      check(expected.length === 0, `variant ${name}: no unexpected console errors${expected.length ? ': ' + expected.join(' | ') : ''}`);
      await ctx.close();
    }
  }

  // ---- no WebGL ------------------------------------------------------------------------
  {
    const ctx = await browser.newContext({ viewport: { width: 800, height: 600 } });
    await ctx.addInitScript(() => {
      const orig = HTMLCanvasElement.prototype.getContext;
      HTMLCanvasElement.prototype.getContext = function (kind, ...rest) {
        return /webgl/.test(kind) ? null : orig.call(this, kind, ...rest);
      };
    });
    const page = await ctx.newPage();
    const errors = [];
    page.on('pageerror', (e) => errors.push(e.message));
    await page.goto(PAGE);
    await page.waitForTimeout(300);
    const msg = await page.evaluate(() => (document.querySelector('#pickarm-viewer .pv-msg') || {}).textContent || '');
    check(/WebGL/.test(msg) && errors.length === 0, `without WebGL: message "${msg.slice(0, 60)}...", no exception`);
    await page.screenshot({ path: `${OUT}/no-webgl.png` });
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
