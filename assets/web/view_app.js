// The page: timeline and playback, cameras (orbit, top, follow a clicked UAV),
// the selected UAV's panel, the side panel, and URL parameters
//   ?t=SECONDS&camera=orbit|top|follow&uav=ID&zones=0|1&trail=SECONDS&speed=X&play=0|1
// window.starlingView exposes the state to the browser test (tests/browser/).
'use strict';

(function () {
  var $ = function (id) { return document.getElementById(id); };
  var params = new URLSearchParams(location.search);

  function fatal(message) {
    $('fatal').hidden = false;
    $('fatal').textContent = 'starling view: ' + message;
    console.error('starling view: ' + message);
  }

  var data;
  try {
    data = StarlingData.load(JSON.parse($('starling-data').textContent));
  } catch (e) {
    fatal('cannot read the embedded run data: ' + e.message);
    return;
  }
  var scene;
  try {
    scene = new StarlingScene.Scene(data, $('scene'));
  } catch (e) {
    fatal('cannot start WebGL (needed for the 3-D view): ' + e.message);
    return;
  }

  var state = { t: 0, playing: false, speed: 1, selected: -1, camera: 'orbit' };
  var b = scene.bounds;

  // --- cameras -----------------------------------------------------------------
  var persp = new THREE.PerspectiveCamera(45, 1, 0.5, 1e6);
  persp.up.set(0, 0, 1);
  var controls = new THREE.OrbitControls(persp, $('scene'));
  controls.enableDamping = false;
  var ortho = new THREE.OrthographicCamera(-1, 1, 1, -1, 1, 1e6);
  var topFrame = null;  // world rectangle the top camera shows: x0, x1, y0, y1

  function swarmCentre(at) {
    var c = [0, 0, 0], p = { p: [0, 0, 0] };
    for (var i = 0; i < data.n; ++i) {
      StarlingData.uav(data, at, i, p);
      c[0] += p.p[0] / data.n; c[1] += p.p[1] / data.n; c[2] += p.p[2] / data.n;
    }
    return c;
  }

  // Orbit start, like the PNG renderer's chase camera: behind the swarm's mean
  // heading, 35 deg above it, far enough to see every UAV and the leader.
  function resetOrbit() {
    var at = StarlingData.locate(data, state.t), c = swarmCentre(at), st = { p: [0, 0, 0] };
    var r = 0, hx = 0, hy = 0;
    for (var i = 0; i < data.n; ++i) {
      StarlingData.uav(data, at, i, st);
      r = Math.max(r, Math.hypot(st.p[0] - c[0], st.p[1] - c[1], st.p[2] - c[2]));
      hx += Math.cos(st.psi); hy += Math.sin(st.psi);
    }
    var l = StarlingData.leader(data, at, [0, 0, 0]);
    r = Math.max(r, Math.hypot(l[0] - c[0], l[1] - c[1], l[2] - c[2]), 4);
    var dist = Math.max(30, 2.2 * r / Math.tan(persp.fov * Math.PI / 360)), heading = Math.atan2(hy, hx);
    var el = 35 * Math.PI / 180;
    controls.target.set(c[0], c[1], c[2]);
    persp.position.set(c[0] - dist * Math.cos(el) * Math.cos(heading), c[1] - dist * Math.cos(el) * Math.sin(heading),
                       c[2] + dist * Math.sin(el));
    controls.update();
    dirty = true;
  }

  // The top view: straight down, +x right, +y up, fitting everything the run shows.
  function fitTop() {
    var w = $('scene').clientWidth || 1, h = $('scene').clientHeight || 1;
    var cx = (b.lo[0] + b.hi[0]) / 2, cy = (b.lo[1] + b.hi[1]) / 2;
    var hw = Math.max(b.hi[0] - b.lo[0], 10) * 0.55, hh = Math.max(b.hi[1] - b.lo[1], 10) * 0.55;
    if (hw / hh > w / h) hh = hw * h / w; else hw = hh * w / h;
    ortho.left = -hw; ortho.right = hw; ortho.top = hh; ortho.bottom = -hh;
    ortho.near = 1; ortho.far = (b.hi[2] - b.lo[2]) + 2000;
    ortho.position.set(cx, cy, b.hi[2] + 1000);
    ortho.up.set(0, 1, 0);
    ortho.lookAt(cx, cy, b.lo[2]);
    ortho.updateProjectionMatrix();
    topFrame = { x0: cx - hw, x1: cx + hw, y0: cy - hh, y1: cy + hh };
  }

  function camera() { return state.camera === 'top' ? ortho : persp; }

  function resize() {
    var c = $('scene'), w = c.clientWidth, h = c.clientHeight;
    scene.renderer.setSize(w, h, false);
    persp.aspect = w / h;
    persp.updateProjectionMatrix();
    fitTop();
    plots.layout();
    dirty = true;
  }

  // --- picking and the selected UAV --------------------------------------------
  var raycaster = new THREE.Raycaster();
  function pick(clientX, clientY) {
    var c = $('scene'), r = c.getBoundingClientRect();
    var ndc = new THREE.Vector2((clientX - r.left) / r.width * 2 - 1, -(clientY - r.top) / r.height * 2 + 1);
    raycaster.setFromCamera(ndc, camera());
    var ray = raycaster.ray, best = -1, bestPx = Infinity, p = new THREE.Vector3(), q = new THREE.Vector3();
    var mpp = function (v) {
      var cam = camera();
      return cam.isOrthographicCamera ? (cam.top - cam.bottom) / r.height
                                      : 2 * cam.position.distanceTo(v) * Math.tan(cam.fov * Math.PI / 360) / r.height;
    };
    for (var i = 0; i < data.n; ++i) {
      p.fromArray(scene.positions, 3 * i);
      ray.closestPointToPoint(p, q);
      var px = q.distanceTo(p) / mpp(p);  // miss distance in pixels
      if (px < 12 && px < bestPx) { best = i; bestPx = px; }
    }
    select(best);
    if (best >= 0 && state.camera !== 'top') setCamera('follow');
  }

  function select(i) {
    state.selected = i;
    $('selected').hidden = i < 0;
    dirty = true;
  }

  function panelText() {
    var i = state.selected;
    if (i < 0) return '';
    var s = scene.states[i], p = s.p, at = scene.at, lead = StarlingData.leader(data, at, [0, 0, 0]);
    var nearest = Infinity, c = [0, 0, 0];
    data.obstacles.forEach(function (o) {
      nearest = Math.min(nearest, StarlingData.clearance(o, StarlingData.obstacleCenter(o, at, c), p));
    });
    var dl = Math.hypot(p[0] - lead[0], p[1] - lead[1], p[2] - lead[2]);
    return 'UAV ' + i + '   pattern ' + data.modes[s.mode] + '\n' +
      'position  ' + p.map(function (v) { return v.toFixed(1); }).join(', ') + ' m\n' +
      'heading   ' + (s.psi * 180 / Math.PI).toFixed(1) + ' deg\n' +
      'speed     ' + s.V.toFixed(2) + ' m/s   climb ' + s.hdot.toFixed(2) + ' m/s\n' +
      'to leader ' + dl.toFixed(1) + ' m\n' +
      'clearance ' + (isFinite(nearest) ? nearest.toFixed(1) + ' m (nearest obstacle surface)' : 'no obstacles') +
      '\n' + (state.camera === 'follow' ? 'following: drag to orbit, Esc to stop' : 'camera "follow selected" follows it');
  }

  function setCamera(mode) {
    if (mode === 'follow' && state.selected < 0) mode = 'orbit';
    state.camera = mode;
    $('camera').value = mode;
    controls.enabled = mode !== 'top';
    dirty = true;
  }

  // --- time ----------------------------------------------------------------------
  function seek(t) {
    state.t = Math.min(data.duration, Math.max(0, t));
    dirty = true;
  }
  function setPlaying(on) {
    state.playing = on;
    if (on && state.t >= data.duration) state.t = 0;
    $('play').textContent = on ? 'Pause' : 'Play';
  }

  // --- side panel ------------------------------------------------------------------
  function sidePanel() {
    $('title').textContent = data.run.scenario + ' \u2014 ' + data.run.controller;
    var legend = [['collective', StarlingScene.colours.modes[0]], ['evasion', StarlingScene.colours.modes[1]],
                  ['following', StarlingScene.colours.modes[2]], ['leader', StarlingScene.colours.leader],
                  ['obstacle', StarlingScene.colours.obstacle], ['moving', StarlingScene.colours.threat],
                  ['safety zone', StarlingScene.colours.zone]];
    $('legend').innerHTML = legend.map(function (l) {
      return '<span class="entry"><span class="swatch" style="background:#' + ('00000' + l[1].toString(16)).slice(-6) +
             '"></span>' + l[0] + '</span>';
    }).join(' ');
    var rows = [['UAVs', data.n], ['samples shown', data.t.length + ' of ' + data.run.recorded_samples +
                ' (every ' + data.run.every + ', ' + (data.run.every * data.run.sample_period).toFixed(3) + ' s)']];
    // summary.json flattened: nested fields as "a.b", numbers to 4 significant digits.
    (function flatten(obj, prefix) {
      Object.keys(obj).forEach(function (k) {
        var v = obj[k];
        if (v !== null && typeof v === 'object' && !Array.isArray(v)) flatten(v, prefix + k + '.');
        else rows.push([prefix + k, typeof v === 'number' && !Number.isInteger(v) ? String(+v.toPrecision(4))
                                                                                : JSON.stringify(v).replace(/^"|"$/g, '')]);
      });
    })(data.summary, '');
    var table = $('summary');
    rows.forEach(function (r) {
      var tr = table.insertRow();
      tr.insertCell().textContent = r[0];
      tr.insertCell().textContent = r[1];
    });
    $('scenario').textContent = data.scenarioYaml;
  }

  function hud() {
    var m = plots.valuesAt(state.t), f = function (v, d) { return v === null || v === undefined ? '-' : v.toFixed(d); };
    return 't = ' + state.t.toFixed(2) + ' s   ' + data.run.scenario + ' / ' + data.run.controller + '\n' +
      'order ' + f(m.order, 3) + '   safety ' + f(m.safety, 3) + '   tracking ' + f(m.tracking_error, 1) + ' m\n' +
      'grid ' + scene.gridStep + ' m, bold ' + 10 * scene.gridStep + ' m';
  }

  // --- wiring ------------------------------------------------------------------------
  var plots = new StarlingPlots.Plots($('plots'), data.metrics, data.duration, seek);
  sidePanel();
  $('time').max = String(data.duration);
  $('time').addEventListener('input', function () { seek(parseFloat($('time').value)); });
  $('play').addEventListener('click', function () { setPlaying(!state.playing); });
  $('speed').addEventListener('change', function () { state.speed = parseFloat($('speed').value); });
  $('trail').addEventListener('input', function () {
    scene.trailSeconds = parseFloat($('trail').value);
    $('trail-value').textContent = scene.trailSeconds + ' s';
    dirty = true;
  });
  $('zones').addEventListener('change', function () { scene.setZonesVisible($('zones').checked); dirty = true; });
  $('camera').addEventListener('change', function () { setCamera($('camera').value); });
  $('fit').addEventListener('click', function () { if (state.camera === 'follow') setCamera('orbit'); resetOrbit(); });
  controls.addEventListener('change', function () { dirty = true; });
  var down = null;
  $('scene').addEventListener('pointerdown', function (e) { down = [e.clientX, e.clientY]; });
  $('scene').addEventListener('pointerup', function (e) {
    if (down && Math.hypot(e.clientX - down[0], e.clientY - down[1]) < 4) pick(e.clientX, e.clientY);
    down = null;
  });
  document.addEventListener('keydown', function (e) {
    if (e.code === 'Space' && e.target.tagName !== 'SELECT') { setPlaying(!state.playing); e.preventDefault(); }
    if (e.key === 'Escape') { select(-1); if (state.camera === 'follow') setCamera('orbit'); }
  });
  window.addEventListener('resize', resize);

  // URL parameters (the browser test uses t, camera, zones).
  if (params.has('t')) seek(parseFloat(params.get('t')) || 0);
  if (params.has('trail')) { $('trail').value = params.get('trail'); $('trail').dispatchEvent(new Event('input')); }
  if (params.get('zones') === '0') { $('zones').checked = false; scene.setZonesVisible(false); }
  if (params.has('speed')) { state.speed = parseFloat(params.get('speed')) || 1; $('speed').value = String(state.speed); }
  resetOrbit();
  if (params.has('uav')) select(Math.min(data.n - 1, Math.max(0, parseInt(params.get('uav'), 10) || 0)));
  setCamera(params.get('camera') || 'orbit');
  setPlaying(params.has('play') ? params.get('play') === '1' : !params.has('t'));

  var dirty = true, last = null, frames = 0, followed = null;
  resize();
  function frame(now) {
    if (state.playing && last !== null) {
      seek(state.t + (now - last) / 1000 * state.speed);
      if (state.t >= data.duration) setPlaying(false);
    }
    last = now;
    if (dirty) {
      var cam = camera();
      scene.update(state.t, cam);
      if (state.camera === 'follow' && state.selected >= 0) {
        // Keep the camera's offset from the followed UAV; orbiting still turns it around.
        var p = new THREE.Vector3().fromArray(scene.positions, 3 * state.selected);
        if (followed !== state.selected) { controls.target.copy(p); followed = state.selected; }
        var delta = p.clone().sub(controls.target);
        persp.position.add(delta); controls.target.add(delta); controls.update();
      } else {
        followed = null;
      }
      scene.render(cam);
      $('time').value = String(state.t);
      $('clock').textContent = state.t.toFixed(2) + ' s';
      $('hud').textContent = hud();
      if (state.selected >= 0) $('selected').textContent = panelText();
      plots.cursor(state.t);
      dirty = state.playing;
      ++frames;
    }
    requestAnimationFrame(frame);
  }
  requestAnimationFrame(frame);

  window.starlingView = {
    time: function () { return state.t; },
    seek: seek,
    frames: function () { return frames; },
    topFrame: function () { return topFrame; },
    canvasRect: function () { var r = $('scene').getBoundingClientRect(); return [r.left, r.top, r.width, r.height]; },
    selected: function () { return state.selected; },
    rendered: function () { return frames > 0 && !dirty; },
    duration: data.duration,
    internals: { scene: scene, perspective: persp, controls: controls },  // for debugging in the console
  };
})();
