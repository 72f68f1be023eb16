/* auvview: the page of a Monte-Carlo campaign (data from apps/view/auvview.py: kpi.csv by
 * column name, summary.json, campaign.json, the decimated tracks of tracks.csv and the
 * resolved scenario's path). Every run's track overlaid in 3-D (failed runs in red), KPI
 * histograms, a scatter of any two KPIs, and the figures of the run picked (click a track, a
 * point, a row). */
'use strict';

(function () {
  const { data: D, api, el, isNum, fmt, fixed } = AV;
  const K = D.kpi;
  const runs = K.run;
  const R = runs.length;
  const S = D.summary || {};
  const M = D.manifest || {};
  const labels = D.kpi_labels;
  const root = document.getElementById('auvview');
  root.textContent = '';
  const BLUE = '#1f6feb';
  const RED = '#cf222e';
  const reached = K.reached.map((v) => v === 1);
  const nReached = reached.filter((v) => v).length;
  const indexOfRun = new Map(runs.map((r, i) => [r, i]));

  // --- header -----------------------------------------------------------------------------
  const statuses = {};
  K.status.forEach((s) => { statuses[s] = (statuses[s] || 0) + 1; });
  const cfg = M.config || {};
  const v = cfg.variation || {};
  const vary = [];
  if (v.position_m) vary.push(`start ±${fmt(v.position_m, 3)} m north/east`);
  if (v.depth_m) vary.push(`±${fmt(v.depth_m, 3)} m depth`);
  if (v.heading_rad) vary.push(`heading ±${fmt(v.heading_rad * 180 / Math.PI, 3)}°`);
  if (v.current_speed_max_mps) vary.push(`current ${fmt(v.current_speed_min_mps, 3)}–${fmt(v.current_speed_max_mps, 3)} m/s`);
  if (v.current_direction_rad) vary.push(`direction ±${fmt(v.current_direction_rad * 180 / Math.PI, 3)}°`);
  root.appendChild(el('header', { class: 'top' },
    el('h1', { text: D.name + ' — campaign' }),
    el('span', { class: 'badge ' + (nReached === R ? 'ok' : 'bad'), text: `${nReached} of ${R} reached` }),
    el('span', { class: 'facts' }, Object.entries(statuses).map(([s, n]) => `${s.replace(/_/g, ' ')} ${n}`).join(' · ')),
    el('span', { class: 'facts' }, `seed ${M.seed !== undefined ? M.seed : cfg.seed}` + (vary.length ? ' · ' + vary.join(', ') : '') +
      (M.overrides && M.overrides.length ? ' · --set ' + M.overrides.join(' ') : ''))));
  root.appendChild(el('p', { class: 'note' + (D.has_tracks ? '' : ' warn') }, D.has_tracks
    ? `Tracks from tracks.csv: one sample every ${fmt(D.track_interval_s, 3)} s of simulated time (and the last), ` +
      'decimated by auvcampaign as each run flew.'
    : 'No tracks.csv in the campaign folder: the campaign kept no tracks, so none are drawn.'));

  // --- layout -----------------------------------------------------------------------------
  const sceneBox = el('div', { class: 'scene-box', style: 'height: 560px' });
  const side = el('div', { class: 'side' });
  const runCharts = el('div', { class: 'charts' });
  root.appendChild(el('div', { class: 'main' }, el('div', {}, sceneBox, runCharts), side));
  const histBox = el('div', { class: 'hist-grid' });
  const scatterBox = el('div');
  root.appendChild(el('h2', { style: 'margin-top:12px', text: 'KPI histograms (stacked: reached, failed)' }));
  root.appendChild(histBox);
  root.appendChild(scatterBox);

  // --- 3-D: every track ------------------------------------------------------------------
  const tracks = D.tracks || {};
  const ext = { n: [Infinity, -Infinity], e: [Infinity, -Infinity], d: [0, 1] };
  const grow = (n, e, d) => {
    if (!isNum(n) || !isNum(e)) return;
    ext.n[0] = Math.min(ext.n[0], n); ext.n[1] = Math.max(ext.n[1], n);
    ext.e[0] = Math.min(ext.e[0], e); ext.e[1] = Math.max(ext.e[1], e);
    ext.d[1] = Math.max(ext.d[1], isNum(d) ? d : 0);
  };
  for (const tr of Object.values(tracks)) for (let i = 0; i < tr.t_s.length; i++) grow(tr.x_m[i], tr.y_m[i], tr.z_m[i]);
  for (const p of D.path) grow(p[0], p[1], p[2]);
  if (!isFinite(ext.n[0])) { ext.n = [-50, 50]; ext.e = [-50, 50]; }
  const SC = D.scenario;
  const scene = new AV.Scene(sceneBox, ext);
  scene.addWater(SC.seabed_depth_m);
  if (D.path.length >= 2) scene.fatLine(D.path, { color: 0x1d2733, width: 2, dashed: true });
  D.path.forEach((p, k) => { scene.ball(p[0], p[1], p[2], scene.size / 150, 0xffffff); scene.label(p[0], p[1], p[2], `WP${k}`); });
  for (const [c, r] of SC.obstacles || []) scene.ball(c[0], c[1], c[2], r, 0x8c959f, { opacity: 0.35, scaleZ: scene.vertical });
  if (SC.goal) scene.ball(SC.goal[0], SC.goal[1], SC.goal[2], scene.size / 90, 0xf2c12e);

  // All tracks as two sets of segments (reached, failed), and one pickable twin with the run
  // of each segment.
  const segs = { ok: [], bad: [] };
  const pickPts = [];
  const pickRun = [];
  for (const [run, tr] of Object.entries(tracks)) {
    const i = indexOfRun.get(Number(run));
    const list = reached[i] ? segs.ok : segs.bad;
    for (let k = 1; k < tr.t_s.length; k++) {
      const a = [tr.x_m[k - 1], tr.y_m[k - 1], tr.z_m[k - 1]];
      const b = [tr.x_m[k], tr.y_m[k], tr.z_m[k]];
      list.push(a, b);
      pickPts.push(a, b);
      pickRun.push(Number(run));
    }
  }
  if (segs.ok.length) scene.fatLine(segs.ok, { color: 0x1f6feb, width: 1.2, segments: true, opacity: 0.55 });
  if (segs.bad.length) scene.fatLine(segs.bad, { color: 0xcf222e, width: 1.5, segments: true });
  const pick = pickPts.length ? scene.pickable(pickPts) : null;
  let selected = null;
  let selLine = null;
  AV.sceneTools(scene, sceneBox, []);
  sceneBox.appendChild(el('div', { class: 'scene-legend' },
    el('div', { class: 'key' }, el('span', { class: 'sw', style: 'background:#1f6feb' }), `reached (${nReached})`),
    el('div', { class: 'key' }, el('span', { class: 'sw', style: 'background:#cf222e' }), `failed (${R - nReached})`),
    el('div', { class: 'key' }, el('span', { class: 'sw', style: 'background:#ff8c00;height:4px' }), 'run picked'),
    el('div', { class: 'key' }, el('span', { class: 'sw', style: 'background:#1d2733' }), 'path (dashed)')));
  sceneBox.appendChild(el('div', { class: 'scene-note', text:
    `grid ${fmt(scene.gridStep, 3)} m · depth ×${scene.vertical} · click a track to pick its run` }));
  scene.view('3d');

  // --- the run picked ---------------------------------------------------------------------
  const runCard = el('div', { class: 'card' });
  side.appendChild(runCard);
  const failed = runs.filter((r, i) => !reached[i]);
  const failedCard = el('div', { class: 'card' }, el('h2', { text: `Failed runs (${failed.length})` }));
  if (failed.length) {
    failedCard.appendChild(el('div', { class: 'scroll', style: 'max-height:170px' }, el('table', { class: 'grid' },
      el('tr', {}, ['run', 'status', 'final error [m]'].map((h) => el('th', { text: h }))),
      failed.map((r) => {
        const i = indexOfRun.get(r);
        return el('tr', { class: 'click', 'data-run': r, onclick: () => select(r) }, el('td', { text: String(r) }),
          el('td', { text: K.status[i] }), el('td', { text: fixed(K.final_position_error_m[i], 2) }));
      }))));
  } else {
    failedCard.appendChild(el('p', { class: 'note', text: 'none' }));
  }
  side.appendChild(failedCard);
  const picker = el('input', { type: 'number', min: Math.min(...runs), max: Math.max(...runs), step: 1, value: runs[0],
    style: 'width:90px' });
  picker.addEventListener('change', () => { if (indexOfRun.has(Number(picker.value))) select(Number(picker.value)); });
  side.appendChild(el('div', { class: 'card' }, el('h2', { text: 'Pick a run' }), 'run ', picker,
    el('p', { class: 'note', text: 'or click a track in 3-D or a point of the scatter' })));
  const sumKeys = ['runs', 'reached', 'success_rate'];
  side.appendChild(el('div', { class: 'card' }, el('h2', { text: 'Summary (summary.json)' }), AV.kvTable(
    sumKeys.filter((k) => k in S).map((k) => [k.replace(/_/g, ' '), fmt(S[k], 4)]).concat(
      ['time_s', 'cross_track_rms_m', 'final_position_error_m'].filter((k) => S[k] && isNum(S[k].p50)).map((k) =>
        [`${labels[k] || k}: p50 / p95`, `${fmt(S[k].p50, 4)} / ${fmt(S[k].p95, 4)}`])))));

  const kpiOrder = ['status', 'reached', 'waypoints_reached', 'waypoints_passed', 'worst_miss_m', 'time_s',
    'cross_track_rms_m', 'cross_track_max_m', 'final_position_error_m', 'rudder_saturated_s',
    'stern_plane_saturated_s', 'propeller_saturated_s', 'north_offset_m', 'east_offset_m', 'depth_offset_m',
    'heading_offset_deg', 'current_speed_mps', 'current_direction_deg'];
  const figs = [];
  function select(run) {
    const i = indexOfRun.get(run);
    if (i === undefined) return;
    selected = run;
    picker.value = run;
    for (const tr of failedCard.querySelectorAll('tr[data-run]')) tr.classList.toggle('sel', Number(tr.dataset.run) === run);
    const page = D.run_pages[String(run)];
    runCard.replaceChildren(el('h2', { text: `Run ${run}` },
      el('span', { class: 'badge ' + (reached[i] ? 'ok' : 'bad'), style: 'margin-left:6px', text: K.status[i] })),
    AV.kvTable(kpiOrder.filter((k) => k in K && k !== 'status').map((k) => [labels[k] || k.replace(/_/g, ' '),
      k === 'reached' ? (K[k][i] === 1 ? 'yes' : 'no') : fmt(K[k][i], 5)]).concat(
      K.seed ? [['run seed', K.seed[i]]] : [])),
    page ? el('p', {}, el('a', { href: page, text: 'open its run page' })) :
      el('p', { class: 'note', text: 'The campaign kept no log of this run; its figures below are drawn from its track.' }));
    if (selLine) { scene.scene.remove(selLine); selLine = null; }
    const tr = tracks[String(run)];
    if (tr) {
      selLine = scene.fatLine(tr.t_s.map((_, k) => [tr.x_m[k], tr.y_m[k], tr.z_m[k]]), { color: 0xff8c00, width: 2.5 });
      selLine.material.depthTest = false; // over the other runs' tracks, which it shares most of its way with
      selLine.renderOrder = 10;
      const rows = tr.t_s.map((t, k) => [t, tr.z_m[k], tr.y_e_m ? tr.y_e_m[k] : null]);
      figs[0].g.updateOptions({ file: rows.map((r) => [r[0], r[1]]) });
      if (figs[1]) figs[1].g.updateOptions({ file: rows.map((r) => [r[0], r[2]]) });
    }
    scene.requestRender();
    for (const c of scatters) c.g.updateOptions({});
    api.selected = run;
  }

  // The picked run's figures, from its track: depth and cross-track error against time.
  const anyTrack = Object.values(tracks)[0];
  if (anyTrack) {
    const blank = [[0, null], [1, null]];
    figs.push(AV.chart(runCharts, { id: 'run-depth', title: 'Depth of the run picked', unit: 'm', ylabel: '[m]',
      labels: ['t', 'depth z'], rows: blank, series: { 'depth z': { color: '#ff8c00' } },
      valueRange: [Math.max(ext.d[1] * 1.1, 1), 0] }));
    if (anyTrack.y_e_m) {
      figs.push(AV.chart(runCharts, { id: 'run-xtrack', title: 'Cross-track error of the run picked', unit: 'm',
        ylabel: '[m]', labels: ['t', 'y_e'], rows: blank, series: { y_e: { color: '#ff8c00' } } }));
    }
  }

  // --- KPI histograms ---------------------------------------------------------------------
  const numericKpis = Object.keys(K).filter((k) => k !== 'run' && k !== 'status' && k !== 'reached' && k !== 'seed' &&
    k !== 'sim_seed' && K[k].some(isNum));
  const histKpis = ['time_s', 'cross_track_rms_m', 'cross_track_max_m', 'final_position_error_m', 'worst_miss_m',
    'rudder_saturated_s', 'stern_plane_saturated_s', 'propeller_saturated_s'].filter((k) => numericKpis.includes(k));
  const hists = histKpis.map((k) => {
    const vals = K[k].map((x, i) => [x, reached[i]]).filter(([x]) => isNum(x));
    let lo = Math.min(...vals.map((p) => p[0]));
    let hi = Math.max(...vals.map((p) => p[0]));
    if (!(hi > lo)) { // every run alike (e.g. no saturation at all): one bin about the value
      const half = Math.max(Math.abs(lo) * 0.05, 0.5);
      lo -= half;
      hi += half;
    }
    const bins = Math.min(40, Math.max(5, Math.round(Math.sqrt(vals.length))));
    const w = (hi - lo) / bins;
    const ok = new Array(bins + 1).fill(0);
    const bad = new Array(bins + 1).fill(0);
    for (const [x, r] of vals) { const b = Math.min(bins - 1, Math.floor((x - lo) / w)); (r ? ok : bad)[b]++; }
    const rows = [];
    for (let b = 0; b <= bins; b++) rows.push([lo + b * w, ok[b], bad[b]]);
    const miss = K[k].length - vals.length;
    return AV.chart(histBox, { id: 'hist-' + k, title: labels[k] || k, note: miss ? `${miss} runs without a value` : '',
      ylabel: 'runs', labels: [labels[k] || k, 'reached', 'failed'], rows: rows, includeZero: true,
      series: { reached: { color: BLUE, step: true }, failed: { color: RED, step: true } },
      xFormatter: (x) => `${fmt(x, 4)} – ${fmt(x + w, 4)}`, digits: 6, stacked: true });
  });

  // --- scatter of any two KPIs ------------------------------------------------------------
  const xs = el('select');
  const ys = el('select');
  for (const k of numericKpis) {
    xs.appendChild(el('option', { value: k, text: labels[k] || k, selected: k === (numericKpis.includes('north_offset_m') ? 'north_offset_m' : numericKpis[0]) }));
    ys.appendChild(el('option', { value: k, text: labels[k] || k, selected: k === (numericKpis.includes('cross_track_max_m') ? 'cross_track_max_m' : numericKpis[1]) }));
  }
  scatterBox.appendChild(el('h2', { style: 'margin-top:12px', text: 'Scatter of two KPIs (click a point to pick its run)' }));
  scatterBox.appendChild(el('div', { class: 'controls' }, 'x ', xs, ' y ', ys));
  const scatterWrap = el('div', { class: 'charts', style: 'grid-template-columns: 1fr' });
  scatterBox.appendChild(scatterWrap);
  let order = [];
  function scatterRows() {
    const kx = xs.value;
    const ky = ys.value;
    order = [];
    for (let i = 0; i < R; i++) if (isNum(K[kx][i]) && isNum(K[ky][i])) order.push(i);
    order.sort((a, b) => K[kx][a] - K[kx][b]);
    return order.map((i) => [K[kx][i], reached[i] ? K[ky][i] : null, reached[i] ? null : K[ky][i]]);
  }
  const scatters = [];
  const initial = scatterRows();
  scatters.push(AV.chart(scatterWrap, { id: 'scatter', title: '', labels: ['x', 'reached', 'failed'],
    rows: initial.length ? initial : [[0, null, null]],
    series: { reached: { color: BLUE }, failed: { color: RED } }, digits: 5,
    xFormatter: (x) => fmt(x, 5), scatter: true,
    underlay: (ctx, area, g) => {
      if (selected === null) return;
      const i = indexOfRun.get(selected);
      const x = K[xs.value][i];
      const y = K[ys.value][i];
      if (!isNum(x) || !isNum(y)) return;
      ctx.save();
      ctx.strokeStyle = '#ff8c00';
      ctx.lineWidth = 2.5;
      ctx.beginPath();
      ctx.arc(g.toDomXCoord(x), g.toDomYCoord(y), 7, 0, 2 * Math.PI);
      ctx.stroke();
      ctx.restore();
    },
    onpoint: (e, p) => { const i = order[p.idx]; if (i !== undefined) select(runs[i]); } }));
  const rescatter = () => {
    const rows = scatterRows();
    scatters[0].g.updateOptions({ file: rows.length ? rows : [[0, null, null]], xlabel: labels[xs.value] || xs.value,
      ylabel: labels[ys.value] || ys.value });
  };
  xs.addEventListener('change', rescatter);
  ys.addEventListener('change', rescatter);

  const all = figs.concat(hists, scatters);
  for (const c of all) c.build();
  rescatter();
  if (figs.length > 1) Dygraph.synchronize(figs.map((c) => c.g), { selection: true, zoom: true, range: false });
  if (pick) {
    scene.pick([pick], (h) => {
      const run = pickRun[Math.floor(h.index / 2)];
      const i = indexOfRun.get(run);
      return `run ${run} · ${K.status[i]}`;
    }, (h) => select(pickRun[Math.floor(h.index / 2)]));
  }
  root.appendChild(el('footer', {}, `Made by auvview from ${D.source} (campaign.json, kpi.csv, summary.json` +
    (D.has_tracks ? ', tracks.csv' : '') + `). Libraries: three.js r${THREE.REVISION}, dygraphs ${Dygraph.VERSION}.`));

  Object.assign(api, {
    kind: 'campaign',
    select: select,
    selected: null,
    charts: () => all.map((c) => ({ id: c.spec.id, area: c.g.getArea(), rect: c.plot.getBoundingClientRect().toJSON() })),
    canvas: () => scene.renderer.domElement.getBoundingClientRect().toJSON(),
    sceneScreen: (n, e, d) => scene.screen(scene.world(n, e, d)),
    failed: failed,
    /** Run `run`'s point in the scatter: its KPIs and its position in the plot's box [px]. */
    kpiOf: (run) => {
      const i = indexOfRun.get(run);
      const x = K[xs.value][i];
      const y = K[ys.value][i];
      return { x: x, y: y, px: scatters[0].g.toDomCoords(x, y) };
    },
  });
  select(failed.length ? failed[0] : runs[0]);
  AV.whenDrawn(all, scene, null);
})();
