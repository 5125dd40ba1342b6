// SPDX-License-Identifier: GPL-3.0-or-later
// The viewer of a power crust report: decodes the data the C++ writer put in
// #pc-data, builds the three.js layers (crust, medial axis, samples,
// markers), the summary and the residual chart. Renders on demand, not in a
// loop, so that an idle report costs nothing. With data.snapshot (or
// #snapshot in the URL) it draws the solid and the medial axis side by side
// from a fixed view instead, for the PNG snapshot.
'use strict';

(function () {
  const started = performance.now();
  const dataElement = document.getElementById('pc-data');
  const data = JSON.parse(dataElement.textContent);
  // Parsed once; dropping the text halves the page's memory (and keeps a
  // DOM dump of the page small).
  dataElement.textContent = '';
  const hash = new URLSearchParams(location.hash.slice(1));
  if (hash.has('snapshot') && !data.snapshot) data.snapshot = { width: 1200, height: 600 };
  const snapshot = Boolean(data.snapshot);
  // #hide=crust and #show=samples set the layers' first state. The samples
  // start hidden; the medial axis starts shown, seen through the crust,
  // which turns translucent while the axis is on (see seeThrough).
  const list = (key) => new Set((hash.get(key) || '').split(',').filter(Boolean));
  const hidden = list('hide');
  const shown = list('show');
  const startsHidden = new Set(['samples']);

  // Little-endian typed arrays, base64 in the JSON (x86 and ARM browsers
  // are little-endian, as is the writer).
  function bytes(text) {
    const binary = atob(text || '');
    const out = new Uint8Array(binary.length);
    for (let i = 0; i < binary.length; ++i) out[i] = binary.charCodeAt(i);
    return out.buffer;
  }
  const floats = (text) => new Float32Array(bytes(text));
  const uints = (text) => new Uint32Array(bytes(text));

  // A perceptually ordered ramp (viridis' five key colours), low to high.
  const RAMP = ['#440154', '#3b528b', '#21918c', '#5ec962', '#fde725'].map((c) => new THREE.Color(c));
  function rampColour(t, out) {
    const x = Math.min(Math.max(t, 0), 1) * (RAMP.length - 1);
    const i = Math.min(Math.floor(x), RAMP.length - 2);
    return out.copy(RAMP[i]).lerp(RAMP[i + 1], x - i);
  }
  // The 2nd and 98th percentiles, so that a few extreme balls do not wash
  // out the colours of all the others.
  function robustRange(values) {
    if (values.length === 0) return [0, 1];
    const sorted = Float32Array.from(values).sort();
    const lo = sorted[Math.floor(0.02 * (sorted.length - 1))];
    const hi = sorted[Math.floor(0.98 * (sorted.length - 1))];
    return hi > lo ? [lo, hi] : [lo, lo + 1];
  }
  function colours(values, range) {
    const out = new Float32Array(values.length * 3);
    const c = new THREE.Color();
    for (let i = 0; i < values.length; ++i) {
      rampColour((values[i] - range[0]) / (range[1] - range[0]), c).toArray(out, 3 * i);
    }
    return new THREE.BufferAttribute(out, 3);
  }
  function plainColours(count, hex) {
    const out = new Float32Array(count * 3);
    const c = new THREE.Color(hex);
    for (let i = 0; i < count; ++i) c.toArray(out, 3 * i);
    return new THREE.BufferAttribute(out, 3);
  }

  function geometry(positions, indices) {
    const g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.BufferAttribute(positions, 3));
    if (indices) g.setIndex(new THREE.BufferAttribute(indices, 1));
    return g;
  }

  function crustLayer() {
    const c = data.crust;
    const positions = floats(c.positions);
    const g = geometry(positions, uints(c.indices));
    const count = positions.length / 3;
    const modes = { plain: { attribute: plainColours(count, '#c9b48f') } };
    for (const name of ['thickness', 'lfs']) {
      if (!c[name]) continue;
      const values = floats(c[name]);
      const range = robustRange(values);
      modes[name] = { attribute: colours(values, range), range: range };
    }
    g.setAttribute('color', modes.plain.attribute);
    const material = new THREE.MeshLambertMaterial({ vertexColors: true, flatShading: true });
    const mesh = new THREE.Mesh(g, material);
    mesh.userData.modes = modes;
    return mesh;
  }

  function medialAxisLayer() {
    const a = data.axis;
    const group = new THREE.Group();
    const positions = floats(a.positions);
    // Log scale: most polar balls of a scan are small ones near the surface,
    // a linear ramp would paint nearly all of them the same colour.
    const logRadius = floats(a.radius).map((r) => Math.log(Math.max(r, 1e-30)));
    const range = robustRange(logRadius);
    const colour = colours(logRadius, range);
    const faces = geometry(positions, uints(a.indices));
    faces.setAttribute('color', colour);
    group.add(new THREE.Mesh(faces, new THREE.MeshLambertMaterial({
      vertexColors: true, flatShading: true, side: THREE.DoubleSide })));
    const edges = geometry(positions, uints(a.edges));
    edges.setAttribute('color', colour);
    group.add(new THREE.LineSegments(edges, new THREE.LineBasicMaterial({ vertexColors: true })));
    group.userData.range = range;
    return group;
  }

  function pointsLayer(positions, colour, size, onTop) {
    const material = new THREE.PointsMaterial({ color: colour, size: size, sizeAttenuation: false });
    if (onTop) Object.assign(material, { depthTest: false, transparent: true });
    const points = new THREE.Points(geometry(positions), material);
    if (onTop) points.renderOrder = 10;
    return points;
  }

  function segmentsLayer(positions, colour) {
    const material = new THREE.LineBasicMaterial({ color: colour, depthTest: false, transparent: true });
    const lines = new THREE.LineSegments(geometry(positions), material);
    lines.renderOrder = 9;
    return lines;
  }

  // Every layer: name shown, the object, whether it belongs to the solid's
  // or the medial axis' half of a snapshot.
  function buildLayers() {
    const layers = [];
    const add = (id, label, object, side, colour) => layers.push({ id, label, object, side, colour });
    // Thinned meshes say so: the files on disk have every triangle.
    const count = (m) => (m.thinned ? m.shown_triangles.toLocaleString() + ' shown of ' : '') +
                         m.triangles.toLocaleString() + ' triangles';
    add('crust', 'Crust (' + count(data.crust) + ')', crustLayer(), 'solid');
    add('axis', 'Medial axis, power shape (' + count(data.axis) + ')', medialAxisLayer(), 'axis');
    add('samples', 'Input samples (' + data.samples.count.toLocaleString() + ')',
        pointsLayer(floats(data.samples.positions), '#1f4e9a', 2, false), 'none');
    for (const m of data.markers) {
      add('marker-' + m.id, m.label + ' (' + m.count + ')', pointsLayer(floats(m.positions), m.colour, 11, true), 'solid', m.colour);
    }
    if (data.holes.edges > 0) {
      add('holes', 'Holes left open (' + data.holes.edges + ' boundary edges)',
          segmentsLayer(floats(data.holes.segments), '#e0245e'), 'solid', '#e0245e');
    }
    if (data.worst.count > 0) {
      add('worst', data.worst.label, pointsLayer(floats(data.worst.positions), '#ff7f00', 9, true), 'solid', '#ff7f00');
    }
    return layers;
  }

  function bounds() {
    const box = new THREE.Box3(new THREE.Vector3().fromArray(data.bounds.min),
                               new THREE.Vector3().fromArray(data.bounds.max));
    return box.getBoundingSphere(new THREE.Sphere());
  }

  // Fixed view: from the front (+z), a little above, y up; the bounding
  // sphere fills the narrower of the two fields of view.
  function placeCamera(camera, sphere) {
    const direction = new THREE.Vector3(0.35, 0.3, 1).normalize();
    const vertical = THREE.MathUtils.degToRad(camera.fov);
    const horizontal = 2 * Math.atan(Math.tan(vertical / 2) * camera.aspect);
    const distance = sphere.radius / Math.sin(Math.min(vertical, horizontal) / 2) * 1.05;
    camera.position.copy(sphere.center).addScaledVector(direction, distance);
    camera.near = distance / 100;
    camera.far = distance * 10;
    camera.lookAt(sphere.center);
    camera.updateProjectionMatrix();
  }

  function makeScene(layers, camera) {
    const scene = new THREE.Scene();
    scene.add(new THREE.HemisphereLight(0xffffff, 0x707070, 1.6));
    const headlight = new THREE.DirectionalLight(0xffffff, 1.8);
    headlight.position.set(0.3, 0.6, 1);
    camera.add(headlight);
    scene.add(camera);
    for (const layer of layers) scene.add(layer.object);
    return scene;
  }

  function interactive(layers) {
    const view = document.getElementById('pc-view');
    const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
    renderer.setClearColor(0xf4f5f7);
    renderer.setPixelRatio(window.devicePixelRatio || 1);
    view.appendChild(renderer.domElement);
    const camera = new THREE.PerspectiveCamera(35, (view.clientWidth || 4) / (view.clientHeight || 3), 1, 10);
    const scene = makeScene(layers, camera);
    const sphere = bounds();
    placeCamera(camera, sphere);
    const controls = new THREE.OrbitControls(camera, renderer.domElement);
    controls.target.copy(sphere.center);
    controls.screenSpacePanning = true;
    const axisBar = document.getElementById('pc-axisbar');
    const render = () => {
      axisBar.hidden = !layers[1].object.visible;  // its colours' key only with it
      renderer.render(scene, camera);
    };
    const resize = () => {
      const w = view.clientWidth || 800, h = view.clientHeight || 600;
      renderer.setSize(w, h, true);
      camera.aspect = w / h;
      camera.updateProjectionMatrix();
      render();
    };
    controls.addEventListener('change', render);
    window.addEventListener('resize', resize);
    layerControls(layers, render);
    colourBar('pc-axisbar', layers[1].object.userData.range, 'Medial axis: ball radius (log scale)', true);
    colourControls(layers[0].object, render);
    controls.update();
    resize();
  }

  // The medial axis lies inside the solid: while both are shown the crust
  // is drawn translucent, so the axis shows through it.
  function seeThrough(layers) {
    const crust = layers.find((l) => l.id === 'crust');
    const axis = layers.find((l) => l.id === 'axis');
    if (!crust || !axis) return;
    const material = crust.object.material;
    const through = crust.object.visible && axis.object.visible;
    material.transparent = through;
    material.opacity = through ? 0.35 : 1.0;
    material.depthWrite = !through;
    material.needsUpdate = true;
  }

  function layerControls(layers, render) {
    const layerBox = document.getElementById('pc-layers');
    const markerBox = document.getElementById('pc-markers');
    for (const layer of layers) {
      const label = document.createElement('label');
      const box = document.createElement('input');
      box.type = 'checkbox';
      box.id = 'pc-layer-' + layer.id;
      box.checked = startsHidden.has(layer.id) ? shown.has(layer.id) : !hidden.has(layer.id);
      layer.object.visible = box.checked;
      box.addEventListener('change', () => {
        layer.object.visible = box.checked;
        seeThrough(layers);
        render();
      });
      label.appendChild(box);
      if (layer.colour) {
        const swatch = document.createElement('span');
        swatch.className = 'pc-swatch';
        swatch.style.background = layer.colour;
        label.appendChild(swatch);
      }
      label.appendChild(document.createTextNode(' ' + layer.label));
      (layer.colour ? markerBox : layerBox).appendChild(label);
    }
    seeThrough(layers);
    if (!layers.some((l) => l.colour)) markerBox.appendChild(document.createTextNode('Nothing: no pole was relabeled and the crust is closed.'));
  }

  // A ramp with its range; `log`: the range is of logarithms.
  function colourBar(id, range, title, log) {
    const bar = document.getElementById(id);
    if (!range) { bar.hidden = true; return; }
    const stops = RAMP.map((c) => '#' + c.getHexString()).join(',');
    const fmt = (v) => Number((log ? Math.exp(v) : v).toPrecision(3)).toString();
    bar.innerHTML = '<div>' + title + '</div><div class="pc-ramp" style="background:linear-gradient(to right,' + stops +
      ')"></div><div class="pc-ticks"><span>' + fmt(range[0]) + '</span><span>' + fmt((range[0] + range[1]) / 2) +
      '</span><span>' + fmt(range[1]) + '</span></div>';
    bar.hidden = false;
  }

  function colourControls(crust, render) {
    const modes = crust.userData.modes;
    const box = document.getElementById('pc-layers');
    const label = document.createElement('label');
    const select = document.createElement('select');
    select.id = 'pc-colour';
    const titles = { plain: 'plain', thickness: 'thickness (to the nearest inner pole)', lfs: 'local feature size' };
    for (const name of Object.keys(modes)) select.add(new Option(titles[name], name));
    select.value = modes[hash.get('colour')] ? hash.get('colour') : 'plain';
    const apply = () => {
      crust.geometry.setAttribute('color', modes[select.value].attribute);
      colourBar('pc-colourbar', modes[select.value].range, 'Crust: ' + titles[select.value], false);
      render();
    };
    select.addEventListener('change', apply);
    label.append('Crust colour ', select);
    box.appendChild(label);
    apply();
  }

  // The snapshot: one canvas, the solid on the left and the medial axis on
  // the right, both from the same fixed view.
  function sideBySide(layers) {
    document.body.classList.add('pc-snapshot');
    // The size the writer asked for: headless Chromium lays the page out at
    // its final window size only after the first scripts ran.
    const view = document.getElementById('pc-view');
    const w = data.snapshot.width, h = data.snapshot.height;
    const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
    renderer.setSize(w, h);
    renderer.setClearColor(0xffffff);
    renderer.setScissorTest(true);
    view.appendChild(renderer.domElement);
    const camera = new THREE.PerspectiveCamera(30, w / 2 / h, 1, 10);
    const scene = makeScene(layers, camera);
    placeCamera(camera, bounds());
    const half = Math.floor(w / 2);
    for (const [side, x] of [['solid', 0], ['axis', half]]) {
      for (const layer of layers) layer.object.visible = layer.side === side && !hidden.has(layer.id);
      renderer.setViewport(x, 0, half, h);
      renderer.setScissor(x, 0, half, h);
      renderer.render(scene, camera);
    }
    colourBar('pc-axisbar', layers[1].object.userData.range, 'Ball radius (log scale)', true);
    caption('Power crust', 12);
    caption('Medial axis (power shape, coloured by ball radius)', half + 12);
  }

  function caption(text, left) {
    const div = document.createElement('div');
    div.className = 'pc-caption';
    div.style.left = left + 'px';
    div.textContent = text;
    document.getElementById('pc-view').appendChild(div);
  }

  function summary() {
    document.getElementById('pc-title').textContent = data.title;
    const table = document.createElement('table');
    for (const group of data.summary) {
      const head = table.insertRow();
      const cell = head.insertCell();
      cell.colSpan = 2;
      cell.className = 'pc-group';
      cell.textContent = group.title;
      for (const [key, value, id] of group.rows) {
        const row = table.insertRow();
        row.insertCell().textContent = key;
        const v = row.insertCell();
        v.className = 'pc-value';
        v.textContent = value;
        if (id) v.id = 'pc-' + id;
      }
    }
    document.getElementById('pc-summary').appendChild(table);
  }

  // Bars of the median point-to-plane residual per scan, before (grey) and
  // after (blue) the alignment refinement, as inline SVG.
  function residualChart() {
    const r = data.residuals;
    if (!r || r.scans.length === 0) return;
    const box = document.getElementById('pc-residuals');
    box.hidden = false;
    const finite = (v) => (typeof v === 'number' && isFinite(v) ? v : 0);
    const top = Math.max(...r.scans.map((s) => Math.max(finite(s.before), finite(s.after))), 1e-12);
    const rowH = 16, labelW = 70, barW = 170;
    const svgNS = 'http://www.w3.org/2000/svg';
    const svg = document.createElementNS(svgNS, 'svg');
    svg.setAttribute('width', labelW + barW + 50);
    svg.setAttribute('height', r.scans.length * rowH + 20);
    const el = (name, attrs, text) => {
      const e = document.createElementNS(svgNS, name);
      for (const k in attrs) e.setAttribute(k, attrs[k]);
      if (text !== undefined) e.textContent = text;
      svg.appendChild(e);
      return e;
    };
    r.scans.forEach((s, i) => {
      const y = i * rowH;
      el('text', { x: 0, y: y + 11, 'font-size': 11 }, s.name);
      el('rect', { x: labelW, y: y + 1, width: barW * finite(s.before) / top, height: 6, fill: '#aaa' });
      el('rect', { x: labelW, y: y + 7, width: barW * finite(s.after) / top, height: 6, fill: '#2a6fdb' });
      el('text', { x: labelW + barW + 4, y: y + 11, 'font-size': 10 }, finite(s.after).toPrecision(3));
    });
    el('text', { x: 0, y: r.scans.length * rowH + 14, 'font-size': 11 },
       'grey: before, blue: after refinement (' + r.unit + ')');
    box.appendChild(svg);
  }

  summary();
  residualChart();
  const layers = buildLayers();
  if (snapshot) sideBySide(layers); else interactive(layers);
  // Milliseconds since the navigation began: when this script started (the
  // page parsed) and when the first picture was drawn.
  document.body.dataset.parsedMs = String(Math.round(started));
  document.body.dataset.drawnMs = String(Math.round(performance.now()));
  document.body.dataset.ready = '1';
})();
