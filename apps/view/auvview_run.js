/* auvview: the page of one run (data from apps/view/auvview.py: the log's columns by name,
 * the summary, the resolved scenario's path and limits). A 3-D view of the track against the
 * path, a time slider moving the vehicle marker and the cursor of every time plot, the
 * waypoint table and the summary. */
'use strict';

(function () {
  const { data: D, api, el, isNum, fmt, fixed } = AV;
  const L = D.log;
  const t = L.t_s;
  const N = t.length;
  const S = D.summary || {};
  const SC = D.scenario;
  const root = document.getElementById('auvview');
  root.textContent = '';

  const BLUE = '#1f6feb';
  const ORANGE = '#e36209';
  const CMD = '#1d2733';
  const LIMIT = '#cf222e';
  const SAT = 'rgba(207, 34, 46, 0.13)';
  const has = (k) => Array.isArray(L[k]);
  const wrap180 = (a) => ((a + 180) % 360 + 360) % 360 - 180;

  // --- header -----------------------------------------------------------------------------
  const status = S.status || 'unknown';
  const completed = status === 'completed';
  const facts = [];
  if (isNum(S.waypoints_total)) {
    facts.push(el('span', {}, el('b', { text: `${S.waypoints_reached} of ${S.waypoints_total}` }),
      ' waypoints reached' + (S.waypoints_passed ? `, ${S.waypoints_passed} passed` : '')));
  }
  if (isNum(S.cross_track_rms_m)) {
    facts.push(el('span', {}, 'cross-track RMS ', el('b', { text: fixed(S.cross_track_rms_m, 2, 'm') }),
      `, max ${fixed(S.cross_track_max_m, 2, 'm')} (after capture)`));
  }
  facts.push(el('span', {}, el('b', { text: fixed(isNum(S.sim_time_s) ? S.sim_time_s : t[N - 1], 1, 's') }),
    ' simulated'));
  if (isNum(S.path_length_m)) facts.push(el('span', {}, 'path ', el('b', { text: fixed(S.path_length_m, 1, 'm') })));
  root.appendChild(el('header', { class: 'top' },
    el('h1', { text: D.name }),
    el('span', { class: 'badge ' + (completed ? 'ok' : 'bad'), text: status.replace(/_/g, ' ') }),
    el('span', { class: 'facts' }, S.vehicle || SC.model || ''),
    el('span', { class: 'facts' }, facts.flatMap((f, i) => (i ? [' · ', f] : [f])))));
  const dec = D.decimation;
  const interval = dec.log_interval_s;
  root.appendChild(el('p', { class: 'note' + (dec.stride > 1 ? ' warn' : '') }, dec.stride > 1
    ? `Log decimated for display: every ${dec.stride}th of ${dec.rows_logged} rows (${dec.rows_shown} shown); ` +
      'the rows at each segment switch, the row of the largest |y_e| and the last row are kept, and the ' +
      'saturation shading covers the rows left out.'
    : `All ${dec.rows_logged} log rows shown` + (isNum(interval) ? ` (one every ${fmt(interval, 3)} s).` : '.')));
  if (!D.has_scenario) {
    root.appendChild(el('p', { class: 'note warn', text: 'No scenario.json in the run folder: the path flown is not drawn.' }));
  }

  // --- layout -----------------------------------------------------------------------------
  const sceneBox = el('div', { class: 'scene-box', style: 'height: 600px' });
  const playBtn = el('button', { text: '▶ play', title: 'play / pause (space)' });
  const speedSel = el('select', { title: 'playback speed' },
    [1, 5, 10, 20, 50, 100].map((s) => el('option', { value: s, text: `${s}×`, selected: s === 20 })));
  const slider = el('input', { type: 'range', id: 'time-slider', min: t[0], max: t[N - 1], step: 'any', value: t[0],
    'aria-label': 'time' });
  const clock = el('span', { class: 'clock' });
  const readout = el('div', { class: 'card' });
  const side = el('div', { class: 'side' });
  root.appendChild(el('div', { class: 'main' },
    el('div', {}, sceneBox, el('div', { class: 'transport' }, playBtn, speedSel, clock, slider)),
    side));
  const chartsBox = el('div', { class: 'charts' });
  root.appendChild(chartsBox);

  // --- the 3-D scene ----------------------------------------------------------------------
  const wps = D.waypoints;
  const ext = { n: [Infinity, -Infinity], e: [Infinity, -Infinity], d: [0, 0] };
  const grow = (n, e, d) => {
    ext.n[0] = Math.min(ext.n[0], n); ext.n[1] = Math.max(ext.n[1], n);
    ext.e[0] = Math.min(ext.e[0], e); ext.e[1] = Math.max(ext.e[1], e);
    ext.d[1] = Math.max(ext.d[1], d);
  };
  for (let i = 0; i < N; i++) if (isNum(L.x_m[i]) && isNum(L.y_m[i])) grow(L.x_m[i], L.y_m[i], Math.max(0, L.z_m[i]));
  for (const w of wps) grow(w.ned_m[0], w.ned_m[1], Math.max(0, w.ned_m[2]));
  if (SC.seabed_depth_m > 0) ext.d[1] = Math.max(ext.d[1], SC.seabed_depth_m);
  performance.mark('auvview:layout');
  const scene = new AV.Scene(sceneBox, ext);
  scene.addWater(SC.seabed_depth_m);
  const mark = scene.size / 120; // radius of the point markers [m]

  // The track, coloured by time or by |y_e|; its shadow on the surface.
  const pts = [];
  for (let i = 0; i < N; i++) pts.push([L.x_m[i], L.y_m[i], L.z_m[i]]);
  const colors = new Float32Array(3 * N);
  const track = scene.fatLine(pts, { colors: colors, width: 3 });
  const trackPick = scene.pickable(pts);
  scene.line(pts.map((p) => [p[0], p[1], 0]), 0x8a99a8, { opacity: 0.6 }); // its shadow on the surface
  const maxYe = has('y_e_m') ? Math.max(...L.y_e_m.map((v) => (isNum(v) ? Math.abs(v) : 0)), 1e-9) : 1;
  const colorings = { time: { map: 'viridis', of: (i) => (t[i] - t[0]) / (t[N - 1] - t[0]), lo: t[0], hi: t[N - 1],
    label: 'time t [s]' } };
  if (has('y_e_m')) {
    colorings.xtrack = { map: 'inferno', of: (i) => Math.abs(L.y_e_m[i]) / maxYe, lo: 0, hi: maxYe,
      label: '|cross-track y_e| [m]' };
  }
  const legendBar = el('div', { class: 'bar' });
  const legendTicks = el('div', { class: 'ticks' });
  const legendTitle = el('div');
  function colourBy(kind) {
    const c = colorings[kind];
    for (let i = 0; i < N; i++) colors.set(AV.colormap(c.map, c.of(i)), 3 * i);
    track.geometry.setColors(colors);
    legendBar.style.background = AV.gradientCss(c.map);
    legendTitle.textContent = 'track: ' + c.label;
    legendTicks.replaceChildren(el('span', { text: fmt(c.lo, 3) }), el('span', { text: fmt((c.lo + c.hi) / 2, 3) }),
      el('span', { text: fmt(c.hi, 3) }));
    scene.requestRender();
  }

  // The path flown (the resolved scenario's waypoints), or the path field's line or orbit.
  if (wps.length >= 2) scene.fatLine(wps.map((w) => w.ned_m), { color: 0x1d2733, width: 1.5, dashed: true });
  const pf = SC.path_field;
  if (pf && pf.shape === 'line') {
    const o = pf.origin;
    scene.line([[o[0], o[1], pf.depth_m], [o[0] + pf.length_m * Math.cos(pf.course_rad),
      o[1] + pf.length_m * Math.sin(pf.course_rad), pf.depth_m]], 0x1d2733, { dashed: true });
  } else if (pf && pf.shape === 'orbit') {
    scene.circle(pf.origin[0], pf.origin[1], pf.depth_m, pf.radius_m, 0x1d2733, true);
  }
  const RESULT_COLOR = { reached: 0x1a7f37, passed: 0xbf8700, start: 0xffffff };
  for (const w of wps) {
    const [n, e, d] = w.ned_m;
    scene.ball(n, e, d, mark, RESULT_COLOR[w.result] || 0x8c959f);
    let text = `WP${w.index}`;
    if (w.index > 0) text += ` ${w.result}` + (isNum(w.closest_m) ? `, closest ${fixed(w.closest_m, 2, 'm')}` : '');
    scene.label(n, e, d, text);
    if (w.index > 0 && SC.radius_m && SC.switching === 'sphere') scene.circle(n, e, d, SC.radius_m, 0x8250df);
  }
  for (const [c, r] of SC.obstacles || []) {
    scene.ball(c[0], c[1], c[2], r, 0x8c959f, { opacity: 0.35, scaleZ: scene.vertical });
  }
  if (SC.goal) {
    scene.ball(SC.goal[0], SC.goal[1], SC.goal[2], mark * 1.6, 0xf2c12e);
    scene.label(SC.goal[0], SC.goal[1], SC.goal[2], 'planner goal');
  }
  const start = scene.ball(pts[0][0], pts[0][1], pts[0][2], mark * 1.2, 0x2da44e);
  const end = new THREE.Mesh(new THREE.BoxBufferGeometry(2 * mark, 2 * mark, 2 * mark),
    new THREE.MeshLambertMaterial({ color: 0xcf222e }));
  end.position.copy(scene.world(...pts[N - 1]));
  scene.scene.add(end);
  scene.label(...pts[0], 'start');
  const near = (p, q) => Math.hypot(p[0] - q[0], p[1] - q[1]) < scene.size / 40;
  if (!wps.some((w) => near(w.ned_m, pts[N - 1]))) scene.label(...pts[N - 1], 'end');
  void start;
  // Drop lines from the surface to the waypoints and the ends of the track, for depth.
  const drops = [];
  for (const p of wps.map((w) => w.ned_m).concat([pts[0], pts[N - 1]])) drops.push([p[0], p[1], 0], [p[0], p[1], p[2]]);
  scene.line(drops, 0x8a99a8, { segments: true });

  // The vehicle marker (not to scale): hull along local x, a red fin on top (local z, up in
  // the body when level), so heading, pitch and roll show. Its attitude is the true one.
  const hullLength = Math.max(scene.size / 18, 1.6);
  const marker = new THREE.Group();
  const hullMat = new THREE.MeshLambertMaterial({ color: 0xff8c00, emissive: 0x402000 });
  const hull = new THREE.Mesh(new THREE.CylinderBufferGeometry(hullLength / 9, hullLength / 9, hullLength * 0.8, 16),
    hullMat);
  hull.rotation.z = -Math.PI / 2;
  marker.add(hull);
  const nose = new THREE.Mesh(new THREE.ConeBufferGeometry(hullLength / 9, hullLength * 0.2, 16), hullMat);
  nose.rotation.z = -Math.PI / 2;
  nose.position.x = hullLength * 0.5;
  marker.add(nose);
  const fin = new THREE.Mesh(new THREE.BoxBufferGeometry(hullLength * 0.18, hullLength / 40, hullLength * 0.3),
    new THREE.MeshLambertMaterial({ color: 0xcf222e }));
  fin.position.set(-hullLength * 0.32, 0, hullLength * 0.2);
  marker.add(fin);
  const planes = new THREE.Mesh(new THREE.BoxBufferGeometry(hullLength * 0.18, hullLength * 0.5, hullLength / 40),
    new THREE.MeshLambertMaterial({ color: 0x57606a }));
  planes.position.set(-hullLength * 0.32, 0, 0);
  marker.add(planes);
  scene.scene.add(marker);
  const basis = new THREE.Matrix4();
  /** The marker at row i: position, and attitude from the Euler angles (ZYX, NED). */
  function placeMarker(i) {
    marker.position.copy(scene.world(L.x_m[i], L.y_m[i], L.z_m[i]));
    const r = Math.PI / 180;
    const ps = (has('psi_deg') ? L.psi_deg[i] : 0) * r;
    const th = (has('theta_deg') ? L.theta_deg[i] : 0) * r;
    const ph = (has('phi_deg') ? L.phi_deg[i] : 0) * r;
    const [cps, sps, cth, sth, cph, sph] = [Math.cos(ps), Math.sin(ps), Math.cos(th), Math.sin(th), Math.cos(ph),
      Math.sin(ph)];
    // Columns of R_nb (body to NED), each mapped to the world (east, north, up).
    const R = [[cps * cth, cps * sth * sph - sps * cph, cps * sth * cph + sps * sph],
      [sps * cth, sps * sth * sph + cps * cph, sps * sth * cph - cps * sph],
      [-sth, cth * sph, cth * cph]];
    const world = (c, s) => new THREE.Vector3(s * R[1][c], s * R[0][c], -s * R[2][c]);
    basis.makeBasis(world(0, 1), world(1, 1), world(2, -1)); // forward, starboard, body-up
    marker.quaternion.setFromRotationMatrix(basis);
    scene.requestRender();
  }

  const colourSel = el('select', { title: 'track colour', onchange: () => colourBy(colourSel.value) },
    Object.entries(colorings).map(([k, c]) => el('option', { value: k, text: 'colour: ' + c.label })));
  AV.sceneTools(scene, sceneBox, [colourSel]);
  const legendKeys = [
    el('div', { class: 'key' }, el('span', { class: 'sw', style: 'background:#1d2733' }), 'path flown (dashed)'),
    el('div', { class: 'key' }, el('span', { class: 'sw', style: 'background:#1a7f37;height:8px;width:8px;border-radius:4px' }),
      'reached', el('span', { class: 'sw', style: 'background:#bf8700;height:8px;width:8px;border-radius:4px' }), 'passed')];
  sceneBox.appendChild(el('div', { class: 'scene-legend' }, legendTitle, legendBar, legendTicks, legendKeys));
  sceneBox.appendChild(el('div', { class: 'scene-note', text:
    `grid ${fmt(scene.gridStep, 3)} m · depth ×${scene.vertical} (vertical exaggeration) · vehicle marker ` +
    `${fmt(hullLength, 2)} m long, not to scale · drag: orbit, right-drag: pan, wheel: zoom` }));
  colourBy('time');
  scene.view('3d');
  performance.mark('auvview:scene');

  // --- time plots -------------------------------------------------------------------------
  // Times of the waypoints reached or passed (from the summary), else of the segment switches.
  const switchT = [];
  const switchLabel = [];
  for (const w of wps) if (w.index > 0 && isNum(w.time_s)) { switchT.push(w.time_s); switchLabel.push(`WP${w.index}`); }
  if (!switchT.length && has('segment')) {
    for (let i = 1; i < N; i++) {
      if (L.segment[i] !== L.segment[i - 1]) { switchT.push(t[i]); switchLabel.push(`WP${L.segment[i]}`); }
    }
  }
  const rowsOf = (cols) => {
    const rows = new Array(N);
    const m = cols.length;
    for (let i = 0; i < N; i++) {
      const r = new Array(m + 1);
      r[0] = t[i];
      for (let k = 0; k < m; k++) r[k + 1] = cols[k][i];
      rows[i] = r;
    }
    return rows;
  };
  const common = (extra) => (ctx, area, g) => {
    AV.vlines(ctx, area, g, switchT, '#8c959f', [2, 3], switchLabel);
    if (extra) extra(ctx, area, g);
  };
  const specs = [];
  function add(id, title, note, unit, series, opts) {
    const use = series.filter((s) => s.values);
    if (!use.length) return;
    specs.push(Object.assign({ id: id, title: title, note: note, unit: unit, ylabel: unit ? `[${unit}]` : '',
      labels: ['t', ...use.map((s) => s.name)], rows: rowsOf(use.map((s) => s.values)),
      series: Object.fromEntries(use.map((s) => [s.name, s])) }, opts || {}, { underlay: common(opts && opts.extra) }));
  }
  const col = (k) => (has(k) ? L[k] : null);

  const capture = isNum(S.capture_time_s) ? S.capture_time_s : null;
  add('errors', 'Track errors of the active leg', 'y_e > 0 starboard of the leg, z_e > 0 below it', 'm', [
    { name: 'cross-track y_e', values: col('y_e_m'), color: BLUE },
    { name: 'vertical-track z_e', values: col('z_e_m'), color: ORANGE }], { extra: (ctx, area, g) => {
    AV.hlines(ctx, area, g, [0], '#57606a');
    if (capture !== null) AV.vlines(ctx, area, g, [capture], '#1a7f37', [5, 3], ['captured']);
  } });
  add('lyapunov', 'Lyapunov function V_e = (y_e² + z_e²)/2', 'log axis; < 1e-6 m² drawn at 1e-6', 'm²', [
    { name: 'V_e', values: col('V_e_m2'), color: LIMIT }], { logscale: true });

  // Depth, and the path's depth below the vehicle (the active leg at its horizontal projection).
  let pathDepth = null;
  if (wps.length >= 2 && has('segment')) {
    pathDepth = new Array(N);
    for (let i = 0; i < N; i++) {
      const k = Math.min(Math.max(L.segment[i], 0), wps.length - 2);
      const a = wps[k].ned_m;
      const b = wps[k + 1].ned_m;
      const dn = b[0] - a[0];
      const de = b[1] - a[1];
      const len2 = Math.max(dn * dn + de * de, 1e-12);
      const s = Math.min(1, Math.max(0, ((L.x_m[i] - a[0]) * dn + (L.y_m[i] - a[1]) * de) / len2));
      pathDepth[i] = a[2] + s * (b[2] - a[2]);
    }
  } else if (pf) {
    pathDepth = t.map(() => pf.depth_m);
  }
  const zmax = Math.max(...L.z_m.filter(isNum), ...(pathDepth || []).filter(isNum), 0);
  add('depth', 'Depth (deeper is lower)', SC.seabed_depth_m > 0 ? `seabed at ${fmt(SC.seabed_depth_m, 3)} m` : '', 'm', [
    { name: 'path depth', values: pathDepth, color: CMD, dash: true },
    { name: 'depth z', values: L.z_m, color: BLUE }],
  { valueRange: [Math.max(zmax * 1.08 + 0.5, SC.seabed_depth_m || 0), Math.min(0, ...L.z_m.filter(isNum))],
    extra: (ctx, area, g) => { if (SC.seabed_depth_m > 0) AV.hlines(ctx, area, g, [SC.seabed_depth_m], '#9c7a4f'); } });

  if (has('psi_deg')) {
    const psi = new Array(N);
    psi[0] = L.psi_deg[0];
    for (let i = 1; i < N; i++) psi[i] = psi[i - 1] + wrap180(L.psi_deg[i] - L.psi_deg[i - 1]);
    const psiD = has('psi_d_deg') ? psi.map((p, i) => p + wrap180(L.psi_d_deg[i] - p)) : null;
    add('heading', 'Heading ψ', 'unwrapped, 0 = north; the command within ±180° of it', '°', [
      { name: 'commanded ψ_d', values: psiD, color: CMD, dash: true },
      { name: 'actual ψ', values: psi, color: BLUE }]);
  }
  add('pitch', 'Pitch θ', '> 0 nose up', '°', [
    { name: 'commanded θ_d', values: col('theta_d_deg'), color: CMD, dash: true },
    { name: 'actual θ', values: col('theta_deg'), color: BLUE }]);
  add('speed', 'Surge speed u', '', 'm/s', [
    { name: 'commanded u_d', values: col('u_d_mps'), color: CMD, dash: true },
    { name: 'actual u', values: col('u_mps'), color: BLUE }]);
  add('roll', 'Roll φ', '> 0 starboard down', '°', [{ name: 'roll φ', values: col('phi_deg'), color: BLUE }]);

  function actuator(id, title, actual, command, limit, satFlag) {
    const flag = satFlag ? (i) => satFlag[i] > 0 : (i) => isNum(command[i]) && Math.abs(command[i]) >= limit * (1 - 1e-6);
    const satTime = (() => { let s = 0; for (let i = 1; i < N; i++) if (flag(i - 1)) s += t[i] - t[i - 1]; return s; })();
    add(id, title, `limits ±${fmt(limit, 3)}°; shaded: command at its limit (${fixed(satTime, 1, 's')})`, '°', [
      { name: 'commanded', values: command, color: CMD, dash: true },
      { name: 'actual', values: actual, color: BLUE }],
    { valueRange: [-1.15 * limit, 1.15 * limit], extra: (ctx, area, g) => {
      AV.shadeWhere(ctx, area, g, t, flag, SAT);
      AV.hlines(ctx, area, g, [limit, -limit], LIMIT, [6, 2, 2, 2]);
    } });
  }
  const fins = SC.model === 'torpedo' && has('delta_1_deg');
  if (fins) {
    for (let k = 1; k <= 4; k++) {
      actuator(`fin${k}`, `Fin ${k} δ${k} (${D.fin_mounts[k - 1]})`, L[`delta_${k}_deg`], L[`delta_${k}_cmd_deg`],
        k <= 2 ? SC.rudder_limit_deg : SC.stern_limit_deg, null);
    }
  } else {
    if (has('delta_r_deg')) actuator('rudder', 'Rudder δr', L.delta_r_deg, L.delta_r_cmd_deg, SC.rudder_limit_deg, col('rudder_saturated'));
    if (has('delta_s_deg')) actuator('stern', 'Stern plane δs', L.delta_s_deg, L.delta_s_cmd_deg, SC.stern_limit_deg, col('stern_plane_saturated'));
  }
  if (has('n_rpm')) {
    const sat = col('propeller_saturated');
    add('propeller', 'Propeller n', `limit ${fmt(SC.rpm_limit, 5)} rpm; shaded: the speed loop at its limit`, 'rpm', [
      { name: 'commanded', values: col('n_cmd_rpm'), color: CMD, dash: true },
      { name: 'actual', values: L.n_rpm, color: BLUE }],
    { extra: (ctx, area, g) => {
      if (sat) AV.shadeWhere(ctx, area, g, t, (i) => sat[i] > 0, SAT);
      AV.hlines(ctx, area, g, [SC.rpm_limit], LIMIT, [6, 2, 2, 2]);
    }, digits: 5 });
  }
  // Navigation: the sample fed to the tick against the truth, the fix age, health and action.
  const health = D.categories.nav_health;
  const action = D.categories.nav_action;
  /** The navigation plot's range: its values with a margin, and zero always above the bottom
   * edge (a run with perfect navigation has every value 0). */
  function navRange() {
    const vals = ['nav_error_h_m', 'nav_error_z_m', 'nav_fix_age_s'].filter(has).flatMap((k) => L[k]).filter(isNum);
    const hi = Math.max(1, ...vals);
    const lo = Math.min(0, ...vals);
    return [lo - 0.06 * (hi - lo), hi + 0.06 * (hi - lo)];
  }
  if (has('nav_error_h_m') || has('nav_fix_age_s')) {
    const bad = health ? (i) => health.names[health.codes[i]] !== 'ok' : null;
    const notUsed = action ? (i) => action.names[action.codes[i]] !== 'use' : null;
    const seen = health ? health.names.filter((n) => n !== 'ok') : [];
    add('nav', 'Navigation', (seen.length ? `shaded: health ${seen.join(', ')}` : 'health ok throughout') +
      (action && action.names.some((n) => n !== 'use') ? '; violet: not used as it is' : ''), '', [
      { name: '|nav − true| horizontal [m]', values: col('nav_error_h_m'), color: BLUE },
      { name: 'nav − true depth [m]', values: col('nav_error_z_m'), color: ORANGE },
      { name: 'fix age [s]', values: col('nav_fix_age_s'), color: '#8250df', step: true }],
    { valueRange: navRange(), ylabel: '[m], [s]', extra: (ctx, area, g) => {
      if (bad) AV.shadeWhere(ctx, area, g, t, bad, 'rgba(191, 135, 0, 0.18)');
      if (notUsed) AV.shadeWhere(ctx, area, g, t, notUsed, 'rgba(130, 80, 223, 0.12)');
    } });
  }

  let current = t[0];
  let currentRow = 0;
  let charts = [];
  let built = false; // the cursors follow a chart's zoom once every chart is there
  charts = specs.map((s) => AV.chart(chartsBox, Object.assign(s, {
    onclick: (e, x) => setTime(x),
    ondraw: () => { if (built) AV.placeCursors(charts, current, null); } })));
  for (const c of charts) c.build(); // after all their boxes are laid out
  built = true;
  performance.mark('auvview:charts');
  AV.link(charts, () => currentRow);
  root.appendChild(el('p', { class: 'hint', text: 'Plots: drag to zoom in time (all plots follow), double-click to ' +
    'zoom out, click to move the cursor there; hover for values. 3-D: hover the track for values, click it to move ' +
    'the cursor there.' }));

  // --- side panel: the cursor's values, waypoints, summary -------------------------------
  const at = el('div');
  readout.appendChild(el('h2', { text: 'At the cursor' }));
  readout.appendChild(at);
  side.appendChild(readout);
  const status_ = D.categories.status;
  function updateReadout(i) {
    const v = (k, digits, unit) => (has(k) ? fixed(L[k][i], digits, unit) : '–');
    const seg = has('segment') ? L.segment[i] : null;
    at.replaceChildren(AV.kvTable([
      ['time', fixed(t[i], 2, 's')],
      ['north x, east y', `${v('x_m', 2)}, ${v('y_m', 2, 'm')}`],
      ['depth z', v('z_m', 2, 'm')],
      ['heading ψ (command)', `${v('psi_deg', 1, '°')} (${v('psi_d_deg', 1, '°')})`],
      ['pitch θ (command)', `${v('theta_deg', 2, '°')} (${v('theta_d_deg', 2, '°')})`],
      ['roll φ', v('phi_deg', 2, '°')],
      ['surge u (command)', `${v('u_mps', 3, 'm/s')} (${v('u_d_mps', 3, 'm/s')})`],
      ['cross-track y_e', v('y_e_m', 3, 'm')],
      ['vertical-track z_e', v('z_e_m', 3, 'm')],
      seg !== null ? ['active leg', `WP${seg} → WP${seg + 1}`] : null,
      fins ? ['fins δ1..δ4', [1, 2, 3, 4].map((k) => fixed(L[`delta_${k}_deg`][i], 1)).join(', ') + ' °']
        : ['rudder, stern plane', `${v('delta_r_deg', 1)}, ${v('delta_s_deg', 1, '°')}`],
      ['propeller n', v('n_rpm', 0, 'rpm')],
      status_ ? ['guidance', status_.names[status_.codes[i]]] : null,
      health ? ['navigation', health.names[health.codes[i]] + (action ? ', ' + action.names[action.codes[i]] : '')] : null,
    ]));
  }

  const resultClass = (r) => (r === 'reached' ? 'res-reached' : r === 'passed' ? 'res-passed' : r === 'start' ? '' : 'res-missed');
  const wpRows = wps.map((w) => el('tr', { class: isNum(w.time_s) ? 'click' : '', title: isNum(w.time_s) ? 'move the cursor there' : null,
    onclick: () => { if (isNum(w.time_s)) setTime(w.time_s); } },
  el('td', { text: `WP${w.index}` }), el('td', { text: fixed(w.ned_m[0], 1) }), el('td', { text: fixed(w.ned_m[1], 1) }),
  el('td', { text: fixed(w.ned_m[2], 1) }), el('td', { class: resultClass(w.result), text: w.result }),
  el('td', { text: isNum(w.time_s) ? fixed(w.time_s, 1) : '' }), el('td', { text: isNum(w.closest_m) ? fixed(w.closest_m, 2) : '' })));
  side.appendChild(el('div', { class: 'card' }, el('h2', { text: 'Waypoints (the path flown)' }),
    wps.length ? el('div', { class: 'scroll' }, el('table', { class: 'grid' },
      el('tr', {}, ['', 'north', 'east', 'depth', 'result', 'at [s]', 'closest [m]'].map((h) => el('th', { text: h }))),
      wpRows)) : el('p', { class: 'note', text: 'no waypoints (a path field, or no scenario.json)' }),
    el('p', { class: 'note', text: `positions NED [m]; switching: ${SC.switching.replace('_', '-')}` +
      (SC.radius_m ? `, R = ${fmt(SC.radius_m, 3)} m` : '') + '; closest: approach to the waypoint before it was left' })));

  const first = ['status', 'reached', 'waypoints_reached', 'waypoints_passed', 'waypoints_total', 'worst_miss_m',
    'sim_time_s', 'path_length_m', 'captured', 'capture_time_s', 'cross_track_rms_m', 'cross_track_max_m',
    'vertical_track_rms_m', 'vertical_track_max_m', 'final_position_error_m', 'rudder_saturated_s',
    'stern_plane_saturated_s', 'propeller_saturated_s'];
  const keys = first.filter((k) => k in S).concat(Object.keys(S).filter((k) => !first.includes(k) &&
    !['waypoints', 'scenario', 'vehicle'].includes(k) && typeof S[k] !== 'object'));
  side.appendChild(el('div', { class: 'card summary' }, el('h2', { text: 'Summary (summary.json)' }), el('div', { class: 'scroll' },
    AV.kvTable(keys.map((k) => {
      const unit = AV.unitOf(k);
      const name = unit ? k.slice(0, k.lastIndexOf('_')) : k;
      const v = S[k];
      return [name.replace(/_/g, ' '), typeof v === 'number' ? fmt(v, 5, unit) : String(v)];
    })))));

  // --- the time cursor --------------------------------------------------------------------
  function setTime(x) {
    const tt = Math.min(t[N - 1], Math.max(t[0], Number(x)));
    currentRow = AV.nearestRow(t, tt);
    current = t[currentRow];
    slider.value = current;
    clock.textContent = `t = ${fixed(current, 1)} s`;
    placeMarker(currentRow);
    AV.placeCursors(charts, current, currentRow);
    updateReadout(currentRow);
  }
  slider.addEventListener('input', () => setTime(slider.value));
  scene.pick([trackPick], (h) => {
    const i = Math.min(N - 1, h.index);
    return `t ${fixed(t[i], 1)} s · depth ${fixed(L.z_m[i], 2)} m` + (has('y_e_m') ? ` · y_e ${fixed(L.y_e_m[i], 2)} m` : '');
  }, (h) => setTime(t[Math.min(N - 1, h.index)]));

  let playing = false;
  let last = null;
  function frame(now) {
    if (!playing) return;
    if (last !== null) {
      const next = current + (now - last) / 1000 * Number(speedSel.value);
      if (next >= t[N - 1]) { setTime(t[N - 1]); toggle(); return; }
      setTime(next);
      current = next; // keep the fractional time between rows
    }
    last = now;
    requestAnimationFrame(frame);
  }
  function toggle() {
    playing = !playing;
    playBtn.textContent = playing ? '❚❚ pause' : '▶ play';
    if (playing) {
      if (current >= t[N - 1]) setTime(t[0]);
      last = null;
      requestAnimationFrame(frame);
    }
  }
  playBtn.addEventListener('click', toggle);
  document.addEventListener('keydown', (e) => {
    if (e.code === 'Space' && e.target.tagName !== 'INPUT' && e.target.tagName !== 'SELECT') { e.preventDefault(); toggle(); }
  });

  root.appendChild(el('footer', {}, `Made by auvview from ${D.source} (log.csv, summary.json` +
    (D.has_scenario ? ', scenario.json' : '') + `). Libraries: three.js r${THREE.REVISION}, dygraphs ${Dygraph.VERSION}. ` +
    'Frames: NED, depth positive down; angles in degrees.'));

  // For the console and the browser test.
  Object.assign(api, {
    kind: 'run',
    setTime: setTime,
    time: () => current,
    row: () => currentRow,
    marker: () => ({ world: marker.position.toArray(), ned: scene.ned(marker.position) }),
    frame: { n0: scene.n0, e0: scene.e0, vertical: scene.vertical },
    charts: () => charts.map((c) => ({ id: c.spec.id, colors: Object.values(c.spec.series).map((x) => x.color),
      cursorLeft: parseFloat(c.cursor.style.left) - c.plot.offsetLeft,
      cursorShown: c.cursor.style.display !== 'none', area: c.g.getArea(), xRange: c.g.xAxisRange(),
      rect: c.plot.getBoundingClientRect().toJSON() })),
    canvas: () => scene.renderer.domElement.getBoundingClientRect().toJSON(),
    canvasPng: () => { scene.render(); return scene.renderer.domElement.toDataURL('image/png'); },
    sceneScreen: (n, e, d) => scene.screen(scene.world(n, e, d)),
  });
  setTime(t[0]);
  AV.whenDrawn(charts, scene, () => AV.placeCursors(charts, current, currentRow));
})();
