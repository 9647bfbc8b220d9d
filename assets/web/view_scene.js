// The 3-D scene: ground and grid, obstacles and their safety zones, the UAVs
// (assets/uav.obj, one instanced mesh per behaviour pattern), the virtual
// leader and the trails. World frame of docs/MODEL.md: z (= h) up.
// Colours and lighting are the PNG renderer's (render/.../palette.hpp).
'use strict';

var StarlingScene = (function () {
  var C = {
    sky: 0xC2D9F2, ground: 0xCCD1C2, gridMinor: 0xA8B09E, gridMajor: 0x808778,
    obstacle: 0xBDAD9C, threat: 0xB352B3, leader: 0xFACC1A, zone: 0xE03C3C,
    modes: [0x2666D9, 0xF2800D, 0x1AA64D],  // collective, evasion, following
  };
  var kMinPixels = 16;  // UAVs and the leader are drawn at least this wide, as in the PNG frames

  function Scene(data, canvas) {
    this.data = data;
    this.canvas = canvas;
    this.renderer = new THREE.WebGLRenderer({ canvas: canvas, antialias: true, preserveDrawingBuffer: true });
    this.renderer.setPixelRatio(1);  // pixel checks map world to CSS pixels one to one
    this.scene = new THREE.Scene();
    this.scene.background = new THREE.Color(C.sky);
    // palette.hpp: lit colour = c * (0.40 + 0.60 max(0, n . L)), L towards (-0.40, -0.30, 0.85).
    this.scene.add(new THREE.AmbientLight(0xffffff, 0.40));
    var sun = new THREE.DirectionalLight(0xffffff, 0.60);
    sun.position.set(-0.40, -0.30, 0.85);
    this.scene.add(sun);
    this.bounds = extent(data);
    this.addGround();
    this.addObstacles();
    this.addUavs();
    this.addLeader();
    this.addTrails();
    this.trailSeconds = 3;
    this.tmp = { p: [0, 0, 0] };
  }

  // Horizontal and vertical extent of everything the run shows (UAVs, leader, obstacles).
  function extent(d) {
    var lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
    function add(x, y, z) {
      lo[0] = Math.min(lo[0], x); lo[1] = Math.min(lo[1], y); lo[2] = Math.min(lo[2], z);
      hi[0] = Math.max(hi[0], x); hi[1] = Math.max(hi[1], y); hi[2] = Math.max(hi[2], z);
    }
    for (var i = 0; i < d.pos.length; i += 3) add(d.pos[i], d.pos[i + 1], d.pos[i + 2]);
    for (i = 0; i < d.leader.length; i += 3) add(d.leader[i], d.leader[i + 1], d.leader[i + 2]);
    d.obstacles.forEach(function (o) {
      var r = halfExtents(o);
      var pts = o.path || o.center;
      for (var k = 0; k < pts.length; k += 3) {
        var zc = o.shape === 'cylinder' ? (o.z[0] + o.z[1]) / 2 : pts[k + 2];
        add(pts[k] - r[0], pts[k + 1] - r[1], zc - r[2]);
        add(pts[k] + r[0], pts[k + 1] + r[1], zc + r[2]);
      }
    });
    return { lo: lo, hi: hi };
  }
  function halfExtents(o, grow) {
    grow = grow || 0;
    if (o.shape === 'mesh') {  // the box about the centre that holds the triangles
      var e = [0, 0, 0];
      for (var i = 0; i < o.vertices.length; ++i) e[i % 3] = Math.max(e[i % 3], Math.abs(o.vertices[i]));
      return [e[0] + grow, e[1] + grow, e[2] + grow];
    }
    if (o.shape === 'box') return [o.size[0] / 2 + grow, o.size[1] / 2 + grow, o.size[2] / 2 + grow];
    if (o.shape === 'sphere') return [o.radius + grow, o.radius + grow, o.radius + grow];
    return [o.radius + grow, o.radius + grow, (o.z[1] - o.z[0]) / 2 + grow];
  }

  Scene.prototype.addGround = function () {
    var b = this.bounds, span = Math.max(b.hi[0] - b.lo[0], b.hi[1] - b.lo[1], 50);
    var step = Math.pow(10, Math.floor(Math.log10(span / 5)));  // 5..50 grid cells across the run
    var size = Math.ceil(span * 3 / (10 * step)) * 10 * step;
    var cx = Math.round((b.lo[0] + b.hi[0]) / 2 / step) * step, cy = Math.round((b.lo[1] + b.hi[1]) / 2 / step) * step;
    var plane = new THREE.Mesh(new THREE.PlaneBufferGeometry(size, size),
                               new THREE.MeshBasicMaterial({ color: C.ground }));
    var h0 = this.data.ground || 0;  // the scenario's ground plane, else the reference grid at h = 0
    plane.position.set(cx, cy, h0);
    this.scene.add(plane);
    var grid = new THREE.GridHelper(size, Math.round(size / step), C.gridMinor, C.gridMinor);
    grid.rotation.x = Math.PI / 2;  // GridHelper lies in x-z; the ground is x-y
    grid.position.set(cx, cy, h0 + 0.02);
    this.scene.add(grid);
    var major = new THREE.GridHelper(size, Math.round(size / (10 * step)), C.gridMajor, C.gridMajor);
    major.rotation.x = Math.PI / 2;
    major.position.set(cx, cy, h0 + 0.04);
    this.scene.add(major);
    this.gridStep = step;
  };

  function shapeGeometry(o, grow) {
    if (o.shape === 'mesh') {
      // Its own triangles about the centre; its zone (triangles against the grown
      // body, docs/MODEL.md) is drawn as the mesh itself, not grown.
      var g = new THREE.BufferGeometry();
      g.setAttribute('position', new THREE.BufferAttribute(new Float32Array(o.vertices), 3));
      g.setIndex(o.triangles);
      g = g.toNonIndexed();
      g.computeVertexNormals();  // flat, as the PNG renderer
      return g;
    }
    var h = halfExtents(o, grow);
    if (o.shape === 'sphere') return new THREE.SphereBufferGeometry(h[0], 48, 24);
    if (o.shape === 'box') return new THREE.BoxBufferGeometry(2 * h[0], 2 * h[1], 2 * h[2]);
    var g = new THREE.CylinderBufferGeometry(h[0], h[0], 2 * h[2], 64);
    g.rotateX(Math.PI / 2);  // three's cylinder axis is y; ours is z
    return g;
  }

  Scene.prototype.addObstacles = function () {
    var d = this.data, self = this;
    // The drawn zone is where a UAV *centre* counts as unsafe: the shape grown by
    // safety_margin (its safety zone, docs/MODEL.md) plus the body radius.
    var grow = d.run.safety_margin + d.run.body_radius;
    var zoneMaterial = new THREE.MeshBasicMaterial({ color: C.zone, transparent: true, opacity: 0.16,
                                                     depthWrite: false, side: THREE.DoubleSide });
    this.obstacleMeshes = [];
    this.zoneMeshes = [];
    d.obstacles.forEach(function (o) {
      var m = new THREE.Mesh(shapeGeometry(o, 0),
                             new THREE.MeshLambertMaterial({ color: o.moving ? C.threat : C.obstacle }));
      var z = new THREE.Mesh(shapeGeometry(o, grow), zoneMaterial);
      z.renderOrder = 1;
      self.scene.add(m); self.scene.add(z);
      self.obstacleMeshes.push(m); self.zoneMeshes.push(z);
    });
  };

  Scene.prototype.setZonesVisible = function (on) { this.zoneMeshes.forEach(function (z) { z.visible = on; }); };

  Scene.prototype.addUavs = function () {
    var d = this.data, geom = new THREE.BufferGeometry();
    geom.setAttribute('position', new THREE.BufferAttribute(d.mesh, 3));
    geom.computeVertexNormals();  // non-indexed triangles: the face normals (flat, as the PNG renderer)
    geom.computeBoundingBox();
    this.uavSpan = geom.boundingBox.max.y - geom.boundingBox.min.y;
    var self = this;
    this.uavMeshes = C.modes.map(function (colour) {
      // A geometry of its own: three r111 keeps the vertex bindings (instance matrices
      // included) between draws of one geometry with one shader program.
      var m = new THREE.InstancedMesh(geom.clone(), new THREE.MeshLambertMaterial({ color: colour, side: THREE.DoubleSide }),
                                      d.n);
      m.frustumCulled = false;  // instances spread far beyond the one mesh's bounds
      m.count = 0;
      self.scene.add(m);
      return m;
    });
    this.positions = new Float32Array(d.n * 3);  // current UAV positions, for picking and the panel
    this.states = [];
  };

  Scene.prototype.addLeader = function () {
    this.leader = new THREE.Mesh(new THREE.OctahedronBufferGeometry(0.5),
                                 new THREE.MeshLambertMaterial({ color: C.leader }));
    this.scene.add(this.leader);
    var g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.BufferAttribute(new Float32Array(6), 3));
    this.leaderDrop = new THREE.Line(g, new THREE.LineBasicMaterial({ color: 0x8a7510 }));
    this.leaderDrop.frustumCulled = false;
    this.scene.add(this.leaderDrop);
  };

  Scene.prototype.addTrails = function () {
    var g = new THREE.BufferGeometry();
    this.trailGeometry = g;
    this.trailCapacity = 0;
    this.sky = new THREE.Color(C.sky);
    this.modeColours = C.modes.map(function (x) { return new THREE.Color(x); });
    this.trails = new THREE.LineSegments(g, new THREE.LineBasicMaterial({ vertexColors: THREE.VertexColors }));
    this.trails.frustumCulled = false;
    this.scene.add(this.trails);
  };

  // Metres per CSS pixel at point p for camera cam (orthographic or perspective).
  function metresPerPixel(cam, p, height) {
    if (cam.isOrthographicCamera) return (cam.top - cam.bottom) / cam.zoom / height;
    var dist = cam.position.distanceTo(p);
    return 2 * dist * Math.tan(cam.fov * Math.PI / 360) / height;
  }

  // Places everything where it is at time t, seen by camera cam.
  Scene.prototype.update = function (t, cam) {
    var d = this.data, at = StarlingData.locate(d, t), h = this.canvas.clientHeight || 1;
    var v = new THREE.Vector3(), m4 = new THREE.Matrix4(), e = new THREE.Euler(0, 0, 0, 'ZYX');
    var s = new THREE.Vector3(), q = new THREE.Quaternion(), c = [0, 0, 0];
    var self = this;
    d.obstacles.forEach(function (o, k) {
      StarlingData.obstacleCenter(o, at, c);
      var zc = o.shape === 'cylinder' ? (o.z[0] + o.z[1]) / 2 : c[2];
      self.obstacleMeshes[k].position.set(c[0], c[1], zc);
      self.zoneMeshes[k].position.set(c[0], c[1], zc);
    });
    var counts = [0, 0, 0];
    for (var i = 0; i < d.n; ++i) {
      var st = StarlingData.uav(d, at, i, this.states[i] || (this.states[i] = { p: [0, 0, 0] }));
      v.set(st.p[0], st.p[1], st.p[2]);
      this.positions.set(st.p, 3 * i);
      // Yaw by psi, pitch by the flight-path angle (body x forward, y left, z up).
      e.set(0, -Math.atan2(st.hdot, Math.max(st.V, 1e-6)), st.psi, 'ZYX');
      q.setFromEuler(e);
      var scale = Math.max(1, kMinPixels * metresPerPixel(cam, v, h) / this.uavSpan);
      s.set(scale, scale, scale);
      m4.compose(v, q, s);
      var mesh = this.uavMeshes[st.mode] || this.uavMeshes[0];
      mesh.setMatrixAt(counts[st.mode]++, m4);
    }
    this.uavMeshes.forEach(function (mesh, k) {
      mesh.count = counts[k];
      mesh.visible = counts[k] > 0;
      mesh.instanceMatrix.needsUpdate = true;
    });

    StarlingData.leader(d, at, c);
    this.leader.position.set(c[0], c[1], c[2]);
    var ls = Math.max(1, 14 * metresPerPixel(cam, this.leader.position, h));
    this.leader.scale.set(ls, ls, ls);
    var drop = this.leaderDrop.geometry.attributes.position;
    drop.setXYZ(0, c[0], c[1], c[2]); drop.setXYZ(1, c[0], c[1], 0);
    drop.needsUpdate = true;
    this.updateTrails(at, t);
    this.at = at;
  };

  // Line segments through the kept samples of the last trailSeconds, fading into the sky.
  Scene.prototype.updateTrails = function (at, t) {
    var d = this.data, first = at.k;
    while (first > 0 && d.t[first - 1] >= t - this.trailSeconds) --first;
    var points = at.k - first + 1;  // samples, then the current position
    var segments = this.trailSeconds > 0 ? d.n * points : 0;
    if (segments === 0) { this.trails.visible = false; return; }
    this.trails.visible = true;
    if (segments * 2 > this.trailCapacity) {
      this.trailCapacity = Math.max(segments * 2, 2 * this.trailCapacity);
      this.trailGeometry.setAttribute('position', new THREE.BufferAttribute(new Float32Array(this.trailCapacity * 3), 3));
      this.trailGeometry.setAttribute('color', new THREE.BufferAttribute(new Float32Array(this.trailCapacity * 3), 3));
    }
    var pos = this.trailGeometry.attributes.position, col = this.trailGeometry.attributes.color;
    var n = 0, P = pos.array, K = col.array, X = d.pos, span = this.trailSeconds;
    for (var i = 0; i < d.n; ++i) {
      var c = this.modeColours[this.states[i].mode] || this.modeColours[0], cur = this.states[i].p;
      // Segments k -> k + 1 over the kept samples, the last one ending at the current position.
      for (var k = first; k <= at.k; ++k) {
        var o = (k * d.n + i) * 3, last = k === at.k, q = (k + 1) * d.n * 3 + i * 3;
        P[6 * n] = X[o]; P[6 * n + 1] = X[o + 1]; P[6 * n + 2] = X[o + 2];
        if (last) { P[6 * n + 3] = cur[0]; P[6 * n + 4] = cur[1]; P[6 * n + 5] = cur[2]; }
        else { P[6 * n + 3] = X[q]; P[6 * n + 4] = X[q + 1]; P[6 * n + 5] = X[q + 2]; }
        shade(K, 6 * n, c, this.sky, 1 - (t - d.t[k]) / span);  // 1 = newest, 0 = oldest
        shade(K, 6 * n + 3, c, this.sky, last ? 1 : 1 - (t - d.t[k + 1]) / span);
        ++n;
      }
    }
    this.trailGeometry.setDrawRange(0, 2 * n);
    pos.needsUpdate = true; col.needsUpdate = true;
  };
  function shade(K, o, c, sky, w) {
    w = Math.max(0, Math.min(1, w));
    K[o] = sky.r + (c.r - sky.r) * w; K[o + 1] = sky.g + (c.g - sky.g) * w; K[o + 2] = sky.b + (c.b - sky.b) * w;
  }

  Scene.prototype.render = function (cam) { this.renderer.render(this.scene, cam); };

  return { Scene: Scene, colours: C };
})();
