// PolyFly viewer: obstacles, payload path and the quadrotor, cable and payload boxes
// animated along the trajectory. World frame z up. Data: the JSON in #polyfly-data.
// URL parameters: ?t=SECONDS sets the slider, ?play=1 starts playing; Space plays/pauses.
(function () {
  'use strict';
  var status = { ready: false, t: 0, drawn_pixels: 0, errors: window.__polyflyErrors || [] };

  function writeStatus() {
    var el = document.getElementById('polyfly-status');
    if (el) { el.textContent = JSON.stringify(status); }
    document.title = (status.ready ? 'ready' : 'failed') + ': ' + document.title.replace(/^(ready|failed): /, '');
  }

  function vec(p) { return new THREE.Vector3(p[0], p[1], p[2]); }

  function main() {
    var data = JSON.parse(document.getElementById('polyfly-data').textContent);
    var params = new URLSearchParams(window.location.search);
    var host = document.getElementById('view');
    var width = Math.max(host.clientWidth, 1), height = Math.max(host.clientHeight, 1);

    var renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
    renderer.setPixelRatio(window.devicePixelRatio || 1);
    renderer.setSize(width, height);
    host.appendChild(renderer.domElement);

    var scene = new THREE.Scene();
    scene.background = new THREE.Color(0xf4f4f4);
    scene.add(new THREE.AmbientLight(0xffffff, 0.55));
    var sun = new THREE.DirectionalLight(0xffffff, 1.1);
    sun.position.set(2, -3, 5);
    scene.add(sun);

    // Bounds of everything drawn (camera placement).
    var lo = new THREE.Vector3(Infinity, Infinity, Infinity);
    var hi = new THREE.Vector3(-Infinity, -Infinity, -Infinity);
    function grow(p) { lo.min(vec(p)); hi.max(vec(p)); }

    // Obstacles: faces as triangle fans, and their edges.
    data.obstacles.forEach(function (ob) {
      var tri = [], edges = [];
      ob.faces.forEach(function (face) {
        for (var i = 1; i + 1 < face.length; i++) {
          tri.push.apply(tri, face[0]); tri.push.apply(tri, face[i]); tri.push.apply(tri, face[i + 1]);
        }
        for (var j = 0; j < face.length; j++) {
          edges.push.apply(edges, face[j]); edges.push.apply(edges, face[(j + 1) % face.length]);
          grow(face[j]);
        }
      });
      var g = new THREE.BufferGeometry();
      g.setAttribute('position', new THREE.Float32BufferAttribute(tri, 3));
      g.computeVertexNormals();
      var mesh = new THREE.Mesh(g, new THREE.MeshLambertMaterial({
        color: 0x9a9a9a, transparent: true, opacity: 0.6, side: THREE.DoubleSide, depthWrite: false }));
      mesh.name = ob.name;
      scene.add(mesh);
      var eg = new THREE.BufferGeometry();
      eg.setAttribute('position', new THREE.Float32BufferAttribute(edges, 3));
      scene.add(new THREE.LineSegments(eg, new THREE.LineBasicMaterial({ color: 0x505050 })));
    });

    function polyline(points, color) {
      var flat = [];
      points.forEach(function (p) { flat.push(p[0], p[1], p[2]); grow(p); });
      var g = new THREE.BufferGeometry();
      g.setAttribute('position', new THREE.Float32BufferAttribute(flat, 3));
      return new THREE.Line(g, new THREE.LineBasicMaterial({ color: color }));
    }
    scene.add(polyline(data.path, 0xd62728));
    if (data.guess) { scene.add(polyline(data.guess, 0x9a9ad0)); }
    // The flown path of a simulation (polyfly simulate), beside the plan.
    var flownLegend = document.getElementById('flown-legend');
    if (data.flown) {
      scene.add(polyline(data.flown.payload, 0x9467bd));
      scene.add(polyline(data.flown.quad, 0x17becf));
    } else if (flownLegend) {
      flownLegend.style.display = 'none';
    }
    data.knots.quad_position.forEach(grow);

    // Start and goal markers.
    [[data.path[0], 0x2ca02c], [data.path[data.path.length - 1], 0x000000]].forEach(function (m) {
      var s = new THREE.Mesh(new THREE.SphereGeometry(0.03, 16, 12), new THREE.MeshBasicMaterial({ color: m[1] }));
      s.position.copy(vec(m[0]));
      scene.add(s);
    });

    // The three robot boxes.
    function box(half, color, opacity) {
      var geo = new THREE.BoxGeometry(2 * half[0], 2 * half[1], 2 * half[2]);
      var group = new THREE.Group();
      group.add(new THREE.Mesh(geo, new THREE.MeshLambertMaterial({ color: color, transparent: opacity < 1, opacity: opacity })));
      group.add(new THREE.LineSegments(new THREE.EdgesGeometry(geo), new THREE.LineBasicMaterial({ color: 0x202020 })));
      scene.add(group);
      return group;
    }
    var quad = box(data.robot.quad_half_extents, 0x1f77b4, 0.9);
    var cable = box(data.robot.cable_half_extents, 0x333333, 1.0);
    var payload = box(data.robot.payload_half_extents, 0xff7f0e, 0.95);

    // Floor grid in the x-y plane under the scene.
    var center = lo.clone().add(hi).multiplyScalar(0.5);
    var size = Math.max(hi.x - lo.x, hi.y - lo.y, hi.z - lo.z, 0.5);
    var grid = new THREE.GridHelper(Math.ceil(size * 1.4), Math.ceil(size * 1.4) * 2, 0xbbbbbb, 0xdddddd);
    grid.rotation.x = Math.PI / 2;
    grid.position.set(center.x, center.y, lo.z);
    scene.add(grid);

    var camera = new THREE.PerspectiveCamera(45, width / height, 0.01, 1000);
    camera.up.set(0, 0, 1);
    var dir = new THREE.Vector3(-0.6, -1.2, 0.8).normalize();
    camera.position.copy(center).addScaledVector(dir, 0.8 * size / Math.tan(Math.PI / 8));
    var controls = new THREE.OrbitControls(camera, renderer.domElement);
    controls.target.copy(center);
    controls.update();

    var k = data.knots, n = k.t.length - 1, duration = k.t[n];
    var qa = new THREE.Quaternion(), qb = new THREE.Quaternion();
    function place(obj, positions, quats, i, s) {
      obj.position.copy(vec(positions[i]).lerp(vec(positions[Math.min(i + 1, n)]), s));
      if (quats) {
        qa.fromArray(quats[i]); qb.fromArray(quats[Math.min(i + 1, n)]);
        obj.quaternion.slerpQuaternions(qa, qb, s);
      }
    }

    var slider = document.getElementById('slider'), label = document.getElementById('time');
    slider.max = String(duration);
    slider.step = String(Math.max(duration / 1000, 1e-4));
    var current = 0;
    function render() { renderer.render(scene, camera); }
    function setTime(t) {
      current = Math.min(Math.max(t, 0), duration);
      var i = 0;
      while (i < n - 1 && k.t[i + 1] <= current) { i++; }
      var s = (current - k.t[i]) / Math.max(k.t[i + 1] - k.t[i], 1e-12);
      s = Math.min(Math.max(s, 0), 1);
      place(payload, k.payload_position, null, i, s);
      place(cable, k.cable_center, k.cable_quaternion_xyzw, i, s);
      place(quad, k.quad_position, k.quad_quaternion_xyzw, i, s);
      slider.value = String(current);
      label.textContent = 't = ' + current.toFixed(2) + ' s / ' + duration.toFixed(2) + ' s';
      render();
    }
    controls.addEventListener('change', render);
    slider.addEventListener('input', function () { stop(); setTime(parseFloat(slider.value)); });

    var playing = false, last = null, playButton = document.getElementById('play');
    function frame(now) {
      if (!playing) { return; }
      if (last !== null) {
        var t = current + (now - last) / 1000;
        setTime(t > duration ? 0 : t);
      }
      last = now;
      window.requestAnimationFrame(frame);
    }
    function stop() { playing = false; playButton.textContent = 'Play'; }
    playButton.addEventListener('click', function () {
      if (playing) { stop(); return; }
      playing = true; last = null; playButton.textContent = 'Pause';
      if (current >= duration) { setTime(0); }
      window.requestAnimationFrame(frame);
    });
    // Space toggles play/pause (unless a control has the focus).
    window.addEventListener('keydown', function (e) {
      if (e.code === 'Space' && e.target === document.body) { e.preventDefault(); playButton.click(); }
    });
    window.addEventListener('resize', function () {
      var w = Math.max(host.clientWidth, 1), h = Math.max(host.clientHeight, 1);
      renderer.setSize(w, h);
      camera.aspect = w / h;
      camera.updateProjectionMatrix();
      render();
    });

    var t0 = parseFloat(params.get('t'));
    setTime(isFinite(t0) ? t0 : 0);
    status.t = current;

    // Pixels that differ from the background (proof that the canvas was drawn).
    var gl = renderer.getContext();
    var px = new Uint8Array(4 * gl.drawingBufferWidth * gl.drawingBufferHeight);
    gl.readPixels(0, 0, gl.drawingBufferWidth, gl.drawingBufferHeight, gl.RGBA, gl.UNSIGNED_BYTE, px);
    var drawn = 0;
    for (var p = 0; p < px.length; p += 4) {
      if (Math.abs(px[p] - 0xf4) + Math.abs(px[p + 1] - 0xf4) + Math.abs(px[p + 2] - 0xf4) > 24) { drawn++; }
    }
    status.drawn_pixels = drawn;
    status.ready = true;
    if (params.get('play') === '1') { playButton.click(); }
  }

  try {
    main();
  } catch (e) {
    status.errors.push('exception: ' + (e && e.stack ? e.stack : e));
  }
  writeStatus();
})();
