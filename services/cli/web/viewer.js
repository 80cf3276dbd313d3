// mato view: draws the replay data of window.MATO_VIEW (format mato.view, written by `mato view`,
// services/cli/view_scene.hpp). All kinematics is done in C++: this file only places the
// robot's shapes at the body placements of each frame and draws terrain, traces, arrows and
// the timeline. URL parameters: t (seconds, shows that time paused), hide (comma list of
// robot, terrain, traces, forces, ellipsoid, plan, flight), layout=side, speed.
(function () {
  'use strict';

  var TRACK_COLOURS = { plan: 0x2f6fdf, flight: 0xe0602a };
  var SIDE_OFFSET_Y = 0.8;  // m between plan and flight in the side-by-side layout
  var LEGS = ['FR', 'FL', 'HR', 'HL'];

  function fail(text) {
    window.matoReportError(text);
    throw new Error(text);
  }

  var data = window.MATO_VIEW;
  if (!data) fail('no replay data: the page\'s .data.js did not load');
  if (data.format !== 'mato.view' || data.version !== 1) fail('replay data is not mato.view version 1');
  if (typeof THREE === 'undefined') fail('three.js did not load (three.min.js beside the page)');

  var params = new URLSearchParams(window.location.search);
  var hidden = {};
  (params.get('hide') || '').split(',').forEach(function (h) { if (h) hidden[h] = true; });

  // ---- scene, camera, renderer --------------------------------------------------------------
  var container = document.getElementById('view');
  var renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  renderer.setClearColor(0xf4f5f7);
  container.appendChild(renderer.domElement);

  var scene = new THREE.Scene();
  scene.add(new THREE.HemisphereLight(0xffffff, 0x8a8a80, 0.75));
  var sun = new THREE.DirectionalLight(0xffffff, 0.6);
  sun.position.set(2, -3, 5);
  scene.add(sun);

  var camera = new THREE.PerspectiveCamera(40, 1, 0.01, 200);
  camera.up.set(0, 0, 1);

  function vec3(a) { return new THREE.Vector3(a[0], a[1], a[2]); }
  function quat(a) { return new THREE.Quaternion(a[0], a[1], a[2], a[3]); }
  function material(colour, opacity) {
    return new THREE.MeshLambertMaterial({
      color: colour, transparent: opacity < 1, opacity: opacity, depthWrite: opacity >= 1, side: THREE.DoubleSide
    });
  }

  // ---- terrain ------------------------------------------------------------------------------
  var terrain = new THREE.Group();
  scene.add(terrain);
  (function buildTerrain(t) {
    var groundMat = material(0xc9c4b8, 1);
    var blockMat = material(0x9e8f7a, 1);
    if (t.ground) {
      var a = t.ground.area;
      var shape = new THREE.Shape();
      shape.moveTo(a[0], a[2]); shape.lineTo(a[1], a[2]); shape.lineTo(a[1], a[3]); shape.lineTo(a[0], a[3]);
      t.ground.gaps.forEach(function (g) {
        var hole = new THREE.Path();
        hole.moveTo(g[0], g[2]); hole.lineTo(g[0], g[3]); hole.lineTo(g[1], g[3]); hole.lineTo(g[1], g[2]);
        shape.holes.push(hole);
      });
      var ground = new THREE.Mesh(new THREE.ShapeGeometry(shape), groundMat);
      ground.position.z = t.ground.height;
      terrain.add(ground);
      var size = Math.max(a[1] - a[0], a[3] - a[2]);
      if (t.ground.gaps.length === 0) {  // over a gap the grid would float in the air
        var grid = new THREE.GridHelper(size, Math.round(size / 0.25), 0x8d8a84, 0xaeaaa2);
        grid.rotation.x = Math.PI / 2;
        grid.position.set((a[0] + a[1]) / 2, (a[2] + a[3]) / 2, t.ground.height + 0.0005);
        terrain.add(grid);
      }
    }
    t.boxes.forEach(function (b) {
      var r = b.area, h = b.top - b.bottom;
      var box = new THREE.Mesh(new THREE.BoxGeometry(r[1] - r[0], r[3] - r[2], h), blockMat);
      box.position.set((r[0] + r[1]) / 2, (r[2] + r[3]) / 2, b.bottom + h / 2);
      terrain.add(box);
    });
    t.inclines.forEach(function (inc) {
      var c = inc.corners, g = new THREE.BufferGeometry();
      var p = [].concat(c[0], c[1], c[2], c[0], c[2], c[3]);
      g.setAttribute('position', new THREE.Float32BufferAttribute(p, 3));
      g.computeVertexNormals();
      terrain.add(new THREE.Mesh(g, blockMat));
    });
  })(data.terrain);
  terrain.visible = !hidden.terrain;

  // ---- robots -------------------------------------------------------------------------------
  // One shape's mesh in its body's frame; cylinders and capsules lie along z (three.js: y).
  function shapeMesh(s, opacity, tint) {
    var colour = new THREE.Color(s.rgba[0], s.rgba[1], s.rgba[2]);
    if (tint !== null) colour.lerp(new THREE.Color(tint), 0.5);
    var m = material(colour, Math.min(opacity, s.rgba[3]));
    var obj;
    if (s.kind === 'box') {
      obj = new THREE.Mesh(new THREE.BoxGeometry(s.size[0], s.size[1], s.size[2]), m);
    } else if (s.kind === 'sphere') {
      obj = new THREE.Mesh(new THREE.SphereGeometry(s.size[0], 16, 12), m);
    } else if (s.kind === 'cylinder') {
      obj = new THREE.Mesh(new THREE.CylinderGeometry(s.size[0], s.size[0], s.size[2], 20).rotateX(Math.PI / 2), m);
    } else if (s.kind === 'capsule') {
      obj = new THREE.Group();
      obj.add(new THREE.Mesh(new THREE.CylinderGeometry(s.size[0], s.size[0], s.size[2], 12).rotateX(Math.PI / 2), m));
      [-0.5, 0.5].forEach(function (end) {
        var cap = new THREE.Mesh(new THREE.SphereGeometry(s.size[0], 12, 8), m);
        cap.position.z = end * s.size[2];
        obj.add(cap);
      });
    } else {
      fail('unknown shape kind ' + s.kind + ' of link ' + s.link);
    }
    obj.position.copy(vec3(s.position));
    obj.quaternion.copy(quat(s.quaternion));
    return obj;
  }

  function buildRobot(opacity, tint) {
    var bodies = data.bodies.map(function () { return new THREE.Group(); });
    var root = new THREE.Group();
    bodies.forEach(function (b) { root.add(b); });
    data.shapes.forEach(function (s) { bodies[s.body].add(shapeMesh(s, opacity, tint)); });
    return { root: root, bodies: bodies };
  }

  function line(points, colour, opacity) {
    var g = new THREE.BufferGeometry().setFromPoints(points);
    return new THREE.Line(g, new THREE.LineBasicMaterial({ color: colour, transparent: opacity < 1, opacity: opacity }));
  }

  var tracks = data.tracks.map(function (t) {
    var colour = TRACK_COLOURS[t.name] || 0x555555;
    // Over its flight the plan is a ghost in its track colour, the flight the URDF's colours.
    var ghost = t.name === 'plan' && data.tracks.length > 1;
    var root = new THREE.Group();
    scene.add(root);
    var robot = buildRobot(ghost ? 0.45 : 1, ghost ? colour : null);
    root.add(robot.root);
    var traces = new THREE.Group();
    traces.add(line(t.com.map(vec3), colour, 1));
    for (var leg = 0; leg < 4; ++leg) {
      traces.add(line(t.feet.map(function (f) { return vec3(f[leg]); }), colour, 0.45));
    }
    root.add(traces);
    var arrows = LEGS.map(function () {
      var a = new THREE.ArrowHelper(new THREE.Vector3(0, 0, 1), new THREE.Vector3(), 0.1, colour, 0.03, 0.02);
      root.add(a);
      return a;
    });
    var comMarker = new THREE.Mesh(new THREE.SphereGeometry(0.012, 12, 8), material(colour, 1));
    root.add(comMarker);
    var ellipsoid = null;
    if (t.ellipsoid) {
      ellipsoid = new THREE.Mesh(new THREE.SphereGeometry(1, 32, 20), material(0x3aa35b, 0.22));
      root.add(ellipsoid);
    }
    return { data: t, root: root, robot: robot, traces: traces, arrows: arrows, comMarker: comMarker,
             ellipsoid: ellipsoid, frame: -1 };
  });

  function frameAt(times, t) {  // last frame at or before t, clamped to the track
    var lo = 0, hi = times.length - 1;
    if (t <= times[0]) return 0;
    if (t >= times[hi]) return hi;
    while (hi - lo > 1) {
      var mid = (lo + hi) >> 1;
      if (times[mid] <= t) lo = mid; else hi = mid;
    }
    return lo;
  }

  var options = {
    robot: !hidden.robot, traces: !hidden.traces, forces: !hidden.forces, ellipsoid: !hidden.ellipsoid,
    plan: !hidden.plan, flight: !hidden.flight, side: params.get('layout') === 'side'
  };

  function showFrame(track, k) {
    var t = track.data, n = data.bodies.length, b = t.bodies[k];
    for (var i = 0; i < n; ++i) {
      var body = track.robot.bodies[i];
      body.position.set(b[7 * i], b[7 * i + 1], b[7 * i + 2]);
      body.quaternion.set(b[7 * i + 3], b[7 * i + 4], b[7 * i + 5], b[7 * i + 6]);
    }
    track.comMarker.position.copy(vec3(t.com[k]));
    for (var leg = 0; leg < 4; ++leg) {
      var f = vec3(t.forces[k][leg]), length = f.length() * data.force_scale;
      var arrow = track.arrows[leg];
      arrow.visible = options.forces && f.length() > 0.5;
      if (!arrow.visible) continue;
      arrow.position.copy(vec3(t.feet[k][leg]));
      arrow.setDirection(f.normalize());
      arrow.setLength(length, Math.min(0.03, 0.4 * length), Math.min(0.02, 0.3 * length));
    }
    if (track.ellipsoid) {
      var e = t.ellipsoid[k];
      track.ellipsoid.position.copy(vec3(e.centre));
      track.ellipsoid.quaternion.copy(quat(e.quaternion));
      track.ellipsoid.scale.copy(vec3(e.semi_axes));
      track.ellipsoid.visible = options.ellipsoid;
    }
    track.frame = k;
  }

  function applyOptions() {
    tracks.forEach(function (track) {
      track.root.visible = options[track.data.name] !== false;
      track.robot.root.visible = options.robot;
      track.comMarker.visible = options.robot;
      track.traces.visible = options.traces;
      track.root.position.y = options.side && track.data.name === 'flight' ? SIDE_OFFSET_Y : 0;
    });
  }

  // ---- camera target: the plan's CoM path ---------------------------------------------------
  (function placeCamera() {
    var box = new THREE.Box3();
    tracks.forEach(function (tr) { tr.data.com.forEach(function (c) { box.expandByPoint(vec3(c)); }); });
    var centre = box.getCenter(new THREE.Vector3()), span = box.getSize(new THREE.Vector3()).length();
    var d = Math.max(1.25, 1.4 * span);  // the robot (0.4 m) about a third of the view's width
    camera.position.set(centre.x + 0.6 * d, centre.y - 0.85 * d, centre.z + 0.35 * d);
    camera.lookAt(centre);
    if (THREE.OrbitControls) {
      var controls = new THREE.OrbitControls(camera, renderer.domElement);
      controls.target.copy(centre);
      controls.update();
      controls.addEventListener('change', requestRender);
    }
  })();

  // ---- panel: play, speed, slider, toggles, timeline ----------------------------------------
  var t0 = data.time[0], t1 = data.time[1];
  var state = { t: t0, playing: true, speed: 1, last: null };
  if (params.has('t')) {
    state.t = Math.min(t1, Math.max(t0, parseFloat(params.get('t'))));
    if (isNaN(state.t)) fail('URL parameter t=' + params.get('t') + ' is not a number');
    state.playing = false;
  }
  if (params.has('speed')) state.speed = parseFloat(params.get('speed')) || 1;

  var panel = document.getElementById('panel');
  function el(tag, attrs, parent) {
    var e = document.createElement(tag);
    Object.keys(attrs || {}).forEach(function (k) { e.setAttribute(k, attrs[k]); });
    (parent || panel).appendChild(e);
    return e;
  }
  var bar = el('div', { id: 'bar' });
  var play = el('button', { id: 'play' }, bar);
  var speed = el('select', { id: 'speed' }, bar);
  [0.1, 0.25, 0.5, 1, 2].forEach(function (s) {
    var o = el('option', { value: s }, speed);
    o.textContent = s + 'x';
  });
  speed.value = String(state.speed);
  var slider = el('input', { id: 'slider', type: 'range', min: t0, max: t1, step: 0.001 }, bar);
  var clock = el('span', { id: 'clock' }, bar);
  var toggles = el('div', { id: 'toggles' });
  function toggle(key, label) {
    var l = el('label', {}, toggles), box = el('input', { type: 'checkbox' }, l);
    box.checked = options[key];
    l.appendChild(document.createTextNode(' ' + label));
    box.addEventListener('change', function () { options[key] = box.checked; applyOptions(); redrawFrames(); });
  }
  tracks.forEach(function (tr) { toggle(tr.data.name, tr.data.name); });
  toggle('robot', 'robot'); toggle('traces', 'CoM and foot traces'); toggle('forces', 'contact forces');
  tracks.forEach(function (tr) {
    if (!tr.ellipsoid) return;
    toggle('ellipsoid', tr.data.ellipsoid_source === 'cen' ? 'CEN ellipsoid' : 'equimomental ellipsoid of I_crb(q)');
  });
  if (tracks.length > 1) toggle('side', 'side by side');
  var timeline = el('canvas', { id: 'timeline' });
  var legend = el('div', { id: 'legend' });
  legend.textContent = 'stance per leg (' + LEGS.join(', ') + ') of ' +
    tracks.map(function (tr) { return tr.data.name; }).join(' and ') + '; shaded: no foot on the ground';

  function drawTimeline() {
    var w = timeline.clientWidth, rows = 4 * tracks.length, h = 10 * rows + 6;
    timeline.width = w; timeline.height = h;
    var g = timeline.getContext('2d');
    var x = function (t) { return (t - t0) / (t1 - t0 || 1) * w; };
    g.clearRect(0, 0, w, h);
    tracks.forEach(function (tr, ti) {
      var d = tr.data, colour = '#' + (TRACK_COLOURS[d.name] || 0x555555).toString(16).padStart(6, '0');
      for (var k = 0; k < d.time.length; ++k) {
        var a = x(d.time[k]), b = k + 1 < d.time.length ? x(d.time[k + 1]) : a + 1;
        var c = d.contacts[k];
        if (!c[0] && !c[1] && !c[2] && !c[3]) {
          g.fillStyle = 'rgba(0,0,0,0.12)';
          g.fillRect(a, ti * 40 + 2, b - a + 0.5, 40);
        }
        g.fillStyle = colour;
        for (var leg = 0; leg < 4; ++leg) if (c[leg]) g.fillRect(a, ti * 40 + 10 * leg + 4, b - a + 0.5, 7);
      }
    });
    g.fillStyle = '#000';
    g.fillRect(x(state.t) - 1, 0, 2, h);
  }
  function timeFromTimeline(event) {
    var r = timeline.getBoundingClientRect();
    setTime(t0 + (event.clientX - r.left) / r.width * (t1 - t0));
  }
  timeline.addEventListener('mousedown', function (e) {
    timeFromTimeline(e);
    var move = function (m) { timeFromTimeline(m); };
    window.addEventListener('mousemove', move);
    window.addEventListener('mouseup', function up() {
      window.removeEventListener('mousemove', move);
      window.removeEventListener('mouseup', up);
    });
  });

  function setTime(t) {
    state.t = Math.min(t1, Math.max(t0, t));
    requestRender();
  }
  play.addEventListener('click', function () {
    state.playing = !state.playing;
    if (state.playing && state.t >= t1) state.t = t0;
    state.last = null;
    requestRender();
  });
  speed.addEventListener('change', function () { state.speed = parseFloat(speed.value); });
  slider.addEventListener('input', function () { state.playing = false; setTime(parseFloat(slider.value)); });
  window.addEventListener('keydown', function (e) {
    if (e.key === ' ') { play.click(); e.preventDefault(); }
    else if (e.key === 'ArrowRight') { state.playing = false; setTime(state.t + 0.01); }
    else if (e.key === 'ArrowLeft') { state.playing = false; setTime(state.t - 0.01); }
  });

  // ---- drawing ------------------------------------------------------------------------------
  function redrawFrames() {
    tracks.forEach(function (tr) { tr.frame = -1; });
    requestRender();
  }
  function resize() {
    var w = container.clientWidth, h = container.clientHeight;
    renderer.setSize(w, h);
    camera.aspect = w / Math.max(1, h);
    camera.updateProjectionMatrix();
    requestRender();
  }
  var pending = false;
  function requestRender() {
    if (pending) return;
    pending = true;
    window.requestAnimationFrame(draw);
  }
  function draw(now) {
    pending = false;
    if (state.playing) {
      if (state.last !== null) state.t += (now - state.last) / 1000 * state.speed;
      state.last = now;
      if (state.t >= t1) { state.t = t1; state.playing = false; state.last = null; }
    }
    var status = [];
    tracks.forEach(function (tr) {
      var k = frameAt(tr.data.time, state.t);
      if (k !== tr.frame) showFrame(tr, k);
      status.push(tr.data.name + ' frame ' + (k + 1) + '/' + tr.data.time.length);
    });
    renderer.render(scene, camera);
    slider.value = state.t;
    play.textContent = state.playing ? 'pause' : 'play';
    clock.textContent = 't = ' + state.t.toFixed(3) + ' s';
    drawTimeline();
    var s = document.getElementById('status');
    if (window.matoErrors.length === 0) {
      s.setAttribute('data-state', 'drawn');
      s.setAttribute('data-t', state.t.toFixed(3));
      s.textContent = 'drawn t = ' + state.t.toFixed(3) + ' s: ' + status.join(', ') + '; ' +
        data.shapes.length + ' shapes on ' + data.bodies.length + ' bodies';
    }
    if (state.playing) requestRender();
  }

  applyOptions();
  window.addEventListener('resize', resize);
  resize();
})();
