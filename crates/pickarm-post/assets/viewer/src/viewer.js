// pickarm 3-D viewer: mounts into #pickarm-viewer, reads its scene from the JSON in
// #pickarm-scene (the data contract is in ../README.md). Bundled by build.sh into one
// minified IIFE (viewer.bundle.js) that report.html inlines: no network, no modules at
// run time, works from file://.
import {
  AmbientLight,
  AnimationMixer,
  ArrowHelper,
  Box3,
  BoxGeometry,
  BufferAttribute,
  BufferGeometry,
  CanvasTexture,
  Color,
  CylinderGeometry,
  DirectionalLight,
  DoubleSide,
  EdgesGeometry,
  Group,
  GridHelper,
  HemisphereLight,
  Line,
  LineBasicMaterial,
  LineSegments,
  LoopOnce,
  Matrix4,
  Mesh,
  MeshBasicMaterial,
  MeshStandardMaterial,
  OrthographicCamera,
  PerspectiveCamera,
  PropertyBinding,
  Quaternion,
  Raycaster,
  Scene,
  SphereGeometry,
  Sprite,
  SpriteMaterial,
  SRGBColorSpace,
  Vector2,
  Vector3,
  WebGLRenderer,
} from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';

const HOST_ID = 'pickarm-viewer';
const SCENE_ID = 'pickarm-scene';
const SPEEDS = [0.25, 0.5, 1, 2];
const COLORS = {
  background: 0xeef1f5,
  trace: 0xc2185b,
  dot: 0xc2185b,
  workspace: 0x2f6fde,
  stem: 0x3f8f2f,
  fruit: 0x00897b, // picked or reached fruit: the crop's colour (the scene's fruit_color), else teal
  notReached: 0x424242, // fruit not picked, zone points not reached: dark grey
  bin: 0x8d6e63,
};

// ---------------------------------------------------------------------------------------
// Small helpers

function el(tag, props, children) {
  const e = document.createElement(tag);
  if (props) {
    for (const k of Object.keys(props)) {
      if (k === 'class') e.className = props[k];
      else if (k === 'text') e.textContent = props[k];
      else if (k.startsWith('on')) e.addEventListener(k.slice(2), props[k]);
      else e.setAttribute(k, props[k]);
    }
  }
  if (children) for (const c of children) if (c) e.appendChild(c);
  return e;
}

function showMessage(host, text) {
  host.textContent = '';
  host.appendChild(el('div', { class: 'pv-msg', role: 'note', text }));
}

function webgl2Available() {
  try {
    const c = document.createElement('canvas');
    return !!(window.WebGL2RenderingContext && c.getContext('webgl2'));
  } catch (e) {
    return false;
  }
}

function finite(x) {
  return typeof x === 'number' && isFinite(x);
}

function vec3(a, fallback) {
  if (Array.isArray(a) && a.length >= 3 && finite(a[0]) && finite(a[1]) && finite(a[2])) {
    return new Vector3(a[0], a[1], a[2]);
  }
  return fallback ? fallback.clone() : null;
}

function clamp(x, lo, hi) {
  return x < lo ? lo : x > hi ? hi : x;
}

// Index i and weight w with times[i] <= t <= times[i+1], w in [0, 1].
function bracket(times, t) {
  const n = times.length;
  if (n === 0) return [0, 0];
  if (t <= times[0]) return [0, 0];
  if (t >= times[n - 1]) return [n - 1, 0];
  let lo = 0;
  let hi = n - 1;
  while (hi - lo > 1) {
    const mid = (lo + hi) >> 1;
    if (times[mid] <= t) lo = mid;
    else hi = mid;
  }
  const span = times[hi] - times[lo];
  return [lo, span > 0 ? (t - times[lo]) / span : 0];
}

function sampleScalar(times, values, t) {
  if (!Array.isArray(values) || values.length === 0) return 0;
  const [i, w] = bracket(times, t);
  const a = values[Math.min(i, values.length - 1)];
  const b = values[Math.min(i + 1, values.length - 1)];
  return w === 0 ? a : a + (b - a) * w;
}

function samplePoint(times, points, t, out) {
  const [i, w] = bracket(times, t);
  const a = points[Math.min(i, points.length - 1)];
  const b = points[Math.min(i + 1, points.length - 1)];
  return out.set(a[0] + (b[0] - a[0]) * w, a[1] + (b[1] - a[1]) * w, a[2] + (b[2] - a[2]) * w);
}

function base64ToArrayBuffer(b64) {
  const s = atob(b64.replace(/\s+/g, ''));
  const out = new Uint8Array(s.length);
  for (let i = 0; i < s.length; i++) out[i] = s.charCodeAt(i);
  return out.buffer;
}

// A "nice" step (1, 2 or 5 times a power of ten) near x.
function niceStep(x) {
  const p = Math.pow(10, Math.floor(Math.log10(x)));
  const m = x / p;
  return (m < 1.5 ? 1 : m < 3.5 ? 2 : m < 7.5 ? 5 : 10) * p;
}

function fmt(x, digits) {
  if (!finite(x)) return '–';
  const s = x.toFixed(digits);
  return s === '-0' || /^-0\.0*$/.test(s) ? s.slice(1) : s;
}

function trim(x) {
  return String(parseFloat(x.toPrecision(6)));
}

function textSprite(text, color) {
  const size = 64;
  const c = document.createElement('canvas');
  c.width = size;
  c.height = size;
  const g = c.getContext('2d');
  g.font = 'bold 44px sans-serif';
  g.textAlign = 'center';
  g.textBaseline = 'middle';
  g.lineWidth = 6;
  g.strokeStyle = 'rgba(255,255,255,0.9)';
  g.strokeText(text, size / 2, size / 2 + 2);
  g.fillStyle = color;
  g.fillText(text, size / 2, size / 2 + 2);
  const tex = new CanvasTexture(c);
  tex.colorSpace = SRGBColorSpace;
  const s = new Sprite(new SpriteMaterial({ map: tex, depthTest: false, transparent: true }));
  return s;
}

// ---------------------------------------------------------------------------------------
// Forward kinematics (product of exponentials, world axes at the reference configuration)

function makeJoint(j, index) {
  const type = j && j.type === 'prismatic' ? 'prismatic' : 'revolute';
  const axis = vec3(j && j.axis, new Vector3(0, 1, 0));
  if (axis.lengthSq() === 0) axis.set(0, 1, 0);
  axis.normalize();
  const point = vec3(j && j.point, new Vector3());
  let limits = null;
  if (j && Array.isArray(j.limits) && finite(j.limits[0]) && finite(j.limits[1]) && j.limits[1] > j.limits[0]) {
    limits = [j.limits[0], j.limits[1]];
  }
  const values = j && Array.isArray(j.values) ? j.values.map((v) => (finite(v) ? v : 0)) : [];
  let range = limits || [-Math.PI, Math.PI];
  if (!limits && type === 'prismatic') {
    // no limits on a slide: span its motion (and 0), padded, at least +-0.1 m
    let lo = 0;
    let hi = 0;
    for (const v of values) {
      lo = Math.min(lo, v);
      hi = Math.max(hi, v);
    }
    const pad = Math.max(0.2 * (hi - lo), 0.1);
    range = [lo - pad, hi + pad];
  }
  return { name: (j && j.name) || `joint ${index + 1}`, type, axis, point, limits, range, values };
}

// E_j(q): the rigid motion about joint j's world axis line by q.
function jointMotion(joint, q, out) {
  if (joint.type === 'prismatic') {
    return out.makeTranslation(joint.axis.x * q, joint.axis.y * q, joint.axis.z * q);
  }
  const p = joint.point;
  out.makeRotationAxis(joint.axis, q);
  // [R, p - R p]
  const rp = p.clone().applyMatrix4(out);
  out.setPosition(p.x - rp.x, p.y - rp.y, p.z - rp.z);
  return out;
}

// ---------------------------------------------------------------------------------------
// Workspace section geometry

function sectionFrame(ws) {
  const origin = vec3(ws.origin, new Vector3());
  const up = new Vector3(0, 1, 0);
  const dir = vec3(ws.direction, new Vector3(1, 0, 0));
  dir.addScaledVector(up, -dir.dot(up)); // keep it horizontal
  if (dir.lengthSq() < 1e-12) dir.set(1, 0, 0);
  dir.normalize();
  return { origin, dir, up };
}

function validCells(ws) {
  const out = [];
  if (!ws || !Array.isArray(ws.cells)) return out;
  for (const c of ws.cells) {
    if (!Array.isArray(c) || c.length < 4 || !c.every(finite)) continue;
    const r0 = Math.min(c[0], c[2]);
    const r1 = Math.max(c[0], c[2]);
    const y0 = Math.min(c[1], c[3]);
    const y1 = Math.max(c[1], c[3]);
    if (r1 > r0 && y1 > y0) out.push([r0, y0, r1, y1]);
  }
  return out;
}

// The cells as one flat mesh in the section plane.
function sectionGeometry(cells, frame) {
  const pos = new Float32Array(cells.length * 18);
  const { origin, dir, up } = frame;
  const P = (r, h, k) => {
    pos[k] = origin.x + dir.x * r + up.x * h;
    pos[k + 1] = origin.y + dir.y * r + up.y * h;
    pos[k + 2] = origin.z + dir.z * r + up.z * h;
  };
  let k = 0;
  for (const [r0, y0, r1, y1] of cells) {
    P(r0, y0, k); P(r1, y0, k + 3); P(r1, y1, k + 6);
    P(r0, y0, k + 9); P(r1, y1, k + 12); P(r0, y1, k + 15);
    k += 18;
  }
  const g = new BufferGeometry();
  g.setAttribute('position', new BufferAttribute(pos, 3));
  return g;
}

// Boundary of the union of rectangles, as merged axis-parallel segments
// [[a0, b0, a1, b1], ...] in (r, h). Works on the lattice of all cell edges.
function unionBoundary(rects) {
  const uniq = (xs) => {
    xs.sort((a, b) => a - b);
    const out = [];
    for (const x of xs) if (out.length === 0 || x - out[out.length - 1] > 1e-9) out.push(x);
    return out;
  };
  const rs = uniq(rects.flatMap((c) => [c[0], c[2]]));
  const hs = uniq(rects.flatMap((c) => [c[1], c[3]]));
  const find = (xs, x) => {
    let lo = 0;
    let hi = xs.length - 1;
    while (lo < hi) {
      const mid = (lo + hi) >> 1;
      if (xs[mid] < x - 1e-9) lo = mid + 1;
      else hi = mid;
    }
    return lo;
  };
  const nr = rs.length - 1;
  const nh = hs.length - 1;
  if (nr < 1 || nh < 1 || nr * nh > 4e6) return [];
  const occ = new Uint8Array(nr * nh);
  for (const c of rects) {
    const i0 = find(rs, c[0]);
    const i1 = find(rs, c[2]);
    const j0 = find(hs, c[1]);
    const j1 = find(hs, c[3]);
    for (let j = j0; j < j1; j++) for (let i = i0; i < i1; i++) occ[j * nr + i] = 1;
  }
  const at = (i, j) => (i >= 0 && j >= 0 && i < nr && j < nh ? occ[j * nr + i] : 0);
  const segs = [];
  // vertical edges at rs[i], between cells (i-1, j) and (i, j); merge runs along j
  for (let i = 0; i <= nr; i++) {
    let start = -1;
    let side = 0;
    for (let j = 0; j <= nh; j++) {
      const s = j < nh ? at(i - 1, j) - at(i, j) : 0;
      if (s !== side) {
        if (side !== 0) segs.push([rs[i], hs[start], rs[i], hs[j]]);
        start = j;
        side = s;
      }
    }
  }
  // horizontal edges at hs[j]
  for (let j = 0; j <= nh; j++) {
    let start = -1;
    let side = 0;
    for (let i = 0; i <= nr; i++) {
      const s = i < nr ? at(i, j - 1) - at(i, j) : 0;
      if (s !== side) {
        if (side !== 0) segs.push([rs[start], hs[j], rs[i], hs[j]]);
        start = i;
        side = s;
      }
    }
  }
  return segs;
}

// Solid of revolution of the section about the vertical axis through the origin: the
// boundary of the section swept around in `n` steps (a translucent shell).
function revolvedGeometry(cells, frame, n) {
  // fold r onto r >= 0: a cell at negative r sweeps the same ring as at |r|
  const folded = cells.map(([r0, y0, r1, y1]) => {
    const a = Math.abs(r0);
    const b = Math.abs(r1);
    const lo = r0 < 0 && r1 > 0 ? 0 : Math.min(a, b);
    return [lo, y0, Math.max(a, b), y1];
  });
  const segs = unionBoundary(folded).filter((s) => !(s[0] < 1e-9 && s[2] < 1e-9)); // drop the axis
  if (segs.length > 4000) n = Math.max(12, Math.round((n * 4000) / segs.length)); // stay coarse on fine sections
  const { origin, dir, up } = frame;
  const side = new Vector3().crossVectors(up, dir).normalize(); // waist angle +90 deg
  const pos = new Float32Array(segs.length * n * 18);
  const cs = [];
  for (let k = 0; k <= n; k++) cs.push([Math.cos((2 * Math.PI * k) / n), Math.sin((2 * Math.PI * k) / n)]);
  let m = 0;
  const P = (r, h, k) => {
    const [c, s] = cs[k];
    pos[m++] = origin.x + (dir.x * c + side.x * s) * r + up.x * h;
    pos[m++] = origin.y + (dir.y * c + side.y * s) * r + up.y * h;
    pos[m++] = origin.z + (dir.z * c + side.z * s) * r + up.z * h;
  };
  for (const [r0, h0, r1, h1] of segs) {
    for (let k = 0; k < n; k++) {
      P(r0, h0, k); P(r1, h1, k); P(r1, h1, k + 1);
      P(r0, h0, k); P(r1, h1, k + 1); P(r0, h0, k + 1);
    }
  }
  const g = new BufferGeometry();
  g.setAttribute('position', new BufferAttribute(pos, 3));
  return g;
}

// ---------------------------------------------------------------------------------------
// The viewer

function mount(host, data) {
  const lengthUnit = typeof data.length_unit === 'string' && data.length_unit ? data.length_unit : 'm';
  const lengthScale = finite(data.length_scale) && data.length_scale > 0 ? data.length_scale : 1;
  const degrees = data.angle_unit === 'deg';
  const times = Array.isArray(data.times) ? data.times.filter(finite) : [];
  const duration = times.length > 0 ? times[times.length - 1] : 0;
  const t0 = times.length > 0 ? times[0] : 0;
  const joints = (Array.isArray(data.joints) ? data.joints : []).map(makeJoint);
  const floorY = finite(data.floor) ? data.floor : 0;
  const lengthDigits = lengthScale >= 1000 ? 1 : lengthScale >= 100 ? 2 : 3;

  const showLength = (m) => `${fmt(m * lengthScale, lengthDigits)} ${lengthUnit}`;
  const showJoint = (joint, q) =>
    joint.type === 'prismatic' ? showLength(q) : degrees ? `${fmt((q * 180) / Math.PI, 1)}°` : `${fmt(q, 3)} rad`;
  // pickarm's Z-up coordinates of a Y-up world point, for readouts
  const showPoint = (p) => `(${fmt(p.x * lengthScale, lengthDigits)}, ${fmt(-p.z * lengthScale, lengthDigits)}, ${fmt(p.y * lengthScale, lengthDigits)}) ${lengthUnit}`;

  const state = {
    t: t0,
    playing: false,
    speed: 1,
    loop: true,
    mode: 'timeline', // or 'sliders'
    q: joints.map((j) => sampleScalar(times, j.values, t0)),
    dirty: true,
  };

  // ---- DOM ----------------------------------------------------------------------------
  host.textContent = '';
  host.classList.add('pickarm-viewer');
  const stage = el('div', { class: 'pv-stage' });
  const hud = el('div', { class: 'pv-hud' });
  if (data.title) hud.appendChild(el('div', { class: 'pv-title', text: String(data.title) }));
  const status = el('div', { class: 'pv-status', 'aria-live': 'off', text: 't = 0.00 s' });
  hud.appendChild(status);
  const hint = el('div', { class: 'pv-hint', text: '' });
  hud.appendChild(hint);
  const resetBtn = el('button', { type: 'button', class: 'pv-btn pv-reset', title: 'Frame the whole scene again', text: 'Reset view' });
  const tooltip = el('div', { class: 'pv-tooltip', role: 'tooltip' });
  tooltip.hidden = true;
  stage.append(hud, resetBtn, tooltip);
  const panel = el('div', { class: 'pv-panel' });
  host.append(stage, panel);

  // ---- renderer ---------------------------------------------------------------------------
  let renderer;
  try {
    renderer = new WebGLRenderer({ antialias: true });
  } catch (e) {
    showMessage(host, 'The 3-D viewer could not start: this browser did not give it a WebGL 2 context. The rest of the report is unaffected.');
    return null;
  }
  renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, 2));
  renderer.setClearColor(COLORS.background, 1);
  renderer.autoClear = false;
  const canvas = renderer.domElement;
  canvas.className = 'pv-canvas';
  canvas.setAttribute('aria-label', '3-D view of the arm: drag to orbit, right-drag or two fingers to pan, wheel or pinch to zoom');
  stage.insertBefore(canvas, stage.firstChild);

  const scene = new Scene();
  const camera = new PerspectiveCamera(40, 1, 0.01, 100);
  const controls = new OrbitControls(camera, canvas);
  controls.enableDamping = true;
  controls.dampingFactor = 0.12;
  controls.screenSpacePanning = true;
  controls.addEventListener('change', () => (state.dirty = true));

  scene.add(new HemisphereLight(0xffffff, 0x7a7f88, 1.6));
  scene.add(new AmbientLight(0xffffff, 0.35));
  const sun = new DirectionalLight(0xffffff, 2.4);
  scene.add(sun, sun.target);
  const fill = new DirectionalLight(0xffffff, 0.8);
  scene.add(fill, fill.target);

  const world = new Group();
  scene.add(world);

  // ---- layers --------------------------------------------------------------------------
  const bounds = new Box3();
  const fitPts = []; // points the initial view must show
  const _corner = new Vector3();
  function addObjectPts(obj) {
    obj.updateMatrixWorld(true);
    obj.traverse((o) => {
      if (!o.isMesh || !o.geometry) return;
      if (!o.geometry.boundingBox) o.geometry.computeBoundingBox();
      const b = o.geometry.boundingBox;
      for (let i = 0; i < 8; i++) {
        _corner.set(i & 1 ? b.max.x : b.min.x, i & 2 ? b.max.y : b.min.y, i & 4 ? b.max.z : b.min.z).applyMatrix4(o.matrixWorld);
        fitPts.push(_corner.clone());
        bounds.expandByPoint(_corner);
      }
    });
  }
  function addAttributePts(attr, max) {
    const step = Math.max(1, Math.floor(attr.count / max));
    for (let i = 0; i < attr.count; i += step) fitPts.push(new Vector3().fromBufferAttribute(attr, i));
  }
  const layers = {}; // name -> Object3D

  // trace
  let tracePts = null;
  let traceDot = null;
  if (Array.isArray(data.trace) && data.trace.length > 0) {
    tracePts = data.trace.filter((p) => Array.isArray(p) && p.length >= 3 && p.slice(0, 3).every(finite));
    if (tracePts.length > 0) {
      const g = new BufferGeometry();
      g.setAttribute('position', new BufferAttribute(new Float32Array(tracePts.flatMap((p) => [p[0], p[1], p[2]])), 3));
      const line = new Line(g, new LineBasicMaterial({ color: COLORS.trace }));
      // drawn on top so the marker stays visible inside the part that carries it
      traceDot = new Mesh(new SphereGeometry(1, 20, 14), new MeshBasicMaterial({ color: COLORS.dot, depthTest: false, transparent: true, opacity: 0.9 }));
      traceDot.renderOrder = 10;
      const grp = new Group();
      grp.add(line, traceDot);
      world.add(grp);
      layers.trace = grp;
      g.computeBoundingBox();
      bounds.union(g.boundingBox);
      addAttributePts(g.attributes.position, 2000);
    } else tracePts = null;
  }

  // workspace
  let wsFrame = null;
  let wsCells = [];
  let wsRevolved = null;
  if (data.workspace && typeof data.workspace === 'object') {
    wsCells = validCells(data.workspace);
    if (wsCells.length > 0) {
      wsFrame = sectionFrame(data.workspace);
      const mat = new MeshBasicMaterial({ color: COLORS.workspace, transparent: true, opacity: 0.25, depthWrite: false, side: DoubleSide });
      const mesh = new Mesh(sectionGeometry(wsCells, wsFrame), mat);
      mesh.renderOrder = 2;
      world.add(mesh);
      layers.workspace = mesh;
      mesh.geometry.computeBoundingBox();
      bounds.union(mesh.geometry.boundingBox);
      addAttributePts(mesh.geometry.attributes.position, 3000);
    }
  }
  const revolvable = !!(wsFrame && data.workspace.kind === 'revolved');

  // picking
  const fruits = [];
  let fruitColor = COLORS.fruit;
  let notReachedColor = COLORS.notReached;
  if (data.picking && typeof data.picking === 'object') {
    const pk = data.picking;
    const grp = new Group();
    const stemMat = new MeshStandardMaterial({ color: COLORS.stem, roughness: 0.8 });
    for (const p of Array.isArray(pk.plants) ? pk.plants : []) {
      const base = vec3(p && p.base);
      const h = p && finite(p.height) ? p.height : 0;
      const r = p && finite(p.radius) && p.radius > 0 ? p.radius : 0.005;
      if (!base || !(h > 0)) continue;
      const m = new Mesh(new CylinderGeometry(r, r, h, 12), stemMat);
      m.position.set(base.x, base.y + h / 2, base.z);
      grp.add(m);
    }
    const sphere = new SphereGeometry(1, 24, 16);
    const hex = (v, d) => (typeof v === 'string' && /^#[0-9a-f]{6}$/i.test(v) ? parseInt(v.slice(1), 16) : d);
    fruitColor = hex(pk.fruit_color, COLORS.fruit);
    notReachedColor = hex(pk.not_reached_color, COLORS.notReached);
    const mats = {
      fruit: new MeshStandardMaterial({ color: fruitColor, roughness: 0.35, metalness: 0.05 }),
      notReached: new MeshStandardMaterial({ color: notReachedColor, roughness: 0.6 }),
    };
    for (const f of Array.isArray(pk.fruits) ? pk.fruits : []) {
      const pos = vec3(f && f.position);
      if (!pos) continue;
      const r = finite(f.radius) && f.radius > 0 ? f.radius : 0.03;
      const pickedAt = finite(f.picked_at) ? f.picked_at : null;
      const outcome = typeof f.outcome === 'string' ? f.outcome : pickedAt !== null ? 'picked' : 'not picked';
      // One language with the figures: the fruit colour where picked or reached, dark grey where not.
      const kind = pickedAt !== null || outcome === 'picked' || outcome === 'reachable' ? 'fruit' : 'notReached';
      const m = new Mesh(sphere, mats[kind]);
      m.position.copy(pos);
      m.scale.setScalar(r);
      m.userData.fruit = { id: f.id != null ? String(f.id) : `fruit ${fruits.length + 1}`, pickedAt, outcome, position: pos, radius: r };
      grp.add(m);
      fruits.push(m);
    }
    const binMat = new MeshStandardMaterial({ color: COLORS.bin, transparent: true, opacity: 0.35, depthWrite: false, side: DoubleSide });
    const binEdge = new LineBasicMaterial({ color: 0x5d4037 });
    for (const b of Array.isArray(pk.bins) ? pk.bins : []) {
      const pos = vec3(b && b.position);
      const size = vec3(b && b.size);
      if (!pos || !size || !(size.x > 0 && size.y > 0 && size.z > 0)) continue;
      const g = new BoxGeometry(size.x, size.y, size.z);
      const m = new Mesh(g, binMat);
      m.renderOrder = 1;
      m.add(new LineSegments(new EdgesGeometry(g), binEdge));
      m.position.copy(pos);
      grp.add(m);
    }
    if (grp.children.length > 0) {
      world.add(grp);
      layers.picking = grp;
      addObjectPts(grp);
    }
  }

  // ---- glTF ---------------------------------------------------------------------------
  let mixer = null;
  let action = null;
  let bodies = []; // {node, joint, ref: Matrix4, depth}
  const tmpM = new Matrix4();
  const tmpE = new Matrix4();
  const tmpInv = new Matrix4();

  function setAnimationTime(t) {
    if (!mixer) return;
    action.enabled = true;
    action.paused = false; // a LoopOnce action pauses itself at its end: undo that
    mixer.setTime(t);
  }

  // Pose every body by forward kinematics at joint values q.
  function poseFK(q) {
    for (const b of bodies) {
      tmpM.identity();
      for (let j = 0; j <= b.joint && j < joints.length; j++) tmpM.multiply(jointMotion(joints[j], q[j] || 0, tmpE));
      tmpM.multiply(b.ref);
      const parent = b.node.parent;
      if (parent) {
        parent.updateWorldMatrix(true, false);
        tmpM.premultiply(tmpInv.copy(parent.matrixWorld).invert());
      }
      tmpM.decompose(b.node.position, b.node.quaternion, b.node.scale);
      b.node.updateMatrixWorld(true);
    }
  }

  function loadGlb(b64) {
    return new Promise((resolve, reject) => {
      let buf;
      try {
        buf = base64ToArrayBuffer(b64);
      } catch (e) {
        reject(new Error('the glb is not valid base64'));
        return;
      }
      new GLTFLoader().parse(buf, '', resolve, reject);
    });
  }

  function attachGltf(gltf) {
    const root = gltf.scene;
    world.add(root);
    // body name -> object, by the glTF node's own name (GLTFLoader sanitizes names)
    const byName = new Map();
    const json = gltf.parser && gltf.parser.json;
    root.traverse((o) => {
      const a = gltf.parser && gltf.parser.associations.get(o);
      if (a && a.nodes !== undefined && json && json.nodes[a.nodes] && json.nodes[a.nodes].name != null) {
        byName.set(String(json.nodes[a.nodes].name), o);
      }
    });
    const findNode = (name) => byName.get(name) || root.getObjectByName(name) || root.getObjectByName(PropertyBinding.sanitizeNodeName(name));

    const clips = gltf.animations || [];
    const clip = clips.find((c) => c.name === 'simulation') || clips[0];
    if (clip) {
      mixer = new AnimationMixer(root);
      action = mixer.clipAction(clip);
      action.setLoop(LoopOnce, 1);
      action.clampWhenFinished = true;
      action.play();
    }

    bodies = [];
    for (const b of Array.isArray(data.bodies) ? data.bodies : []) {
      if (!b || typeof b.node !== 'string') continue;
      const node = findNode(b.node);
      if (!node) {
        console.warn(`pickarm viewer: body node "${b.node}" is not in the glb`);
        continue;
      }
      const ref = b.reference || {};
      const tr = vec3(ref.translation, new Vector3());
      const r = Array.isArray(ref.rotation) && ref.rotation.length >= 4 && ref.rotation.every(finite) ? ref.rotation : [0, 0, 0, 1];
      const quat = new Quaternion(r[0], r[1], r[2], r[3]).normalize();
      let depth = 0;
      for (let p = node.parent; p; p = p.parent) depth++;
      const joint = Number.isInteger(b.joint) ? Math.min(b.joint, joints.length - 1) : -1;
      bodies.push({ node, joint, ref: new Matrix4().compose(tr, quat, new Vector3(1, 1, 1)), depth });
    }
    bodies.sort((a, b) => a.depth - b.depth); // parents first

    // bounds over the whole motion (a few samples), then back to the start
    const samples = mixer ? 12 : 1;
    for (let i = 0; i < samples; i++) {
      if (mixer) setAnimationTime(t0 + ((duration - t0) * i) / Math.max(1, samples - 1));
      addObjectPts(root);
    }
    // and over the slider range's reference pose
    if (bodies.length > 0 && !mixer) poseFK(state.q);
  }

  // ---- floor grid, gizmo --------------------------------------------------------------
  let grid = null;
  function buildGrid() {
    const b = bounds.isEmpty() ? new Box3(new Vector3(-0.5, floorY, -0.5), new Vector3(0.5, floorY + 1, 0.5)) : bounds;
    const half = Math.max(Math.abs(b.max.x - b.min.x), Math.abs(b.max.z - b.min.z), 0.2) * 0.5 * 1.25;
    const step = niceStep((2 * half) / 16);
    const n = Math.max(2, Math.ceil((2 * half) / step / 2) * 2);
    const cx = Math.round((b.min.x + b.max.x) / 2 / step) * step;
    const cz = Math.round((b.min.z + b.max.z) / 2 / step) * step;
    grid = new GridHelper(n * step, n, 0x8a93a3, 0xc3c9d3);
    grid.position.set(cx, floorY, cz);
    grid.material.transparent = true;
    grid.material.opacity = 0.9;
    world.add(grid);
    layers.grid = grid;
    return step;
  }

  // axes gizmo in pickarm's Z-up naming: X = +x, Y = -z (three), Z = +y (three)
  const gizmoScene = new Scene();
  const gizmoCam = new OrthographicCamera(-1.5, 1.5, 1.5, -1.5, 0.1, 10);
  {
    const axes = [
      [new Vector3(1, 0, 0), '#d32f2f', 'X'],
      [new Vector3(0, 0, -1), '#2e7d32', 'Y'],
      [new Vector3(0, 1, 0), '#1565c0', 'Z'],
    ];
    for (const [d, c, name] of axes) {
      gizmoScene.add(new ArrowHelper(d, new Vector3(), 1, new Color(c).getHex(), 0.3, 0.16));
      const s = textSprite(name, c);
      s.position.copy(d).multiplyScalar(1.3);
      s.scale.setScalar(0.6);
      gizmoScene.add(s);
    }
  }

  // ---- camera framing -------------------------------------------------------------------
  const viewDir = new Vector3(0.55, 0.42, 1).normalize(); // front-right, slightly above
  function frame() {
    const b = bounds.isEmpty() ? new Box3(new Vector3(-0.5, floorY, -0.5), new Vector3(0.5, floorY + 1, 0.5)) : bounds.clone();
    b.expandByPoint(new Vector3((b.min.x + b.max.x) / 2, floorY, (b.min.z + b.max.z) / 2));
    const center = b.getCenter(new Vector3());
    const radius = Math.max(b.getSize(new Vector3()).length() / 2, 0.05);
    const tanV = Math.tan((camera.fov * Math.PI) / 360) * 0.9; // a little margin
    const tanH = tanV * camera.aspect;
    // camera basis for the view direction: every point of the scene must fit the
    // frustum; a few rounds also centre the picture on the points' projection
    const right = new Vector3().crossVectors(new Vector3(0, 1, 0), viewDir).normalize();
    const upv = new Vector3().crossVectors(viewDir, right);
    const pts = fitPts.length > 0 ? fitPts : [0, 1, 2, 3, 4, 5, 6, 7].map((i) => new Vector3(i & 1 ? b.max.x : b.min.x, i & 2 ? b.max.y : b.min.y, i & 4 ? b.max.z : b.min.z));
    const c = new Vector3();
    let dist = radius;
    for (let round = 0; round < 4; round++) {
      dist = radius * 0.1;
      for (const p of pts) {
        c.subVectors(p, center);
        const z = c.dot(viewDir);
        dist = Math.max(dist, z + Math.abs(c.dot(right)) / tanH, z + Math.abs(c.dot(upv)) / tanV);
      }
      let u0 = Infinity, u1 = -Infinity, v0 = Infinity, v1 = -Infinity;
      for (const p of pts) {
        c.subVectors(p, center);
        const depth = Math.max(dist - c.dot(viewDir), 1e-6);
        const u = c.dot(right) / depth;
        const v = c.dot(upv) / depth;
        u0 = Math.min(u0, u); u1 = Math.max(u1, u); v0 = Math.min(v0, v); v1 = Math.max(v1, v);
      }
      center.addScaledVector(right, ((u0 + u1) / 2) * dist).addScaledVector(upv, ((v0 + v1) / 2) * dist);
    }
    controls.enableDamping = false;
    controls.update(); // flush any orbit inertia left from a drag
    camera.position.copy(center).addScaledVector(viewDir, dist);
    camera.up.set(0, 1, 0);
    camera.near = dist / 100;
    camera.far = dist * 100;
    camera.updateProjectionMatrix();
    controls.target.copy(center);
    controls.maxDistance = dist * 20;
    controls.minDistance = radius * 0.02;
    controls.update();
    controls.enableDamping = true;
    sun.position.copy(center).add(new Vector3(0.6, 1.4, 0.9).multiplyScalar(radius * 3));
    sun.target.position.copy(center);
    fill.position.copy(center).add(new Vector3(-1, 0.4, -0.8).multiplyScalar(radius * 3));
    fill.target.position.copy(center);
    if (traceDot) traceDot.scale.setScalar(Math.max(radius * 0.014, 0.002));
    state.dirty = true;
  }

  // ---- controls panel -------------------------------------------------------------------
  const group = (title, extraClass) => {
    const g = el('fieldset', { class: `pv-group ${extraClass || ''}` });
    g.appendChild(el('legend', { text: title }));
    panel.appendChild(g);
    return g;
  };

  // timeline
  let playBtn = null;
  let scrub = null;
  let timeOut = null;
  if (times.length > 1 && duration > t0) {
    const g = group('Timeline', 'pv-timeline');
    playBtn = el('button', { type: 'button', class: 'pv-btn pv-play', 'aria-label': 'Play', text: '▶ Play' });
    scrub = el('input', { type: 'range', class: 'pv-scrub', min: String(t0), max: String(duration), step: 'any', value: String(t0), 'aria-label': 'Time' });
    timeOut = el('output', { class: 'pv-time', text: '' });
    const speed = el('select', { class: 'pv-speed', 'aria-label': 'Playback speed' });
    for (const s of SPEEDS) {
      const o = el('option', { value: String(s), text: `${s}×` });
      if (s === 1) o.selected = true;
      speed.appendChild(o);
    }
    const loop = el('input', { type: 'checkbox', checked: '' });
    loop.checked = true;
    g.append(
      el('div', { class: 'pv-row' }, [playBtn, scrub, timeOut]),
      el('div', { class: 'pv-row' }, [
        el('label', { class: 'pv-inline' }, [document.createTextNode('Speed '), speed]),
        el('label', { class: 'pv-inline' }, [loop, document.createTextNode(' Loop')]),
      ]),
    );
    playBtn.addEventListener('click', () => (state.playing ? pause() : play()));
    // hold playback while the thumb is dragged, resume after
    let resume = false;
    scrub.addEventListener('pointerdown', () => {
      resume = state.playing;
      if (resume) pause();
    });
    const release = () => {
      if (resume) play();
      resume = false;
    };
    scrub.addEventListener('pointerup', release);
    scrub.addEventListener('pointercancel', release);
    scrub.addEventListener('input', () => {
      state.t = clamp(parseFloat(scrub.value), t0, duration);
      state.mode = 'timeline';
      applyTime();
    });
    speed.addEventListener('change', () => (state.speed = parseFloat(speed.value) || 1));
    loop.addEventListener('change', () => (state.loop = loop.checked));
  }

  // joints
  const jointRows = [];
  let followBtn = null;
  if (joints.length > 0) {
    const g = group('Joints', 'pv-joints');
    joints.forEach((joint, j) => {
      const [lo, hi] = joint.range;
      const input = el('input', {
        type: 'range',
        class: 'pv-jslider',
        min: String(lo),
        max: String(hi),
        step: String((hi - lo) / 2000),
        value: String(clamp(state.q[j], lo, hi)),
        'aria-label': `${joint.name} (${joint.type})`,
      });
      const out = el('output', { class: 'pv-jval', text: showJoint(joint, state.q[j]) });
      const label = el('span', { class: 'pv-jname', text: joint.name });
      const lim = joint.limits ? `limits ${showJoint(joint, lo)} … ${showJoint(joint, hi)}` : `no limits (slider spans ${showJoint(joint, lo)} … ${showJoint(joint, hi)})`;
      label.title = `${joint.type}, ${lim}`;
      g.appendChild(el('div', { class: 'pv-jrow' }, [label, input, out]));
      input.addEventListener('input', () => {
        if (state.playing) pause();
        state.mode = 'sliders';
        state.q[j] = parseFloat(input.value);
        applyPose();
      });
      jointRows.push({ input, out });
    });
    followBtn = el('button', { type: 'button', class: 'pv-btn pv-follow', text: 'Follow timeline', title: 'Pose the arm from the animation again' });
    followBtn.disabled = true;
    followBtn.addEventListener('click', () => {
      state.mode = 'timeline';
      applyTime();
    });
    g.appendChild(el('div', { class: 'pv-row' }, [followBtn]));
  }

  // layers
  const layerBoxes = {};
  const layersGroup = group('Show', 'pv-layers');
  const swatch = (c, shape) => {
    const s = el('span', { class: `pv-swatch ${shape || ''}`, 'aria-hidden': 'true' });
    s.style.background = `#${new Color(c).getHexString()}`;
    return s;
  };
  const addToggle = (name, text, color, onChange, checked = true) => {
    const box = el('input', { type: 'checkbox' });
    box.checked = checked;
    box.addEventListener('change', () => onChange(box.checked));
    const lab = el('label', { class: 'pv-inline' }, [box, document.createTextNode(' '), color != null ? swatch(color) : null, document.createTextNode(text)]);
    layersGroup.appendChild(lab);
    layerBoxes[name] = box;
    return box;
  };
  const setLayer = (name, on) => {
    if (layers[name]) layers[name].visible = on;
    state.dirty = true;
  };
  if (layers.trace) addToggle('trace', 'Trace', COLORS.trace, (on) => setLayer('trace', on));
  if (layers.workspace) {
    addToggle('workspace', 'Workspace', COLORS.workspace, (on) => {
      setLayer('workspace', on);
      if (revolveBox) revolveBox.disabled = !on;
      if (wsRevolved) wsRevolved.visible = on && revolveBox && revolveBox.checked;
      state.dirty = true;
    });
  }
  let revolveBox = null;
  if (revolvable) {
    revolveBox = addToggle(
      'revolve',
      'Revolve',
      null,
      (on) => {
        if (on && !wsRevolved) {
          const mat = new MeshBasicMaterial({ color: COLORS.workspace, transparent: true, opacity: 0.12, depthWrite: false, side: DoubleSide });
          wsRevolved = new Mesh(revolvedGeometry(wsCells, wsFrame, 48), mat);
          wsRevolved.renderOrder = 3;
          world.add(wsRevolved);
        }
        if (wsRevolved) wsRevolved.visible = on && layers.workspace.visible;
        state.dirty = true;
      },
      false,
    );
    revolveBox.parentNode.title = 'Sweep the section about the waist axis (coarse)';
  }
  addToggle('grid', 'Grid', null, (on) => setLayer('grid', on));
  if (layers.picking) {
    const outcomes = fruits.map((m) => m.userData.fruit);
    const run = outcomes.some((f) => f.pickedAt !== null || f.outcome === 'picked' || f.outcome === 'skipped');
    addToggle('picking', run ? 'Picking' : 'Zone points', null, (on) => setLayer('picking', on));
    const leg = el('div', { class: 'pv-legend' });
    const item = (c, text, round) => el('span', { class: 'pv-legend-item' }, [swatch(c, round ? 'pv-round' : ''), document.createTextNode(text)]);
    if (outcomes.some((f) => f.pickedAt !== null)) leg.append(item(fruitColor, 'fruit (vanishes when picked)', true));
    if (outcomes.some((f) => f.outcome === 'reachable')) leg.append(item(fruitColor, 'reached with the required approach', true));
    if (outcomes.some((f) => f.outcome === 'unreachable')) leg.append(item(notReachedColor, run ? 'not picked (out of reach)' : 'not reached', true));
    if (outcomes.some((f) => f.outcome === 'skipped')) leg.append(item(notReachedColor, 'not picked', true));
    const pk = data.picking;
    if (Array.isArray(pk.plants) && pk.plants.length > 0) leg.append(item(COLORS.stem, 'stem'));
    if (Array.isArray(pk.bins) && pk.bins.length > 0) leg.append(item(COLORS.bin, 'bin'));
    layersGroup.appendChild(leg);
  }
  let gridStep = 0;

  // ---- state application ----------------------------------------------------------------
  const dotPos = new Vector3();
  function syncSliders() {
    jointRows.forEach(({ input, out }, j) => {
      const joint = joints[j];
      const q = state.q[j];
      if (state.mode === 'timeline') input.value = String(clamp(q, joint.range[0], joint.range[1]));
      out.textContent = showJoint(joint, q);
      const outside = joint.limits && (q < joint.limits[0] - 1e-9 || q > joint.limits[1] + 1e-9);
      out.classList.toggle('pv-over', !!outside);
      out.title = outside ? 'outside the joint limits' : '';
    });
    if (followBtn) followBtn.disabled = state.mode === 'timeline';
  }

  function updateStatus() {
    let s = `t = ${fmt(state.t, 2)} s`;
    if (state.mode === 'sliders') s += ' · posed by sliders';
    status.textContent = s;
    if (timeOut) timeOut.textContent = `${fmt(state.t, 2)} / ${fmt(duration, 2)} s`;
  }

  function updateTimeDependent() {
    if (traceDot && tracePts) {
      if (times.length > 0) samplePoint(times, tracePts, state.t, dotPos);
      else dotPos.set(...tracePts[tracePts.length - 1]);
      traceDot.position.copy(dotPos);
    }
    for (const m of fruits) {
      const p = m.userData.fruit.pickedAt;
      m.visible = !(p !== null && state.t >= p);
    }
    updateStatus();
    state.dirty = true;
  }

  // the timeline drives the arm (animation) and the sliders (joint values)
  function applyTime() {
    if (scrub) scrub.value = String(state.t);
    if (state.mode === 'timeline') {
      state.q = joints.map((j) => sampleScalar(times, j.values, state.t));
      if (mixer) setAnimationTime(state.t);
      else if (bodies.length > 0) poseFK(state.q);
    }
    syncSliders();
    updateTimeDependent();
  }

  function applyPose() {
    poseFK(state.q);
    syncSliders();
    updateStatus();
    state.dirty = true;
  }

  function play() {
    if (!playBtn) return;
    if (state.t >= duration - 1e-9) state.t = t0;
    state.playing = true;
    state.mode = 'timeline';
    playBtn.textContent = '❚❚ Pause';
    playBtn.setAttribute('aria-label', 'Pause');
    last = performance.now();
    applyTime();
  }
  function pause() {
    state.playing = false;
    if (playBtn) {
      playBtn.textContent = '▶ Play';
      playBtn.setAttribute('aria-label', 'Play');
    }
  }

  // ---- picking tooltip ---------------------------------------------------------------------
  const ray = new Raycaster();
  const ndc = new Vector2();
  function fruitAt(ev) {
    if (fruits.length === 0 || !layers.picking || !layers.picking.visible) return null;
    const r = canvas.getBoundingClientRect();
    ndc.set(((ev.clientX - r.left) / r.width) * 2 - 1, -((ev.clientY - r.top) / r.height) * 2 + 1);
    ray.setFromCamera(ndc, camera);
    const hit = ray.intersectObjects(fruits.filter((m) => m.visible), false)[0];
    return hit ? hit.object.userData.fruit : null;
  }
  function showTip(ev) {
    const f = fruitAt(ev);
    if (!f) {
      tooltip.hidden = true;
      return;
    }
    const what = f.pickedAt !== null ? `picked at t = ${fmt(f.pickedAt, 2)} s` : f.outcome;
    tooltip.textContent = `${f.id}: ${what} · ⌀ ${showLength(2 * f.radius)} · (x, y, z) = ${showPoint(f.position)}`;
    const r = stage.getBoundingClientRect();
    tooltip.hidden = false;
    const x = ev.clientX - r.left;
    const y = ev.clientY - r.top;
    tooltip.style.left = `${Math.min(x + 12, Math.max(0, r.width - tooltip.offsetWidth - 4))}px`;
    tooltip.style.top = `${y + 16 + tooltip.offsetHeight > r.height ? y - tooltip.offsetHeight - 8 : y + 16}px`;
  }
  canvas.addEventListener('pointermove', (ev) => {
    if (ev.buttons === 0) showTip(ev);
  });
  canvas.addEventListener('pointerdown', (ev) => {
    if (ev.pointerType !== 'mouse') showTip(ev);
    else tooltip.hidden = true;
  });
  canvas.addEventListener('pointerleave', () => (tooltip.hidden = true));

  resetBtn.addEventListener('click', () => frame());

  // ---- sizing and the render loop -------------------------------------------------------
  function resize() {
    const w = Math.max(1, stage.clientWidth);
    const h = Math.max(1, stage.clientHeight);
    renderer.setSize(w, h, false);
    camera.aspect = w / h;
    camera.updateProjectionMatrix();
    state.dirty = true;
  }
  if (window.ResizeObserver) new ResizeObserver(resize).observe(stage);
  window.addEventListener('resize', resize);

  const camDir = new Vector3();
  function render() {
    const w = stage.clientWidth;
    const h = stage.clientHeight;
    renderer.setScissorTest(false);
    renderer.setViewport(0, 0, w, h);
    renderer.clear();
    renderer.render(scene, camera);
    // gizmo, bottom left
    const gs = Math.round(Math.min(120, Math.max(80, Math.min(w, h) * 0.2)));
    camDir.set(0, 0, 1).applyQuaternion(camera.quaternion);
    gizmoCam.position.copy(camDir).multiplyScalar(4);
    gizmoCam.quaternion.copy(camera.quaternion);
    gizmoCam.updateMatrixWorld();
    renderer.setScissorTest(true);
    renderer.setScissor(0, 0, gs, gs);
    renderer.setViewport(0, 0, gs, gs);
    renderer.clearDepth();
    renderer.render(gizmoScene, gizmoCam);
    renderer.setScissorTest(false);
  }

  let last = performance.now();
  function tick(now) {
    const dt = Math.min(0.1, Math.max(0, (now - last) / 1000));
    last = now;
    if (state.playing) {
      let t = state.t + dt * state.speed;
      if (t >= duration) {
        if (state.loop) t = t0 + ((t - t0) % Math.max(duration - t0, 1e-9));
        else {
          t = duration;
          pause();
        }
      }
      state.t = t;
      applyTime();
    }
    if (controls.update()) state.dirty = true;
    if (state.dirty) {
      state.dirty = false;
      render();
    }
    requestAnimationFrame(tick);
  }

  function finish() {
    gridStep = buildGrid();
    hint.textContent = `grid ${trim(gridStep * lengthScale)} ${lengthUnit} · drag to orbit, right-drag to pan, scroll to zoom`;
    resize();
    frame();
    applyTime();
    requestAnimationFrame(tick);
  }

  const api = {
    state,
    joints,
    get bodies() {
      return bodies;
    },
    scene,
    camera,
    setTime(t) {
      state.t = clamp(t, t0, Math.max(t0, duration));
      state.mode = 'timeline';
      applyTime();
    },
    setJoint(j, q) {
      if (state.playing) pause();
      state.mode = 'sliders';
      state.q[j] = q;
      if (jointRows[j]) jointRows[j].input.value = String(q);
      applyPose();
    },
    poseFK,
    play,
    pause,
    frame,
    ready: null,
  };

  api.ready = (typeof data.glb === 'string' && data.glb.length > 0
    ? loadGlb(data.glb).then(attachGltf, (e) => {
        console.error('pickarm viewer: could not read the glb:', e);
        const m = el('div', { class: 'pv-note', text: `The arm model could not be read (${e && e.message ? e.message : e}); showing the rest of the scene.` });
        stage.appendChild(m);
      })
    : Promise.resolve()
  ).then(() => {
    finish();
    return api;
  });
  return api;
}

/** Reads the scene JSON of element `id`, or writes why not into `host` and returns null. */
function readScene(host, id) {
  const src = document.getElementById(id);
  if (!src) {
    showMessage(host, `The 3-D viewer found no scene data (#${id}).`);
    return null;
  }
  let data;
  try {
    data = JSON.parse(src.textContent);
  } catch (e) {
    showMessage(host, `The 3-D viewer could not read its scene data: ${e.message}`);
    return null;
  }
  if (!data || typeof data !== 'object') {
    showMessage(host, 'The 3-D viewer could not read its scene data.');
    return null;
  }
  return data;
}

/** Mounts one viewer into `host` from the scene in element `sceneId`; its API or null. */
function bootOne(host, sceneId) {
  if (!host || host.dataset.pvMounted) return null;
  host.dataset.pvMounted = '1';
  const data = readScene(host, sceneId);
  if (!data) return null;
  if (!webgl2Available()) {
    showMessage(host, 'The 3-D viewer needs WebGL 2, which this browser does not provide or has turned off (check hardware acceleration). The rest of the report is unaffected.');
    return null;
  }
  try {
    return mount(host, data);
  } catch (e) {
    console.error('pickarm viewer:', e);
    showMessage(host, `The 3-D viewer failed to start: ${e && e.message ? e.message : e}`);
    return null;
  }
}

// The main viewer (#pickarm-viewer with #pickarm-scene) is `window.pickarmViewer`; further
// viewers are hosts with a `data-scene` attribute naming their scene element (a report's
// picking run), all of them in `window.pickarmViewers` in page order.
function boot() {
  const all = [];
  const main = bootOne(document.getElementById(HOST_ID), SCENE_ID);
  if (main) {
    window.pickarmViewer = main;
    all.push(main);
  }
  window.pickarmViewers = all;
  // Further viewers mount when asked (a button in their host): one WebGL context until
  // then, and the page's main viewer stays the only one a script finds at load.
  for (const host of document.querySelectorAll('.pickarm-viewer[data-scene]')) {
    if (host.dataset.pvMounted) continue;
    const button = document.createElement('button');
    button.type = 'button';
    button.className = 'pv-open';
    button.textContent = host.dataset.label || 'Open the 3-D view';
    button.addEventListener('click', () => {
      button.remove();
      const api = bootOne(host, host.dataset.scene);
      if (api) all.push(api);
    });
    host.appendChild(button);
  }
}

if (document.readyState === 'loading') document.addEventListener('DOMContentLoaded', boot);
else boot();
