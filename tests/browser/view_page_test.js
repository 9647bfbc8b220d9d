// ctest `view_page` (label browser): `starling view` of a small run, opened from
// a file:// URL in headless Chromium. Checks: no console error, no network
// request; in the top view at a chosen time obstacles, UAVs and the leader are
// drawn where the run's CSV files put them; the zones toggle, the scrubber, a
// plot click and a UAV click change what they should; follow mode tracks a UAV.
// Usage: node view_page_test.js STARLING_EXE SOURCE_DIR WORK_DIR. Exit 77 = skipped (no chromium).
'use strict';
const fs = require('fs');
const path = require('path');
const { execFileSync } = require('child_process');
const { Browser } = require('./cdp');
const { decodePng } = require('./png');

const [exe, sourceDir, workDir] = process.argv.slice(2);
const T = 2.7;  // s, a recorded sample time of tests/data/view/shapes.yaml with UAVs in two patterns
const failures = [];
const check = (ok, what) => { console.log(`${ok ? 'ok  ' : 'FAIL'} ${what}`); if (!ok) failures.push(what); };

function findChromium() {
  const names = process.env.CHROMIUM ? [process.env.CHROMIUM] : ['chromium', 'chromium-browser'];
  for (const n of names) {
    if (n.includes('/') && fs.existsSync(n)) return n;
    for (const dir of (process.env.PATH || '').split(':')) {
      const p = path.join(dir, n);
      if (fs.existsSync(p)) return p;
    }
  }
  return null;
}

/// Rows of a run's CSV file at time t (the `t` column as text), as objects.
function rowsAt(file, t) {
  const [header, ...lines] = fs.readFileSync(file, 'utf8').trim().split('\n');
  const cols = header.split(',');
  return lines.map((l) => Object.fromEntries(l.split(',').map((v, k) => [cols[k], v])))
              .filter((r) => Math.abs(parseFloat(r.t) - t) < 1e-9);
}
function sampleTimes(file) {
  const lines = fs.readFileSync(file, 'utf8').trim().split('\n').slice(1);
  return [...new Set(lines.map((l) => parseFloat(l.split(',')[0])))];
}

// Lit colour of a surface facing up (palette.hpp): c * (0.40 + 0.60 n.L), n.L = 0.85 / |(-0.4, -0.3, 0.85)|.
const UP = 0.40 + 0.60 * 0.85 / Math.hypot(0.40, 0.30, 0.85);
const hex = (h) => [(h >> 16) & 255, (h >> 8) & 255, h & 255];
const COLOURS = { obstacle: hex(0xBDAD9C), threat: hex(0xB352B3), leader: hex(0xFACC1A),
                  collective: hex(0x2666D9), evasion: hex(0xF2800D), following: hex(0x1AA64D) };
const near = (p, c, tol) => p.every((v, k) => Math.abs(v - c[k]) <= tol);
// p is colour c under some lighting s in [0.35, 1.05] (any face of a lit mesh).
function shadeOf(p, c) {
  const s = (p[0] * c[0] + p[1] * c[1] + p[2] * c[2]) / (c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
  return s >= 0.35 && s <= 1.05 && p.every((v, k) => Math.abs(v - s * c[k]) <= 24);
}
function anyAround(img, x, y, r, test) {
  for (let dy = -r; dy <= r; ++dy) for (let dx = -r; dx <= r; ++dx) if (test(img.at(x + dx, y + dy))) return true;
  return false;
}

async function main() {
  const chromium = findChromium();
  if (!chromium) {
    console.log('SKIP: chromium not found (scripts/setup installs Debian\'s chromium)');
    return 77;
  }
  fs.rmSync(workDir, { recursive: true, force: true });
  fs.mkdirSync(workDir, { recursive: true });
  const run = path.join(workDir, 'run'), html = path.join(workDir, 'view.html');
  execFileSync(exe, ['run', path.join(sourceDir, 'tests/data/view/shapes.yaml'), '--out', run, '--force', '--quiet']);
  execFileSync(exe, ['view', run, '--out', html, '--quiet']);
  const pageUrl = 'file://' + path.resolve(html);

  const profile = fs.mkdtempSync(path.join(workDir, 'profile-'));
  const browser = new Browser(chromium, ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic',
    '--no-first-run', '--disable-background-networking', '--disable-component-update', '--disable-sync',
    '--enable-unsafe-swiftshader', '--window-size=1400,900', `--user-data-dir=${profile}`, 'about:blank']);
  try {
    return await drive(browser, pageUrl, run);
  } finally {
    await browser.close();
  }
}

async function drive(browser, pageUrl, run) {
  const errors = [], requests = [];
  browser.on((m) => {
    if (m.method === 'Runtime.exceptionThrown') errors.push(m.params.exceptionDetails.exception?.description || m.params.exceptionDetails.text);
    if (m.method === 'Runtime.consoleAPICalled' && m.params.type === 'error') errors.push(m.params.args.map((a) => a.value).join(' '));
    if (m.method === 'Log.entryAdded' && m.params.entry.level === 'error') errors.push(m.params.entry.text + ' ' + (m.params.entry.url || ''));
    if (m.method === 'Network.requestWillBeSent') requests.push(m.params.request.url);
  });
  const { targetId } = await browser.send('Target.createTarget', { url: 'about:blank' });
  const { sessionId } = await browser.send('Target.attachToTarget', { targetId, flatten: true });
  const send = (method, params) => browser.send(method, params, sessionId);
  for (const domain of ['Runtime', 'Log', 'Network', 'Page']) await send(`${domain}.enable`);
  await send('Emulation.setDeviceMetricsOverride', { width: 1400, height: 900, deviceScaleFactor: 1, mobile: false });
  const evaluate = async (expr) => {
    const r = await send('Runtime.evaluate', { expression: expr, returnByValue: true, awaitPromise: true });
    if (r.exceptionDetails) throw new Error(`${expr}: ${r.exceptionDetails.exception?.description}`);
    return r.result.value;
  };
  const settle = async () => {
    for (let k = 0; k < 300; ++k) {
      if (await evaluate('!!(window.starlingView && window.starlingView.rendered())')) {
        await evaluate('new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)))');
        return true;
      }
      await new Promise((r) => setTimeout(r, 100));
    }
    return false;
  };
  const shot = async (name) => {
    const { data } = await send('Page.captureScreenshot', { format: 'png' });
    const buf = Buffer.from(data, 'base64');
    fs.writeFileSync(path.join(path.dirname(run), name), buf);
    return decodePng(buf);
  };
  const click = async (x, y) => {
    for (const type of ['mousePressed', 'mouseReleased'])
      await send('Input.dispatchMouseEvent', { type, x, y, button: 'left', clickCount: 1, pointerType: 'mouse' });
  };
  const rectOf = (sel) => evaluate(`(() => { const r = document.querySelector('${sel}').getBoundingClientRect(); return [r.left, r.top, r.width, r.height]; })()`);

  await send('Page.navigate', { url: `${pageUrl}?t=${T}&camera=top&zones=0&trail=0` });
  check(await settle(), 'the page renders (window.starlingView.rendered())');
  check(Math.abs(await evaluate('starlingView.time()') - T) < 1e-9, `the page starts at t = ${T} from the URL`);
  const img = await shot('top.png');
  const frame = await evaluate('starlingView.topFrame()');
  const [cl, ct, cw, ch] = await evaluate('starlingView.canvasRect()');
  const toPx = (x, y) => [cl + (x - frame.x0) / (frame.x1 - frame.x0) * cw, ct + (frame.y1 - y) / (frame.y1 - frame.y0) * ch];

  // Obstacles: the centre of each top face, in the static or the threat colour.
  const obstacles = rowsAt(path.join(run, 'obstacles.csv'), T);
  const scenario = fs.readFileSync(path.join(run, 'scenario.yaml'), 'utf8');
  // tests/data/view/shapes.yaml, in order: moving or not, and the largest horizontal half-extent (m).
  const moving = [false, false, false, true, true, false], footprint = [6, 7, 7.3, 5, 5.7, 3];
  check(obstacles.length === moving.length && scenario.includes('view_shapes'), `obstacles.csv has the ${moving.length} obstacles at t = ${T}`);
  obstacles.forEach((o, k) => {
    const [px, py] = toPx(+o.x, +o.y), want = (moving[k] ? COLOURS.threat : COLOURS.obstacle).map((v) => v * UP);
    const got = img.at(px, py);
    check(near(got, want, 14), `obstacle ${k} top at pixel (${px.toFixed(0)}, ${py.toFixed(0)}): rgb ${got} ~ ${want.map(Math.round)}`);
  });

  // UAVs clear of obstacles and of each other, in their pattern's colour; the leader in gold.
  const uavs = rowsAt(path.join(run, 'trajectory.csv'), T);
  const leader = rowsAt(path.join(run, 'leader.csv'), T)[0];
  const px = uavs.map((u) => toPx(+u.x, +u.y)), lpx = toPx(+leader.x, +leader.y);
  let drawn = 0, isolated = 0;
  const patterns = new Set();
  uavs.forEach((u, i) => {
    const crowded = px.some((p, j) => j !== i && Math.hypot(p[0] - px[i][0], p[1] - px[i][1]) < 14) ||
                    Math.hypot(lpx[0] - px[i][0], lpx[1] - px[i][1]) < 14 ||
                    obstacles.some((o, k) => Math.hypot(+o.x - +u.x, +o.y - +u.y) < footprint[k] + 2);
    if (crowded) return;
    ++isolated;
    patterns.add(u.mode);
    const ok = anyAround(img, px[i][0], px[i][1], 3, (p) => shadeOf(p, COLOURS[u.mode]));
    drawn += ok;
    if (!ok) console.log(`  UAV ${i} (${u.mode}) not found at pixel (${px[i].map((v) => v.toFixed(0))}): rgb ${img.at(...px[i])}`);
  });
  check(isolated >= 3 && drawn === isolated && patterns.size >= 2,
        `${drawn} of ${isolated} isolated UAVs (${[...patterns].join(', ')}) drawn in their pattern colour where trajectory.csv puts them`);
  check(anyAround(img, lpx[0], lpx[1], 3, (p) => shadeOf(p, COLOURS.leader)), 'the leader is drawn in gold where leader.csv puts it');

  // The safety-zone toggle tints the obstacles' tops.
  const [zx, zy, zw, zh] = await rectOf('#zones');
  await click(zx + zw / 2, zy + zh / 2);
  await settle();
  const zoned = await shot('zones.png');
  const [ox, oy] = toPx(+obstacles[0].x, +obstacles[0].y);
  const before = img.at(ox, oy), after = zoned.at(ox, oy);
  check(after[0] - after[1] > before[0] - before[1] + 10, `the safety zones toggle tints obstacle 0: rgb ${before} -> ${after}`);

  // A UAV click selects it (the top camera stays).
  const pickable = uavs.findIndex((u, i) => !px.some((p, j) => j !== i && Math.hypot(p[0] - px[i][0], p[1] - px[i][1]) < 16));
  check(pickable >= 0, 'a UAV stands apart enough to be clicked');
  if (pickable >= 0) {
    await click(px[pickable][0] + 2, px[pickable][1] + 1);
    await settle();
    const panel = await evaluate("document.getElementById('selected').textContent");
    check(await evaluate('starlingView.selected()') === pickable && panel.includes(`UAV ${pickable}`) && panel.includes(`pattern ${uavs[pickable].mode}`),
          `clicking UAV ${pickable} selects it and the panel shows its pattern: "${panel.split('\n')[0]}"`);
  }

  // Clicking the first plot a quarter of the way along its time axis jumps there.
  const duration = await evaluate('starlingView.duration');
  const [pl, pt, pw, ph] = await rectOf('#plots canvas');
  await click(pl + 42 + 0.25 * (pw - 48), pt + ph / 2);  // plot area: 42 px left and 6 px right margins
  await settle();
  const tPlot = await evaluate('starlingView.time()');
  check(Math.abs(tPlot - 0.25 * duration) < 0.02 * duration, `a plot click at 25% jumps to t = ${tPlot.toFixed(2)} s`);

  // Dragging the scrubber to 80% moves time and the moving obstacles with it.
  const [sl, st, sw, sh] = await rectOf('#time');
  await click(sl + 0.8 * sw, st + sh / 2);
  await settle();
  const t2 = await evaluate('starlingView.time()');
  check(Math.abs(t2 - 0.8 * duration) < 0.05 * duration, `the scrubber at 80% moves to t = ${t2.toFixed(2)} s`);
  const later = await shot('scrubbed.png');
  let changed = 0;
  for (let k = 0; k < later.rgb.length; k += 3) changed += later.rgb[k] !== zoned.rgb[k] || later.rgb[k + 1] !== zoned.rgb[k + 1];
  check(changed > 500, `the picture changes after scrubbing (${changed} pixels)`);
  const times = sampleTimes(path.join(run, 'obstacles.csv'));
  const tNear = times.reduce((a, b) => (Math.abs(b - t2) < Math.abs(a - t2) ? b : a));
  const threat = rowsAt(path.join(run, 'obstacles.csv'), tNear)[3];
  const [mx, my] = toPx(+threat.x, +threat.y);
  check(anyAround(later, mx, my, 2, (p) => shadeOf(p, COLOURS.threat)), `the moving sphere is drawn at its t = ${tNear} position`);
  const [mx0, my0] = toPx(+obstacles[3].x, +obstacles[3].y);
  check(!shadeOf(later.at(mx0, my0), COLOURS.threat), `and no longer where it was at t = ${T}`);

  // Following a UAV: the orbit camera's target stays on it as time moves.
  await send('Page.navigate', { url: `${pageUrl}?t=1&camera=follow&uav=2` });
  await settle();
  await evaluate('starlingView.seek(5)');
  await settle();
  const gap = await evaluate(`(() => { const i = starlingView.internals, p = i.scene.states[2].p;
    return Math.hypot(i.controls.target.x - p[0], i.controls.target.y - p[1], i.controls.target.z - p[2]); })()`);
  const uav2 = rowsAt(path.join(run, 'trajectory.csv'), 5).find((u) => u.id === '2');
  const at5 = await evaluate('starlingView.internals.scene.states[2].p');
  check(gap < 1e-3 && Math.hypot(at5[0] - uav2.x, at5[1] - uav2.y, at5[2] - uav2.h) < 0.05,
        `follow mode keeps the camera on UAV 2 at t = 5 (target ${gap.toFixed(4)} m off it)`);

  check(errors.length === 0, `no console errors${errors.length ? ': ' + errors.join(' | ') : ''}`);
  const foreign = requests.filter((u) => u.split('?')[0] !== pageUrl && !/^(data|blob|about):/.test(u));
  check(foreign.length === 0, `no request but the page itself${foreign.length ? ': ' + foreign.join(' ') : ''}`);
  return failures.length === 0 ? 0 : 1;
}

main().then((code) => process.exit(code), (e) => { console.error(e.stack || e); process.exit(1); });
