/* auvview: what the run page (auvview_run.js) and the campaign page (auvview_campaign.js)
 * share: the page data, DOM and number helpers, colour maps, the 3-D scene (three.js) and the
 * time plots (dygraphs). apps/view/auvview.py inlines this file into every page.
 *
 * Frames: the data are NED (x north, y east, z down = depth) [m]. The 3-D world is
 * east-north-up about an origin (world x = east - e0, y = north - n0, z = -depth * k, k the
 * vertical exaggeration the page states), so the plan view is drawn north up.
 */
'use strict';

var AV = (function () {
  performance.mark('auvview:start');
  const data = JSON.parse(document.getElementById('auvview-data').textContent);
  performance.mark('auvview:data');

  /** window.auvview: the page's state for a person at the console and for the browser test
   * (tests/view/check_view.py). */
  const api = { ready: false, readyMs: null, errors: [] };
  window.auvview = api;

  function el(tag, attrs, ...children) {
    const e = document.createElement(tag);
    for (const [k, v] of Object.entries(attrs || {})) {
      if (v === null || v === undefined || v === false) continue;
      if (k === 'class') e.className = v;
      else if (k === 'text') e.textContent = v;
      else if (k.startsWith('on')) e.addEventListener(k.slice(2), v);
      else e.setAttribute(k, v === true ? '' : v);
    }
    for (const c of children.flat()) {
      if (c === null || c === undefined || c === false) continue;
      e.appendChild(typeof c === 'string' ? document.createTextNode(c) : c);
    }
    return e;
  }

  function isNum(v) { return typeof v === 'number' && isFinite(v); }

  /** A number for people: `digits` significant figures at most, no exponent for ordinary sizes. */
  function fmt(v, digits, unit) {
    if (!isNum(v)) return v === null || v === undefined ? '–' : String(v);
    const d = digits === undefined ? 4 : digits;
    let s;
    const a = Math.abs(v);
    if (a !== 0 && (a < 1e-3 || a >= 1e7)) s = v.toExponential(Math.max(0, d - 1));
    else s = String(Number(v.toPrecision(d)));
    return unit ? s + '\u202f' + unit : s;
  }
  function fixed(v, decimals, unit) {
    if (!isNum(v)) return '–';
    return v.toFixed(decimals) + (unit ? '\u202f' + unit : '');
  }

  /** The unit of a key named the project's way (x_m, t_s, u_mps, psi_deg, V_e_m2, n_rpm). */
  function unitOf(key) {
    const table = [['_m2', 'm²'], ['_mps', 'm/s'], ['_radps', 'rad/s'], ['_rpm', 'rpm'], ['_deg', '°'],
      ['_rad', 'rad'], ['_m', 'm'], ['_s', 's'], ['_hz', 'Hz']];
    for (const [suffix, unit] of table) if (key.endsWith(suffix)) return unit;
    return '';
  }

  // Colour maps: stops of matplotlib's viridis and inferno (van der Walt & Smith 2015), as
  // sRGB bytes at 0, 1/8, ..., 1.
  const MAPS = {
    viridis: [[68, 1, 84], [71, 44, 122], [59, 81, 139], [44, 113, 142], [33, 144, 141], [39, 173, 129],
      [92, 200, 99], [170, 220, 50], [253, 231, 37]],
    inferno: [[40, 11, 84], [72, 12, 104], [101, 21, 110], [136, 34, 106], [186, 54, 85], [227, 89, 51],
      [249, 140, 10], [249, 201, 50], [252, 255, 164]],
  };
  /** [r, g, b] in 0..1 of map `name` at f in [0, 1]. */
  function colormap(name, f) {
    const stops = MAPS[name];
    const x = Math.min(1, Math.max(0, isNum(f) ? f : 0)) * (stops.length - 1);
    const i = Math.min(stops.length - 2, Math.floor(x));
    const u = x - i;
    return [0, 1, 2].map((c) => (stops[i][c] + u * (stops[i + 1][c] - stops[i][c])) / 255);
  }
  function gradientCss(name) {
    return 'linear-gradient(to right,' + MAPS[name].map((s, i, a) =>
      `rgb(${s[0]},${s[1]},${s[2]}) ${(100 * i / (a.length - 1)).toFixed(1)}%`).join(',') + ')';
  }

  /** A "nice" step (1, 2 or 5 times a power of ten) near `x`. */
  function niceStep(x) {
    const p = Math.pow(10, Math.floor(Math.log10(Math.max(x, 1e-9))));
    const m = x / p;
    return (m < 1.5 ? 1 : m < 3.5 ? 2 : m < 7.5 ? 5 : 10) * p;
  }

  /** Binary search: index of the last t[i] <= x (0 before the start). */
  function rowAtOrBefore(t, x) {
    let lo = 0;
    let hi = t.length - 1;
    if (x >= t[hi]) return hi;
    while (hi - lo > 1) {
      const mid = (lo + hi) >> 1;
      if (t[mid] <= x) lo = mid; else hi = mid;
    }
    return lo;
  }
  /** Index of the sample nearest to x. */
  function nearestRow(t, x) {
    const i = rowAtOrBefore(t, x);
    return i + 1 < t.length && Math.abs(t[i + 1] - x) < Math.abs(x - t[i]) ? i + 1 : i;
  }

  // -------------------------------------------------------------------------------------------
  // The 3-D scene

  class Scene {
    /** A WebGL view in `box` (an element): orbit with the left button, pan with the right,
     * zoom with the wheel. `extent` = {n: [min, max], e: [min, max], d: [min, max]} of what
     * is drawn, NED [m]. */
    constructor(box, extent, opts) {
      this.box = box;
      this.opts = opts || {};
      this.n0 = (extent.n[0] + extent.n[1]) / 2;
      this.e0 = (extent.e[0] + extent.e[1]) / 2;
      this.extent = extent;
      this.size = Math.max(extent.n[1] - extent.n[0], extent.e[1] - extent.e[0], 10);
      const depth = Math.max(extent.d[1], 1);
      // Vertical exaggeration: the depth range drawn about a sixth of the horizontal size.
      const k = [1, 2, 5, 10, 20, 50, 100].filter((f) => depth * f <= this.size / 5);
      this.vertical = k.length ? k[k.length - 1] : 1;
      this.renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
      this.renderer.setPixelRatio(window.devicePixelRatio || 1);
      this.renderer.setClearColor(0xfbfcfd, 1);
      box.appendChild(this.renderer.domElement);
      this.labels = el('div', { class: 'labels' });
      this.tooltip = el('div', { class: 'tooltip' });
      box.appendChild(this.labels);
      box.appendChild(this.tooltip);
      this.scene = new THREE.Scene();
      this.camera = new THREE.PerspectiveCamera(35, 1, this.size / 2000, this.size * 40);
      this.camera.up.set(0, 0, 1);
      this.controls = new THREE.OrbitControls(this.camera, this.renderer.domElement);
      this.controls.enableKeys = false;
      this.controls.screenSpacePanning = true;
      this.controls.addEventListener('change', () => this.requestRender());
      this.scene.add(new THREE.AmbientLight(0xffffff, 0.65));
      const sun = new THREE.DirectionalLight(0xffffff, 0.55);
      sun.position.set(-0.4, -0.6, 1);
      this.scene.add(sun);
      this.group = new THREE.Group(); // everything scaled by the vertical exaggeration
      this.scene.add(this.group);
      this.labelList = [];
      this.fatMaterials = [];
      this.pending = false;
      this.afterRender = [];
      this.resize();
      new ResizeObserver(() => this.resize()).observe(box);
    }

    /** World position of a NED point (depth exaggerated). */
    world(n, e, d) { return new THREE.Vector3(e - this.e0, n - this.n0, -d * this.vertical); }
    /** NED of a world position (the inverse of world()). */
    ned(v) { return [v.y + this.n0, v.x + this.e0, -v.z / this.vertical]; }

    resize() {
      const w = Math.max(200, this.box.clientWidth);
      const h = Math.max(200, this.box.clientHeight);
      if (this.width === w && this.height === h) return; // (the observer's first call: no change)
      this.width = w;
      this.height = h;
      this.renderer.setSize(w, h);
      for (const m of this.fatMaterials) m.resolution.set(w, h);
      this.camera.aspect = w / h;
      this.camera.updateProjectionMatrix();
      this.requestRender();
    }

    requestRender() {
      if (this.pending) return;
      this.pending = true;
      requestAnimationFrame(() => { this.pending = false; this.render(); });
    }

    render() {
      this.renderer.render(this.scene, this.camera);
      const w = this.renderer.domElement.clientWidth;
      const h = this.renderer.domElement.clientHeight;
      for (const l of this.labelList) {
        const p = l.pos.clone().project(this.camera);
        const visible = p.z < 1 && Math.abs(p.x) < 1.05 && Math.abs(p.y) < 1.05;
        l.div.style.display = visible && l.show !== false ? '' : 'none';
        l.div.style.left = ((p.x + 1) / 2 * w).toFixed(1) + 'px';
        l.div.style.top = ((1 - p.y) / 2 * h).toFixed(1) + 'px';
      }
      for (const f of this.afterRender) f();
    }

    /** Screen position [px] of a world point within the canvas. */
    screen(v) {
      const p = v.clone().project(this.camera);
      return [(p.x + 1) / 2 * this.renderer.domElement.clientWidth, (1 - p.y) / 2 * this.renderer.domElement.clientHeight];
    }

    label(n, e, d, text, cls) {
      const div = el('div', { class: cls || '', text: text });
      this.labels.appendChild(div);
      const l = { pos: this.world(n, e, d), div: div };
      this.labelList.push(l);
      return l;
    }

    /** The sea surface (translucent, with a grid of nice spacing), and the seabed if any. */
    addWater(seabedDepth) {
      const span = this.size * 1.3;
      const step = niceStep(span / 12);
      const half = Math.ceil(span / 2 / step) * step;
      const surface = new THREE.Mesh(new THREE.PlaneBufferGeometry(2 * half, 2 * half),
        new THREE.MeshBasicMaterial({ color: 0x4aa3df, transparent: true, opacity: 0.10, depthWrite: false,
          side: THREE.DoubleSide }));
      this.scene.add(surface);
      const grid = new THREE.GridHelper(2 * half, Math.round(2 * half / step), 0x9fb7c9, 0xc9d6e0);
      grid.rotation.x = Math.PI / 2;
      grid.material.transparent = true;
      grid.material.opacity = 0.8;
      this.scene.add(grid);
      this.gridStep = step;
      // North arrow at the south-west corner of the grid.
      const a0 = new THREE.Vector3(-half + step * 0.5, -half + step * 0.5, 0);
      const arrow = new THREE.ArrowHelper(new THREE.Vector3(0, 1, 0), a0, step * 1.5, 0x1d2733, step * 0.4, step * 0.25);
      this.scene.add(arrow);
      this.labelList.push({ pos: a0.clone().add(new THREE.Vector3(0, step * 1.7, 0)),
        div: this.labels.appendChild(el('div', { class: 'north', text: 'N' })) });
      if (seabedDepth > 0) {
        const bed = new THREE.Mesh(new THREE.PlaneBufferGeometry(2 * half, 2 * half),
          new THREE.MeshBasicMaterial({ color: 0xc8a46e, transparent: true, opacity: 0.16, depthWrite: false,
            side: THREE.DoubleSide }));
        bed.position.z = -seabedDepth * this.vertical;
        this.scene.add(bed);
        this.label(this.n0 - half, this.e0 + half, seabedDepth, `seabed ${fmt(seabedDepth, 3)} m`);
      }
      return step;
    }

    /** A polyline through NED points [[n, e, d], ...]; `colors` a flat RGB array or null. */
    line(points, color, opts) {
      const o = opts || {};
      const pos = new Float32Array(points.length * 3);
      points.forEach((p, i) => { const v = this.world(p[0], p[1], p[2]); pos.set([v.x, v.y, v.z], 3 * i); });
      const g = new THREE.BufferGeometry();
      g.setAttribute('position', new THREE.BufferAttribute(pos, 3));
      let m;
      if (o.colors) {
        g.setAttribute('color', new THREE.BufferAttribute(o.colors, 3));
        m = new THREE.LineBasicMaterial({ vertexColors: THREE.VertexColors });
      } else if (o.dashed) {
        m = new THREE.LineDashedMaterial({ color: color, dashSize: this.size / 80, gapSize: this.size / 120 });
      } else {
        m = new THREE.LineBasicMaterial({ color: color, transparent: o.opacity !== undefined, opacity: o.opacity });
      }
      const line = new (o.segments ? THREE.LineSegments : THREE.Line)(g, m);
      if (o.dashed) line.computeLineDistances();
      this.scene.add(line);
      return line;
    }

    /** A polyline `width` pixels wide (three.js's Line2; pairs of points with `segments`):
     * `colors` a flat RGB array, or one `color`; `dashed`. Raycasting it is done on a thin twin (pickable()). */
    fatLine(points, opts) {
      const o = opts || {};
      const pos = [];
      for (const p of points) { const v = this.world(p[0], p[1], p[2]); pos.push(v.x, v.y, v.z); }
      const g = o.segments ? new THREE.LineSegmentsGeometry() : new THREE.LineGeometry();
      g.setPositions(pos);
      if (o.colors) g.setColors(o.colors);
      const m = new THREE.LineMaterial({ color: o.colors ? 0xffffff : o.color, linewidth: o.width || 2,
        vertexColors: o.colors ? THREE.VertexColors : THREE.NoColors, dashed: !!o.dashed,
        dashSize: this.size / 70, gapSize: this.size / 110, transparent: o.opacity !== undefined,
        opacity: o.opacity === undefined ? 1 : o.opacity });
      if (o.dashed) m.defines.USE_DASH = '';
      m.resolution.set(this.renderer.domElement.clientWidth, this.renderer.domElement.clientHeight);
      this.fatMaterials.push(m);
      const line = new (o.segments ? THREE.LineSegments2 : THREE.Line2)(g, m);
      line.computeLineDistances();
      this.scene.add(line);
      return line;
    }

    /** A thin line through the points, not drawn: what the pointer is tested against. */
    pickable(points) {
      const pos = new Float32Array(points.length * 3);
      points.forEach((p, i) => { const v = this.world(p[0], p[1], p[2]); pos.set([v.x, v.y, v.z], 3 * i); });
      const g = new THREE.BufferGeometry();
      g.setAttribute('position', new THREE.BufferAttribute(pos, 3));
      return new THREE.Line(g, new THREE.LineBasicMaterial());
    }

    /** A ball of screen-independent size `r` [m] at a NED point. */
    ball(n, e, d, r, color, opts) {
      const o = opts || {};
      const m = new THREE.Mesh(new THREE.SphereBufferGeometry(r, 16, 12),
        new THREE.MeshLambertMaterial({ color: color, transparent: o.opacity !== undefined, opacity: o.opacity }));
      m.position.copy(this.world(n, e, d));
      if (o.scaleZ) m.scale.z = o.scaleZ;
      this.scene.add(m);
      return m;
    }

    /** A horizontal circle of radius r [m] about a NED centre. */
    circle(n, e, d, r, color, dashed) {
      const pts = [];
      for (let i = 0; i <= 96; i++) {
        const a = 2 * Math.PI * i / 96;
        pts.push([n + r * Math.cos(a), e + r * Math.sin(a), d]);
      }
      return this.line(pts, color, { dashed: dashed });
    }

    /** The camera for a view: '3d' (from the south-west, above), 'plan' (north up), 'side'
     * (from the south, east to the right). */
    view(kind) {
      const c = new THREE.Vector3(0, 0, -this.extent.d[1] * this.vertical / 2);
      // far enough for the extent's bounding sphere to fit the narrower field of view
      const radius = 0.5 * Math.hypot(this.extent.n[1] - this.extent.n[0], this.extent.e[1] - this.extent.e[0],
        this.extent.d[1] * this.vertical) * 1.08;
      const fov = Math.min(this.camera.fov, 2 * Math.atan(Math.tan(this.camera.fov * Math.PI / 360) * this.camera.aspect)
        * 180 / Math.PI);
      const r = radius / Math.sin(fov * Math.PI / 360) * (kind === '3d' ? 0.58 : 0.9);
      let dir;
      if (kind === 'plan') dir = new THREE.Vector3(0, -0.0001, 1);
      else if (kind === 'side') dir = new THREE.Vector3(0, -1, 0.0001);
      // 3-D: from across the longer horizontal side of the extent, above, so it fills the width
      else if (this.extent.n[1] - this.extent.n[0] >= this.extent.e[1] - this.extent.e[0]) dir = new THREE.Vector3(0.9, -0.35, 0.65);
      else dir = new THREE.Vector3(-0.35, -0.9, 0.65);
      this.camera.position.copy(c.clone().add(dir.normalize().multiplyScalar(r)));
      this.controls.target.copy(c);
      this.controls.update();
      this.requestRender();
    }

    /** Hover and click on a line: `onHit(vertex index, event)` for the nearest vertex under the
     * pointer (within a few pixels), `onMiss()` when there is none. */
    pick(objects, onHover, onClick) {
      const ray = new THREE.Raycaster();
      const mouse = new THREE.Vector2();
      const canvas = this.renderer.domElement;
      const hit = (ev) => {
        const r = canvas.getBoundingClientRect();
        mouse.set((ev.clientX - r.left) / r.width * 2 - 1, -(ev.clientY - r.top) / r.height * 2 + 1);
        ray.setFromCamera(mouse, this.camera);
        // threshold: about 4 px at the target's distance
        const dist = this.camera.position.distanceTo(this.controls.target);
        ray.params.Line.threshold = 4 * dist * Math.tan(this.camera.fov * Math.PI / 360) * 2 / r.height;
        const hits = ray.intersectObjects(objects);
        return hits.length ? hits[0] : null;
      };
      let down = null;
      canvas.addEventListener('pointerdown', (ev) => { down = [ev.clientX, ev.clientY]; });
      canvas.addEventListener('pointermove', (ev) => {
        if (ev.buttons) return;
        const h = hit(ev);
        if (h) {
          const r = this.box.getBoundingClientRect();
          this.tooltip.style.display = 'block';
          this.tooltip.style.left = (ev.clientX - r.left + 12) + 'px';
          this.tooltip.style.top = (ev.clientY - r.top + 12) + 'px';
          this.tooltip.textContent = onHover(h);
        } else {
          this.tooltip.style.display = 'none';
        }
      });
      canvas.addEventListener('pointerleave', () => { this.tooltip.style.display = 'none'; });
      canvas.addEventListener('click', (ev) => {
        if (down && Math.hypot(ev.clientX - down[0], ev.clientY - down[1]) > 4) return; // a drag
        const h = hit(ev);
        if (h) onClick(h);
      });
    }
  }

  /** The view buttons and the vertical-exaggeration note over a scene. */
  function sceneTools(scene, box, extra) {
    const buttons = {};
    const tools = el('div', { class: 'scene-tools' });
    for (const [kind, text] of [['3d', '3-D'], ['plan', 'plan (north up)'], ['side', 'side (from south)']]) {
      buttons[kind] = el('button', { text: text, onclick: () => {
        scene.view(kind);
        for (const b of Object.values(buttons)) b.classList.remove('on');
        buttons[kind].classList.add('on');
      } });
      tools.appendChild(buttons[kind]);
    }
    buttons['3d'].classList.add('on');
    for (const e of extra || []) tools.appendChild(e);
    box.appendChild(tools);
  }

  // -------------------------------------------------------------------------------------------
  // Time plots (dygraphs)

  /** An axis tick label: short (4e-05 as 4e-5). */
  function axisNumber(v) {
    const a = Math.abs(v);
    if (a !== 0 && (a < 1e-3 || a >= 1e6)) return v.toExponential().replace(/\.?0*e/, 'e').replace('e+', 'e');
    return String(Number(v.toPrecision(4)));
  }

  /** A chart (its box now, its Dygraph on build()): {title, note, ylabel, unit, labels: ['t', ...series], rows: [[t, ...], ...],
   * series: {name: {color, dash, step, width}}, logscale, valueRange, stacked (a stacked
   * histogram), scatter (points only; onpoint(event, point)), underlay(ctx, area, g), digits}. */
  function chart(parent, spec) {
    const legend = el('div', { class: 'legend' });
    const plot = el('div', { class: 'plot' });
    const cursor = el('div', { class: 'cursor' });
    const box = el('div', { class: 'chart', 'data-chart': spec.id },
      el('h2', {}, spec.title, spec.note ? el('span', { text: spec.note }) : null), legend, plot, cursor);
    parent.appendChild(box);
    const unit = spec.unit || '';
    const series = {};
    for (const [name, s] of Object.entries(spec.series || {})) {
      series[name] = { color: s.color, strokeWidth: spec.scatter ? 0 : s.width || 1.3,
        strokePattern: s.dash ? [6, 3] : null, stepPlot: !!s.step };
    }
    const c = { g: null, box: box, plot: plot, cursor: cursor, legend: legend, spec: spec };
    c.build = () => { c.g = new Dygraph(plot, spec.rows, {
      labels: spec.labels,
      series: series,
      ylabel: spec.ylabel,
      xlabel: spec.xlabel,
      legend: 'always',
      labelsDiv: legend,
      labelsSeparateLines: false,
      logscale: !!spec.logscale,
      stackedGraph: !!spec.stacked,
      fillGraph: !!spec.stacked,
      fillAlpha: 0.45,
      drawPoints: !!spec.scatter,
      strokeWidth: spec.scatter ? 0 : 1.3,
      pointSize: 2.5,
      pointClickCallback: spec.onpoint || null,
      valueRange: spec.valueRange || null,
      includeZero: !!spec.includeZero,
      connectSeparatedPoints: false,
      drawGapEdgePoints: true,
      axisLabelWidth: 44,
      yAxisLabelWidth: 44,
      xAxisHeight: 18,
      rightGap: 8,
      gridLineColor: '#e3e8ee',
      axisLineColor: '#9aa6b2',
      highlightCircleSize: 3,
      animatedZooms: false,
      interactionModel: spec.interaction || Dygraph.defaultInteractionModel,
      axes: {
        x: { valueFormatter: spec.xFormatter || ((v) => fixed(v, 1, 's')), pixelsPerLabel: 50,
          axisLabelFormatter: spec.xAxisFormatter || ((v) => fmt(v, 5)) },
        y: { valueFormatter: (v) => fmt(v, spec.digits || 4, unit), axisLabelFormatter: axisNumber,
          axisLabelWidth: 44 },
      },
      underlayCallback: spec.underlay || null,
      clickCallback: spec.onclick || null,
      drawCallback: spec.ondraw || null,
    }); };
    return c;
  }

  /** Shade the x intervals where flag(i) holds (rows of times t), on the plot area. */
  function shadeWhere(ctx, area, g, t, flag, color) {
    ctx.save();
    ctx.fillStyle = color;
    let start = null;
    for (let i = 0; i <= t.length; i++) {
      const on = i < t.length && flag(i);
      if (on && start === null) start = i;
      if (!on && start !== null) {
        const t1 = i < t.length ? t[i] : t[t.length - 1];
        const x0 = g.toDomXCoord(t[start]);
        const x1 = Math.max(g.toDomXCoord(t1), x0 + 1);
        ctx.fillRect(x0, area.y, x1 - x0, area.h);
        start = null;
      }
    }
    ctx.restore();
  }
  /** Vertical lines at times ts with labels at the top of the plot area. */
  function vlines(ctx, area, g, ts, color, dash, labels) {
    ctx.save();
    ctx.strokeStyle = color;
    ctx.fillStyle = '#5b6877';
    ctx.font = '10px sans-serif';
    ctx.setLineDash(dash || []);
    ts.forEach((t, i) => {
      const x = Math.round(g.toDomXCoord(t)) + 0.5;
      if (x < area.x || x > area.x + area.w) return;
      ctx.beginPath();
      ctx.moveTo(x, area.y);
      ctx.lineTo(x, area.y + area.h);
      ctx.stroke();
      if (labels && labels[i]) ctx.fillText(labels[i], x + 2, area.y + 10);
    });
    ctx.restore();
  }
  /** Horizontal lines at values vs (data units). */
  function hlines(ctx, area, g, vs, color, dash) {
    ctx.save();
    ctx.strokeStyle = color;
    ctx.setLineDash(dash || []);
    for (const v of vs) {
      const y = Math.round(g.toDomYCoord(v)) + 0.5;
      if (y < area.y || y > area.y + area.h) continue;
      ctx.beginPath();
      ctx.moveTo(area.x, y);
      ctx.lineTo(area.x + area.w, y);
      ctx.stroke();
    }
    ctx.restore();
  }

  /** Place each chart's cursor line at time t (and select that row for its legend). */
  function placeCursors(charts, t, row) {
    for (const c of charts) {
      if (!c.g) continue;
      const area = c.g.getArea();
      const x = c.g.toDomXCoord(t);
      const inside = x >= area.x && x <= area.x + area.w;
      c.cursor.style.display = inside ? 'block' : 'none';
      c.cursor.style.left = (c.plot.offsetLeft + x) + 'px';
      c.cursor.style.top = (c.plot.offsetTop + area.y) + 'px';
      c.cursor.style.height = area.h + 'px';
      c.cursorTime = t;
      if (row !== null && row !== undefined && !c.hovering) c.g.setSelection(row);
    }
  }

  /** Link the charts' zoom and hover (dygraphs' synchronizer) and keep the cursor rows in
   * the legends when the pointer leaves. */
  function link(charts, cursorRow) {
    if (charts.length > 1) {
      Dygraph.synchronize(charts.map((c) => c.g), { selection: true, zoom: true, range: false });
    }
    for (const c of charts) {
      c.plot.addEventListener('mouseenter', () => { for (const d of charts) d.hovering = true; });
      c.plot.addEventListener('mouseleave', () => {
        for (const d of charts) d.hovering = false;
        setTimeout(() => { const r = cursorRow(); if (r !== null) for (const d of charts) d.g.setSelection(r); }, 0);
      });
    }
  }

  /** Resolve when every chart has drawn and the scene has rendered once: the page is
   * interactive. Records the time since navigation start (window.auvview.readyMs). */
  function whenDrawn(charts, scene, then) {
    let left = charts.length;
    const done = () => {
      requestAnimationFrame(() => {
        if (scene) scene.render();
        if (then) then();
        api.readyMs = performance.now();
        api.ready = true;
        document.body.setAttribute('data-ready', '1');
      });
    };
    if (left === 0) { done(); return; }
    for (const c of charts) c.g.ready(() => { if (--left === 0) done(); });
  }

  function kvTable(rows) {
    return el('table', { class: 'kv' }, rows.filter((r) => r).map(([k, v, title]) =>
      el('tr', { title: title || null }, el('td', { text: k }), el('td', {}, v))));
  }

  window.addEventListener('error', (e) => { api.errors.push(String(e.message)); });

  return { data, api, el, isNum, fmt, fixed, unitOf, colormap, gradientCss, niceStep, rowAtOrBefore, nearestRow,
    Scene, sceneTools, chart, shadeWhere, vlines, hlines, placeCursors, link, whenDrawn, kvTable };
})();
