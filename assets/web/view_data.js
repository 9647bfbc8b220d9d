// The run's data as the page uses it: decodes the embedded JSON (layout in
// render/src/web_replay.cpp) and answers "where was everything at time t".
'use strict';

var StarlingData = (function () {
  function bytes(b64) {
    var s = atob(b64), out = new Uint8Array(s.length);
    for (var i = 0; i < s.length; ++i) out[i] = s.charCodeAt(i);
    return out.buffer;
  }
  function Int16(b64) { return new Int16Array(bytes(b64)); }
  function Float32(b64) { return new Float32Array(bytes(b64)); }

  function load(json) {
    var d = {
      run: json.run, summary: json.summary, scenarioYaml: json.scenario_yaml, metrics: json.metrics,
      t: json.t, n: json.run.uav_count, mesh: Float32(json.mesh),
      modes: json.run.modes, obstacles: json.obstacles,
    };
    var u = json.uav, q = Int16(u.pos), n = d.n, samples = d.t.length;
    // Positions back to metres once, so per-frame work is interpolation only.
    d.pos = new Float32Array(q.length);
    for (var i = 0; i < q.length; ++i) { var a = i % 3; d.pos[i] = u.origin[a] + (q[i] + 32767) * u.step[a]; }
    d.psi = Int16(u.psi); d.V = Int16(u.V); d.hdot = Int16(u.hdot);
    d.mode = new Uint8Array(bytes(u.mode));
    d.leader = Float32(json.leader);
    d.obstacles.forEach(function (o) { if (o.path) o.path = Float32(o.path); });
    d.duration = d.t[samples - 1];
    return d;
  }

  // Index k and fraction f with t between samples k and k + 1 (clamped to the run).
  function locate(d, t) {
    var ts = d.t, lo = 0, hi = ts.length - 1;
    if (t <= ts[0] || hi === 0) return { k: 0, f: 0 };
    if (t >= ts[hi]) return { k: hi, f: 0 };
    while (hi - lo > 1) { var mid = (lo + hi) >> 1; if (ts[mid] <= t) lo = mid; else hi = mid; }
    return { k: lo, f: (t - ts[lo]) / (ts[hi] - ts[lo]) };
  }

  function lerp3(arr, base, stride, f, out) {
    for (var a = 0; a < 3; ++a) out[a] = arr[base + a] + (f > 0 ? (arr[base + stride + a] - arr[base + a]) * f : 0);
    return out;
  }

  // State of UAV i at the located time: position, heading, speeds and the pattern in force.
  function uav(d, at, i, out) {
    var b = (at.k * d.n + i) * 3;
    lerp3(d.pos, b, d.n * 3, at.f, out.p);
    var j = at.k * d.n + i, s = Math.PI / 32767, psi = d.psi[j] * s;
    if (at.f > 0) {
      var dpsi = d.psi[j + d.n] * s - psi;
      dpsi -= 2 * Math.PI * Math.round(dpsi / (2 * Math.PI));  // the short way round
      psi += dpsi * at.f;
    }
    out.psi = psi;
    out.V = d.V[j] / 100; out.hdot = d.hdot[j] / 100;
    out.mode = d.mode[at.f > 0.5 && at.k + 1 < d.t.length ? j + d.n : j];
    return out;
  }

  function leader(d, at, out) { return lerp3(d.leader, at.k * 3, 3, at.f, out); }

  function obstacleCenter(o, at, out) {
    if (!o.path) { out[0] = o.center[0]; out[1] = o.center[1]; out[2] = o.center[2]; return out; }
    return lerp3(o.path, at.k * 3, 3, at.f, out);
  }

  // Signed distance from p to obstacle o's surface with its centre at c (negative inside).
  function clearance(o, c, p) {
    var dx = p[0] - c[0], dy = p[1] - c[1], dz = p[2] - c[2];
    if (o.shape === 'sphere') return Math.sqrt(dx * dx + dy * dy + dz * dz) - o.radius;
    if (o.shape === 'mesh') return meshBoxClearance(o, dx, dy, dz);
    if (o.shape === 'cylinder') {
      var r = Math.sqrt(dx * dx + dy * dy) - o.radius;
      var h = Math.max(o.z[0] - p[2], p[2] - o.z[1]);
      return outside(r, h);
    }
    var qx = Math.abs(dx) - o.size[0] / 2, qy = Math.abs(dy) - o.size[1] / 2, qz = Math.abs(dz) - o.size[2] / 2;
    var m = Math.max(qx, 0), n = Math.max(qy, 0), l = Math.max(qz, 0);
    return Math.sqrt(m * m + n * n + l * l) + Math.min(Math.max(qx, qy, qz), 0);
  }
  // A mesh's clearance in the viewer is to its bounding box (a lower bound of the
  // true distance; the run's metrics use the triangles).
  function meshBoxClearance(o, dx, dy, dz) {
    if (!o.lo) {
      o.lo = [Infinity, Infinity, Infinity]; o.hi = [-Infinity, -Infinity, -Infinity];
      for (var i = 0; i < o.vertices.length; ++i) {
        o.lo[i % 3] = Math.min(o.lo[i % 3], o.vertices[i]); o.hi[i % 3] = Math.max(o.hi[i % 3], o.vertices[i]);
      }
    }
    var p = [dx, dy, dz], q = [0, 0, 0];
    for (var k = 0; k < 3; ++k) q[k] = Math.max(o.lo[k] - p[k], p[k] - o.hi[k]);
    var m = Math.max(q[0], 0), n = Math.max(q[1], 0), l = Math.max(q[2], 0);
    return Math.sqrt(m * m + n * n + l * l) + Math.min(Math.max(q[0], q[1], q[2]), 0);
  }
  function outside(a, b) {
    if (a <= 0 && b <= 0) return Math.max(a, b);
    a = Math.max(a, 0); b = Math.max(b, 0);
    return Math.sqrt(a * a + b * b);
  }

  return { load: load, locate: locate, uav: uav, leader: leader, obstacleCenter: obstacleCenter, clearance: clearance };
})();
