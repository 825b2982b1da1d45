// armtraj viewer: the arm moving through its cell at the planned speed, with linked plots. Self-contained: three.js,
// its orbit controls and Chart.js are embedded in this page; the data is the JSON of the #scene-data element (SI: m,
// rad, s, N m). Every string of the data is shown through textContent or option text, never parsed as markup.
(function () {
  'use strict';
  const started = performance.now();
  const data = JSON.parse(document.getElementById('scene-data').textContent);
  const $ = (id) => document.getElementById(id);
  const PALETTE = ['#1f77b4', '#d62728', '#2ca02c', '#ff7f0e', '#9467bd', '#8c564b', '#e377c2', '#17becf'];
  const RESULT_COLORS = [0x607d8b, 0x1565c0, 0xc62828, 0x2e7d32, 0xef6c00, 0x6a1b9a, 0x00838f, 0x4e342e];

  // ---- the trajectory, exactly as the library evaluates it (trajectory/trajectory.hpp) ----
  // A joint's segments [duration, c0 … c5]; its segment ends are summed in the same order as the library's, the
  // segment at t is the first whose end is ≥ t (at a boundary the earlier one), after the last the joint holds.
  function makeTrack(segs) {
    const ends = [];
    let end = 0;
    for (const s of segs) ends.push((end += s[0]));
    return { segs: segs, ends: ends, duration: end };
  }
  function locate(tr, t) {
    if (t <= 0) return [0, 0];
    let lo = 0, hi = tr.ends.length;
    while (lo < hi) {
      const mid = (lo + hi) >> 1;
      if (tr.ends[mid] < t) lo = mid + 1; else hi = mid;
    }
    if (lo === tr.ends.length) return [-1, 0];
    return [lo, t - (lo ? tr.ends[lo - 1] : 0)];
  }
  function poly(c, t, order) {  // c = [duration, c0 … c5]
    if (order === 0) return ((((c[6] * t + c[5]) * t + c[4]) * t + c[3]) * t + c[2]) * t + c[1];
    if (order === 1) return (((5 * c[6] * t + 4 * c[5]) * t + 3 * c[4]) * t + 2 * c[3]) * t + c[2];
    if (order === 2) return ((20 * c[6] * t + 12 * c[5]) * t + 6 * c[4]) * t + 2 * c[3];
    return (60 * c[6] * t + 24 * c[5]) * t + 6 * c[4];
  }
  function evalTrack(tr, t, order) {
    if (!tr.segs.length) return 0;
    const [i, tau] = locate(tr, t);
    if (i < 0) {
      const last = tr.segs[tr.segs.length - 1];
      return order === 0 ? poly(last, last[0], 0) : 0;
    }
    return poly(tr.segs[i], tau, order);
  }

  // ---- forward kinematics (robot/kinematics.hpp): frame_i = frame_{i-1} · placement_i · motion(q_i) ----
  // 4×4 matrices as 16 numbers, row by row.
  function mul(a, b) {
    const m = new Array(16);
    for (let r = 0; r < 4; ++r)
      for (let c = 0; c < 4; ++c)
        m[4 * r + c] = a[4 * r] * b[c] + a[4 * r + 1] * b[4 + c] + a[4 * r + 2] * b[8 + c] + a[4 * r + 3] * b[12 + c];
    return m;
  }
  function motion(joint, q) {
    const u = joint.axis;
    if (joint.type === 'prismatic') return [1, 0, 0, u[0] * q, 0, 1, 0, u[1] * q, 0, 0, 1, u[2] * q, 0, 0, 0, 1];
    const c = Math.cos(q), s = Math.sin(q), k = 1 - c;
    const [x, y, z] = u;
    return [c + k * x * x, k * x * y - s * z, k * x * z + s * y, 0,
            k * x * y + s * z, c + k * y * y, k * y * z - s * x, 0,
            k * x * z - s * y, k * y * z + s * x, c + k * z * z, 0, 0, 0, 0, 1];
  }
  const IDENTITY = [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1];
  function frames(q) {  // base, after each joint, end effector
    const out = [IDENTITY];
    let f = IDENTITY;
    data.robot.joints.forEach((j, i) => { f = mul(mul(f, j.placement), motion(j, q[i])); out.push(f); });
    out.push(mul(f, data.robot.tool));
    return out;
  }

  // ---- results ----
  const results = data.results.map((r, i) => {
    const tracks = r.segments.map(makeTrack);
    const duration = Math.max(0, ...tracks.map((t) => t.duration));
    const n = data.waypoints.length;
    const instants = [];  // when the result passes each waypoint [s]
    for (let k = 0; k < n; ++k)
      instants.push(r.passes ? r.passes[k] : Math.max(...r.arrivals.map((a) => a[Math.min(k, a.length - 1)])));
    return { data: r, tracks: tracks, duration: duration, instants: instants, color: RESULT_COLORS[i % 8] };
  });
  const q = (res, t) => res.tracks.map((tr) => evalTrack(tr, t, 0));

  // ---- the scene ----
  const box = $('canvas-box');
  const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  box.appendChild(renderer.domElement);
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0xfafafa);
  scene.add(new THREE.HemisphereLight(0xffffff, 0x888888, 0.9));
  const sun = new THREE.DirectionalLight(0xffffff, 0.6);
  sun.position.set(2, -3, 4);
  scene.add(sun);
  const camera = new THREE.PerspectiveCamera(45, 1, 0.005, 200);
  camera.up.set(0, 0, 1);

  let reach = 0.3;  // scene size from the waypoints' TCPs and the chain's offsets [m]
  for (const w of data.waypoints) if (w.tcp) reach = Math.max(reach, Math.hypot(w.tcp[0], w.tcp[1], w.tcp[2]));
  for (const j of data.robot.joints) reach = Math.max(reach, Math.hypot(j.placement[3], j.placement[7], j.placement[11]));
  const gridSize = Math.max(1, 2 * Math.ceil(1.5 * reach));
  const grid = new THREE.GridHelper(gridSize, Math.round(gridSize / 0.1), 0x90a4ae, 0xdde3e6);
  grid.rotation.x = Math.PI / 2;  // the floor is the base frame's xy plane (z up)
  scene.add(grid);
  scene.add(new THREE.AxesHelper(0.1));
  const controls = new THREE.OrbitControls(camera, renderer.domElement);

  const rowMajor = (m) => new THREE.Matrix4().set(...m);
  function geometryOf(shape) {
    switch (shape.type) {
      case 'box': return new THREE.BoxBufferGeometry(shape.size[0], shape.size[1], shape.size[2]);
      case 'sphere': return new THREE.SphereBufferGeometry(shape.radius, 24, 16);
      case 'cylinder': return new THREE.CylinderBufferGeometry(shape.radius, shape.radius, shape.length, 24)
        .rotateX(Math.PI / 2);  // three.js's cylinders run along y, ours along z
      case 'half_space': return new THREE.PlaneBufferGeometry(gridSize, gridSize);
      case 'mesh': {
        const g = new THREE.BufferGeometry();
        g.setAttribute('position', new THREE.BufferAttribute(new Float32Array(shape.vertices), 3));
        const big = shape.vertices.length / 3 > 65535;
        g.setIndex(new THREE.BufferAttribute(big ? new Uint32Array(shape.triangles) : new Uint16Array(shape.triangles), 1));
        g.computeVertexNormals();
        return g;
      }
    }
    return null;
  }
  function solid(shape, material) {  // a capsule is a cylinder with two spheres
    if (shape.type !== 'capsule') return new THREE.Mesh(geometryOf(shape), material);
    const g = new THREE.Group();
    g.add(new THREE.Mesh(geometryOf({ type: 'cylinder', radius: shape.radius, length: shape.length }), material));
    for (const z of [-shape.length / 2, shape.length / 2]) {
      const s = new THREE.Mesh(new THREE.SphereBufferGeometry(shape.radius, 24, 16), material);
      s.position.z = z;
      g.add(s);
    }
    return g;
  }
  function placed(object, pose) {
    object.matrixAutoUpdate = false;
    object.matrix.copy(rowMajor(pose));
    return object;
  }
  const material = (color, opacity) => new THREE.MeshLambertMaterial({
    color: color, transparent: opacity < 1, opacity: opacity, depthWrite: opacity >= 1, side: THREE.DoubleSide });

  /// An arm: one group per frame (placed each frame), its bodies, the tool's solids and the held part on the last.
  function makeArm(color, opacity) {
    const groups = [];
    const root = new THREE.Group();
    for (let f = 0; f < data.robot.joints.length + 2; ++f) {
      const g = new THREE.Group();
      g.matrixAutoUpdate = false;
      groups.push(g);
      root.add(g);
    }
    const mat = material(color, opacity);
    for (const b of data.robot.bodies) groups[b.frame].add(placed(solid(b.shape, mat), b.pose));
    const ee = groups[groups.length - 1];
    let part = null;
    if (data.cell) {
      const toolMat = material(0x455a64, opacity);
      for (const b of data.cell.tool) ee.add(placed(solid(b.shape, toolMat), b.pose));
      if (data.cell.part) {
        part = placed(solid(data.cell.part.body.shape, material(0xff8f00, opacity)), data.cell.part.body.pose);
        ee.add(part);
      }
    }
    scene.add(root);
    return {
      root: root, part: part,
      pose(qv) { frames(qv).forEach((m, i) => groups[i].matrix.copy(rowMajor(m))); root.updateMatrixWorld(true); },
      tcp() { const e = ee.matrixWorld.elements; return [e[12], e[13], e[14]]; },
    };
  }

  const cellObjects = [];
  if (data.cell) {
    for (const o of data.cell.objects) {
      const translucent = o.shape.type === 'half_space';
      const object = placed(solid(o.shape, material(translucent ? 0xb0bec5 : 0x8d9ba3, translucent ? 0.35 : 0.75)), o.pose);
      cellObjects.push(object);
      scene.add(object);
    }
  }

  // Ghost poses and markers at the waypoints, their names as labels.
  const labels = [];
  data.waypoints.forEach((w) => {
    const ghost = makeArm(0x90a4ae, 0.14);
    ghost.pose(w.q);
    ghost.root.traverse((o) => { o.isGhost = o.isMesh; });
    if (ghost.part) ghost.part.visible = false;
    const p = w.tcp || ghost.tcp();
    const marker = new THREE.Mesh(new THREE.SphereBufferGeometry(0.012, 16, 12),
      new THREE.MeshBasicMaterial({ color: w.given ? 0x000000 : 0x78909c }));
    marker.position.set(p[0], p[1], p[2]);
    scene.add(marker);
    const span = document.createElement('span');
    span.textContent = w.name;
    $('labels').appendChild(span);
    labels.push({ el: span, at: new THREE.Vector3(p[0], p[1], p[2]) });
  });

  // The TCP path of every result: 600 points and the waypoint instants.
  results.forEach((res) => {
    const ts = [];
    for (let k = 0; k <= 600; ++k) ts.push(res.duration * k / 600);
    ts.push(...res.instants);
    ts.sort((a, b) => a - b);
    const points = ts.map((t) => {
      const e = frames(q(res, t))[data.robot.joints.length + 1];
      return new THREE.Vector3(e[3], e[7], e[11]);
    });
    scene.add(new THREE.Line(new THREE.BufferGeometry().setFromPoints(points),
      new THREE.LineBasicMaterial({ color: res.color })));
  });

  const armA = makeArm(0xff7043, 1), armB = makeArm(0x42a5f5, 1);

  // The camera looks at the ghost poses at the waypoints from the front right, far enough to see them whole.
  const seen = new THREE.Box3();
  scene.traverse((o) => { if (o.isGhost) seen.expandByObject(o); });
  if (seen.isEmpty()) seen.setFromCenterAndSize(new THREE.Vector3(0, 0, 0.3 * reach), new THREE.Vector3(reach, reach, reach));
  const centre = seen.getCenter(new THREE.Vector3()), extent = seen.getSize(new THREE.Vector3()).length();
  camera.position.copy(centre).add(new THREE.Vector3(0.55, -0.7, 0.45).multiplyScalar(1.25 * extent));
  controls.target.copy(centre);
  controls.update();

  // ---- state and controls ----
  const state = { t: 0, playing: false, speed: 1, loop: true, a: 0, b: -1, last: null, cursor: [] };
  results.forEach((res, i) => {
    const label = `${res.data.name} (${res.data.method}) — ${res.data.cycle_s.toFixed(4)} s`;
    $('result').add(new Option(label, String(i)));
    $('compare').add(new Option(label, String(i)));
  });
  const shown = () => [results[state.a]].concat(state.b >= 0 ? [results[state.b]] : []);
  const span = () => Math.max(...shown().map((r) => r.duration), 1e-9);

  function segmentText(res, t) {
    const w = data.waypoints, at = res.instants;
    if (t >= at[at.length - 1]) return `at ${w[w.length - 1].name}`;
    let k = 0;
    while (k + 2 < at.length && t >= at[k + 1]) ++k;
    return `${w[k].name} → ${w[k + 1].name} (segment ${k + 1})`;
  }
  function showState() {
    const res = results[state.a], tbody = $('state').tBodies[0];
    const rows = [['time', `${state.t.toFixed(3)} s of ${res.duration.toFixed(4)} s`], ['segment', segmentText(res, state.t)]];
    const qv = q(res, state.t);
    data.robot.joints.forEach((j, i) => rows.push([j.name, `${qv[i].toFixed(4)} ${j.unit}`]));
    const p = armA.tcp();
    rows.push(['TCP', `${p.map((x) => x.toFixed(4)).join(', ')} m`]);
    while (tbody.rows.length < rows.length) { const r = tbody.insertRow(); r.insertCell(); r.insertCell(); }
    while (tbody.rows.length > rows.length) tbody.deleteRow(-1);
    rows.forEach((r, i) => { tbody.rows[i].cells[0].textContent = r[0]; tbody.rows[i].cells[1].textContent = r[1]; });
    $('time').value = String(Math.round(10000 * state.t / span()));
  }

  function poseArms() {
    const list = [[armA, state.a], [armB, state.b]];
    for (const [arm, i] of list) {
      arm.root.visible = i >= 0;
      if (i < 0) continue;
      const res = results[i];
      arm.pose(q(res, state.t));
      if (arm.part) {  // held from the pass of the pick to the pass of the place
        const from = res.instants[data.cell.part.from], to = res.instants[data.cell.part.to];
        arm.part.visible = state.t >= from && state.t <= to;
      }
    }
  }

  function render() {
    const w = box.clientWidth, h = box.clientHeight;
    renderer.setSize(w, h, false);
    const two = state.b >= 0;
    const halves = two ? [[0, armA, armB], [w / 2, armB, armA]] : [[0, armA, null]];
    renderer.setScissorTest(two);
    for (const [x, on, off] of halves) {
      const width = two ? w / 2 : w;
      camera.aspect = width / Math.max(h, 1);
      camera.updateProjectionMatrix();
      on.root.visible = true;
      if (off) off.root.visible = false;
      renderer.setViewport(x, 0, width, h);
      renderer.setScissor(x, 0, width, h);
      renderer.render(scene, camera);
    }
    if (two) armB.root.visible = true;
    renderer.setScissorTest(false);
    camera.aspect = (two ? w / 2 : w) / Math.max(h, 1);
    const caps = $('captions');
    caps.textContent = '';
    shown().forEach((res, i) => {
      const s = document.createElement('span');
      s.textContent = `${res.data.name} · ${res.data.cycle_s.toFixed(4)} s`;
      s.style.left = two && i === 1 ? `${w / 2 + 8}px` : '8px';
      caps.appendChild(s);
    });
    for (const l of labels) {  // waypoint names over their markers (left half when two)
      const v = l.at.clone().project(camera);
      const visible = v.z < 1 && Math.abs(v.x) <= 1 && Math.abs(v.y) <= 1;
      l.el.style.display = visible ? '' : 'none';
      l.el.style.left = `${(v.x + 1) / 2 * (two ? w / 2 : w)}px`;
      l.el.style.top = `${(1 - v.y) / 2 * h}px`;
    }
  }

  // ---- plots: q, q̇, q̈, jerk (and torque) of the shown result; limits dashed, waypoints dotted, a cursor ----
  const QUANTITIES = [
    { title: 'position', order: 0, unit: (j) => j.units[0], limit: null },
    { title: 'velocity', order: 1, unit: (j) => j.units[1], limit: (l) => l.velocity },
    { title: 'acceleration', order: 2, unit: (j) => j.units[2], limit: (l) => l.acceleration },
    { title: 'jerk', order: 3, unit: (j) => j.units[3], limit: (l) => l.jerk },
  ];
  if (results.some((r) => r.data.torque)) QUANTITIES.push({ title: 'torque', order: -1, unit: () => 'N m or N', limit: null });
  const plots = QUANTITIES.map((quantity) => {
    const holder = document.createElement('div');
    const canvas = document.createElement('canvas'), overlay = document.createElement('canvas');
    overlay.style.cssText = 'position:absolute;left:0;top:0;pointer-events:none';
    holder.appendChild(canvas);
    holder.appendChild(overlay);
    $('plots').appendChild(holder);
    const chart = new Chart(canvas.getContext('2d'), {
      type: 'line', data: { datasets: [] },
      options: {
        animation: false, parsing: false, maintainAspectRatio: false, events: [],
        elements: { point: { radius: 0 }, line: { borderWidth: 1.5 } },
        scales: { x: { type: 'linear', title: { display: true, text: 'time [s]' } }, y: { title: { display: true } } },
        plugins: { legend: { labels: { boxWidth: 12, filter: (item) => !item.text.startsWith('_') } },
                   title: { display: true, text: quantity.title }, tooltip: { enabled: false } },
      },
    });
    canvas.addEventListener('click', (e) => {  // a click inside the plotting area jumps the scene to that instant
      const rect = canvas.getBoundingClientRect(), x = e.clientX - rect.left, y = e.clientY - rect.top;
      const area = chart.chartArea;
      if (area && x >= area.left && x <= area.right && y >= area.top && y <= area.bottom)
        setTime(chart.scales.x.getValueForPixel(x));
    });
    return { quantity: quantity, chart: chart, overlay: overlay, worst: null };
  });

  function plotSeries(res, quantity) {  // per joint the points {x, y}
    const n = data.robot.joints.length, series = [];
    if (quantity.order < 0) {
      const tq = res.data.torque;
      for (let j = 0; j < n; ++j) series.push(tq ? tq.t.map((t, k) => ({ x: t, y: tq.tau[k][j] })) : []);
      return series;
    }
    const ts = [];
    for (let k = 0; k <= 1200; ++k) ts.push(res.duration * k / 1200);
    for (const tr of res.tracks) { let e = 0; for (const s of tr.segs) { e += s[0]; ts.push(e); } }
    ts.sort((a, b) => a - b);
    for (let j = 0; j < n; ++j) series.push(ts.map((t) => ({ x: t, y: evalTrack(res.tracks[j], t, quantity.order) })));
    return series;
  }
  /// Joint j's limit of a plotted quantity (torque: the result's), null when it has none (position: see its range).
  function limitOf(quantity, res, j) {
    if (quantity.order < 0) return res.data.torque ? res.data.torque.limits[j] : null;
    return quantity.limit ? quantity.limit(data.limits[j]) : null;
  }
  /// The point nearest its limit over the plotted points: |x| / limit, or for position the nearness to a range end.
  function worstPoint(series, quantity, res) {
    let best = null;
    series.forEach((pts, j) => {
      const lim = data.limits[j], L = limitOf(quantity, res, j);
      for (const p of pts) {
        let ratio;
        if (quantity.order === 0) {
          const [lo, hi] = lim.range;
          if (lo === null || hi === null) continue;
          ratio = 1 - 2 * Math.min(p.y - lo, hi - p.y) / (hi - lo);  // 1 at a range end, 0 mid-range
        } else {
          if (!L) continue;
          ratio = Math.abs(p.y) / L;
        }
        if (!best || ratio > best.ratio) best = { ratio: ratio, x: p.x, y: p.y, joint: j };
      }
    });
    return best;
  }
  function updatePlots() {
    const res = results[state.a];
    for (const plot of plots) {
      const { quantity, chart } = plot;
      const series = plotSeries(res, quantity);
      const datasets = series.map((pts, j) => ({
        label: data.robot.joints[j].name, data: pts, borderColor: PALETTE[j % 8], backgroundColor: PALETTE[j % 8] }));
      data.limits.forEach((l, j) => {
        const L = limitOf(quantity, res, j);
        const lines = quantity.order === 0 ? l.range : (L ? [L, -L] : []);
        for (const y of lines) {
          if (y === null) continue;
          datasets.push({ label: `_limit ${j}`, data: [{ x: 0, y: y }, { x: res.duration, y: y }],
            borderColor: PALETTE[j % 8], borderDash: [6, 4], borderWidth: 1 });
        }
      });
      plot.worst = worstPoint(series, quantity, res);
      if (plot.worst)
        datasets.push({ label: `_worst`, data: [{ x: plot.worst.x, y: plot.worst.y }], showLine: false,
          pointRadius: 6, pointBorderWidth: 2, borderColor: '#000', backgroundColor: 'rgba(255,235,59,.9)' });
      chart.data.datasets = datasets;
      const unit = data.limits.length ? quantity.unit(data.limits[0]) : '';
      chart.options.scales.y.title.text = `${quantity.title} [${unit}]`;
      chart.options.scales.x.min = 0;
      chart.options.scales.x.max = res.duration;
      chart.options.plugins.title.text = plot.worst
        ? `${quantity.title} — nearest its limit: ${data.robot.joints[plot.worst.joint].name} ` +
          `${(100 * plot.worst.ratio).toFixed(1)} % at ${plot.worst.x.toFixed(3)} s` : quantity.title;
      chart.update('none');
    }
    drawCursors();
  }
  function drawCursors() {  // the playback cursor and the waypoint instants on each plot's overlay
    const res = results[state.a];
    state.cursor = plots.map((plot) => {
      const { chart, overlay } = plot, area = chart.chartArea;
      if (overlay.width !== chart.canvas.width || overlay.height !== chart.canvas.height) {
        overlay.width = chart.canvas.width;
        overlay.height = chart.canvas.height;
        overlay.style.width = chart.canvas.style.width;
        overlay.style.height = chart.canvas.style.height;
      }
      const g = overlay.getContext('2d'), r = chart.currentDevicePixelRatio || 1;
      g.setTransform(r, 0, 0, r, 0, 0);
      g.clearRect(0, 0, overlay.width, overlay.height);
      if (!area) return null;
      g.strokeStyle = '#78909c';
      g.setLineDash([2, 3]);
      for (const t of res.instants) {
        const x = chart.scales.x.getPixelForValue(t);
        g.beginPath(); g.moveTo(x, area.top); g.lineTo(x, area.bottom); g.stroke();
      }
      g.setLineDash([]);
      g.strokeStyle = '#d50000';
      g.lineWidth = 2;
      const x = chart.scales.x.getPixelForValue(state.t);
      g.beginPath(); g.moveTo(x, area.top); g.lineTo(x, area.bottom); g.stroke();
      return x;
    });
  }

  // ---- time ----
  function frame() {
    poseArms();
    render();
    showState();
    drawCursors();
  }
  function setTime(t) {
    state.t = Math.min(Math.max(Number(t) || 0, 0), span());
    frame();
  }
  function select(a, b) {
    state.a = Math.min(Math.max(a | 0, 0), results.length - 1);
    state.b = b === undefined || b < 0 ? -1 : Math.min(b | 0, results.length - 1);
    $('result').value = String(state.a);
    $('compare').value = String(state.b);
    const r = results[state.a].data;
    $('warning').textContent = r.warning || (r.within_limits ? '' : 'not proven within limits');
    updatePlots();
    setTime(state.t);
  }
  function tick(now) {
    if (state.playing && state.last !== null) {
      let t = state.t + (now - state.last) / 1000 * state.speed;
      if (t > span()) {
        if (state.loop) t = 0; else { t = span(); state.playing = false; $('play').textContent = 'play'; }
      }
      state.t = t;
      frame();
    }
    state.last = now;
    requestAnimationFrame(tick);
  }
  $('play').addEventListener('click', () => {
    state.playing = !state.playing;
    if (state.playing && state.t >= span()) state.t = 0;
    $('play').textContent = state.playing ? 'pause' : 'play';
  });
  $('speed').addEventListener('change', (e) => { state.speed = Number(e.target.value); });
  $('loop').addEventListener('change', (e) => { state.loop = e.target.checked; });
  $('time').addEventListener('input', (e) => { setTime(Number(e.target.value) / 10000 * span()); });
  $('result').addEventListener('change', (e) => select(Number(e.target.value), state.b));
  $('compare').addEventListener('change', (e) => select(state.a, Number(e.target.value)));
  controls.addEventListener('change', render);
  window.addEventListener('resize', () => { frame(); });

  document.title = `armtraj · ${data.task}`;
  $('title').textContent = `armtraj · ${data.task}`;
  $('subtitle').textContent = `${data.robot.name} · method ${data.method} · ${data.mode} · ${results.length} results`;
  $('footer').textContent = `armtraj ${data.armtraj} · ${data.robot.geometry} geometry · lengths m, angles rad, time s`;
  let best = 0;  // shown first: the shortest cycle within limits (else the first result)
  results.forEach((r, i) => {
    const b = results[best].data;
    if (r.data.within_limits && (!b.within_limits || r.data.cycle_s < b.cycle_s)) best = i;
  });
  select(best, -1);
  requestAnimationFrame(tick);

  // ---- the test hook: what the page drew ----
  window.armtrajViewer = {
    results: results.map((r) => r.data.name),
    loadMs: performance.now() - started,
    select: (a, b) => { select(a, b); return [state.a, state.b]; },
    setTime: (t) => { setTime(t); return state.t; },
    time: () => state.t,
    duration: () => span(),
    /// The TCP of the shown (left) arm as drawn at time t: the end-effector group's world matrix [m].
    tcp: (t) => { setTime(t); return armA.tcp(); },
    play: (speed) => { state.speed = speed || 1; state.playing = true; state.last = null; },
    pause: () => { state.playing = false; return state.t; },
    /// Per plot, the x pixel of the cursor drawn last, and the time that pixel stands for.
    cursor: () => plots.map((p, i) => ({ px: state.cursor[i], t: p.chart.scales.x.getValueForPixel(state.cursor[i]) })),
    /// Page coordinates of time t on plot i, inside its plotting area (where a click jumps to t).
    plotPoint: (i, t) => {
      const c = plots[i].chart, rect = c.canvas.getBoundingClientRect();
      return { x: rect.left + c.scales.x.getPixelForValue(t), y: rect.top + (c.chartArea.top + c.chartArea.bottom) / 2 };
    },
    plots: () => plots.map((p) => p.quantity.title),
    /// What the scene holds: the cell's objects drawn, the shown arm's bodies, whether its held part is drawn now.
    counts: () => ({ objects: cellObjects.length, bodies: data.robot.bodies.length,
                     part: armA.part ? armA.part.visible : null }),
    /// The page rectangle the shown arm covers on the canvas (its bounding box's corners projected).
    armBox: () => {
      const b = new THREE.Box3().setFromObject(armA.root), rect = renderer.domElement.getBoundingClientRect();
      const w = state.b >= 0 ? rect.width / 2 : rect.width;
      camera.aspect = w / Math.max(rect.height, 1);
      camera.updateProjectionMatrix();
      let x0 = Infinity, y0 = Infinity, x1 = -Infinity, y1 = -Infinity;
      for (const x of [b.min.x, b.max.x]) for (const y of [b.min.y, b.max.y]) for (const z of [b.min.z, b.max.z]) {
        const v = new THREE.Vector3(x, y, z).project(camera);
        const px = rect.left + (v.x + 1) / 2 * w, py = rect.top + (1 - v.y) / 2 * rect.height;
        x0 = Math.min(x0, px); x1 = Math.max(x1, px); y0 = Math.min(y0, py); y1 = Math.max(y1, py);
      }
      return { left: x0, top: y0, right: x1, bottom: y1 };
    },
    canvas: () => { const r = renderer.domElement.getBoundingClientRect(); return { left: r.left, top: r.top, right: r.right, bottom: r.bottom }; },
  };
  window.armtrajViewer.ready = true;
})();
