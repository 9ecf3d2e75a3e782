(function () {
  'use strict';
  const D = JSON.parse(document.getElementById('td-data').textContent);
  const main = document.getElementById('td-main');
  const nav = document.getElementById('td-nav');
  const plots = [];
  const UM = 1e6;  // m -> um
  const KN = 1e-3;  // N -> kN
  const PROBLEM_SECTIONS = ['rotor.', 'supports.', 'magnetic_bearings.', 'backup_bearings.',
    'axial_backup_bearings.', 'loads.', 'drop.', 'simulation.', 'metrics.', 'speed_rpm'];
  const WHIRL_COLORS = {forward: '#1f77b4', backward: '#d62728', mixed: '#7f7f7f'};
  const KIND_COLORS = {axial: '#2ca02c', torsional: '#9467bd'};

  // ---------------------------------------------------------------- DOM helpers
  function el(tag, attrs, ...children) {
    const e = document.createElement(tag);
    for (const [k, v] of Object.entries(attrs || {})) {
      if (k === 'class') e.className = v;
      else if (k === 'text') e.textContent = v;
      else e.setAttribute(k, v);
    }
    for (const c of children) e.append(c instanceof Node ? c : document.createTextNode(String(c)));
    return e;
  }
  function section(id, title, intro) {
    const s = el('section', {id: id});
    s.append(el('h2', {text: title}));
    if (intro) s.append(el('p', {class: 'td-note', text: intro}));
    main.append(s);
    nav.append(el('a', {href: '#' + id, text: title}));
    return s;
  }
  function sub(parent, title, intro) {
    const s = el('div', {class: 'td-sub'});
    s.append(el('h3', {text: title}));
    if (intro) s.append(el('p', {class: 'td-note', text: intro}));
    parent.append(s);
    return s;
  }
  function grid(parent) {
    const g = el('div', {class: 'td-grid'});
    parent.append(g);
    return g;
  }
  function note(parent, text) { parent.append(el('p', {class: 'td-note', text: text})); }
  function fmt(v, p) {
    if (v === null || v === undefined) return '\u2014';
    if (typeof v === 'boolean') return v ? 'true' : 'false';
    if (typeof v !== 'number') return typeof v === 'object' ? JSON.stringify(v) : String(v);
    if (!isFinite(v)) return String(v);
    if (v === 0) return '0';
    if (Number.isInteger(v) && Math.abs(v) < 1e9) return String(v);
    const a = Math.abs(v);
    if (a >= 1e-3 && a < 1e6) return String(Number(v.toPrecision(p || 5)));
    return v.toExponential((p || 5) - 1).replace(/\.?0+e/, 'e');
  }
  function table(parent, headers, rows, cls) {
    const t = el('table', {class: 'td-table' + (cls ? ' ' + cls : '')});
    const thead = el('thead');
    const hr = el('tr');
    for (const h of headers) hr.append(el('th', {text: h}));
    thead.append(hr);
    t.append(thead);
    const tb = el('tbody');
    for (const r of rows) {
      const tr = el('tr');
      for (const c of r) tr.append(el('td', {text: typeof c === 'string' ? c : fmt(c)}));
      tb.append(tr);
    }
    t.append(tb);
    parent.append(t);
    return t;
  }
  function details(parent, summary, text) {
    const d = el('details');
    d.append(el('summary', {text: summary}));
    d.append(el('pre', {text: text}));
    parent.append(d);
  }
  function isNum(v) { return typeof v === 'number' && isFinite(v); }
  function scaled(a, s) { return a.map((v) => (v === null ? null : v * s)); }

  // Queues a plot; all are drawn at the end (one failing plot does not stop the others).
  function plot(parent, traces, layout, opts) {
    opts = opts || {};
    const d = el('div', {class: 'td-plot'});
    d.style.height = (opts.height || 360) + 'px';
    if (opts.width) d.style.width = opts.width + 'px';
    parent.append(d);
    plots.push({div: d, traces: traces, layout: layout});
    return d;
  }
  function baseLayout(layout) {
    const l = Object.assign({
      margin: {l: 64, r: 24, t: 44, b: 48},
      font: {size: 12},
      legend: {orientation: 'h', y: -0.22},
      paper_bgcolor: '#ffffff',
      plot_bgcolor: '#fbfbfc',
    }, layout);
    if (typeof l.title === 'string') l.title = {text: l.title, font: {size: 14}};
    for (const ax of ['xaxis', 'yaxis', 'yaxis2']) {
      if (!l[ax]) continue;
      if (typeof l[ax].title === 'string') l[ax].title = {text: l[ax].title};
      if (l[ax].automargin === undefined) l[ax].automargin = true;
    }
    return l;
  }
  function axisTitle(t) { return {title: {text: t}, automargin: true}; }

  // ---------------------------------------------------------------- header
  const model = D.model || null;
  const S = D.simulation || null;
  const summary = S && S.summary ? S.summary : null;
  const name = (model && model.name) || D.dir_name || D.dir;
  document.getElementById('td-title').textContent = 'touchdown report \u2014 ' + name;
  document.title = 'touchdown report \u2014 ' + name;
  const hdr = document.getElementById('td-meta');
  hdr.textContent = 'directory ' + D.dir + ' \u00b7 contents: ' + (D.kinds || []).join(', ') +
      ' \u00b7 files: ' + (D.files || []).join(', ') + ' \u00b7 plotly.js ' + D.plotly_version;

  // ---------------------------------------------------------------- banners
  // A failed run, a truncated record, files from different problems: said first, in red.
  const banners = [];
  if (summary && summary.status === 'failed')
    banners.push(['td-banner-failed', 'This run FAILED: ' + (summary.message || 'no reason given') +
        (isNum(summary.end_time) ? ' (at t = ' + fmt(summary.end_time) + ' s)' : '') +
        '. Its metrics cover the record up to that time only.']);
  for (const w of D.warnings || []) {
    if (summary && summary.status === 'failed' && /^the run failed/.test(w)) continue;
    banners.push([/truncated/.test(w) ? 'td-banner-truncated' : 'td-banner-warning', w]);
  }
  if (banners.length) {
    const box = el('div', {id: 'td-banners'});
    for (const [cls, text] of banners) box.append(el('div', {class: 'td-banner ' + cls, text: text}));
    main.append(box);
  }

  // ---------------------------------------------------------------- simulation
  const dropTime = summary && isNum(summary.drop_time) ? summary.drop_time : null;
  function dropMarks() {
    if (dropTime === null) return {shapes: [], annotations: []};
    return {
      shapes: [{type: 'line', xref: 'x', yref: 'paper', x0: dropTime, x1: dropTime, y0: 0, y1: 1,
        line: {dash: 'dash', color: '#999', width: 1}}],
      annotations: [{x: dropTime, y: 1, xref: 'x', yref: 'paper', text: 'drop', showarrow: false,
        xanchor: 'left', yanchor: 'top', font: {size: 10, color: '#777'}}],
    };
  }

  function summarySection(parent) {
    const s = summary;
    const rows = [];
    const add = (label, v, unit) => { if (v !== undefined) rows.push([label, fmt(v), unit || '']); };
    add('status', s.status);
    add('message', s.message);
    add('drop time', s.drop_time, 's');
    add('end time', s.end_time, 's');
    add('Vval max', s.vval_max, '1/s');
    add('stop time', s.stop_time, 's');
    if (isNum(s.speed_final)) {
      add('final speed', s.speed_final, 'rad/s');
      add('final speed', s.speed_final * 60 / (2 * Math.PI), 'rpm');
    }
    add('samples', s.samples);
    add('integrator steps', s.steps);
    add('wall time', s.wall_time, 's');
    const t = sub(parent, 'Summary', 'From summary.json (docs/outputs.md).');
    table(t, ['quantity', 'value', 'unit'], rows);
    const comps = new Set();
    for (const k of ['vval', 'first_contact_time', 'peak_force', 'whirl'])
      for (const c of Object.keys(s[k] || {})) comps.add(c);
    if (comps.size) {
      const crow = [];
      for (const c of comps) {
        const w = (s.whirl || {})[c] || {};
        crow.push([c, fmt((s.vval || {})[c]), fmt((s.first_contact_time || {})[c]),
          fmt((s.peak_force || {})[c]), fmt(w.contact_fraction), fmt(w.frequency_hz)]);
      }
      table(t, ['component', 'Vval whole record (1/s)', 'first contact (s)', 'peak force (N)',
        'contact fraction', 'whirl frequency (Hz, + forward)'], crow);
    }
    if (s.energy && typeof s.energy === 'object') {
      table(t, ['energy account', 'value (J)'],
          Object.entries(s.energy).map(([k, v]) => [k, fmt(v)]));
    }
    const known = new Set(['status', 'message', 'drop_time', 'end_time', 'vval_max', 'stop_time',
      'speed_final', 'samples', 'steps', 'wall_time', 'vval', 'first_contact_time', 'peak_force',
      'whirl', 'energy', 'vval_windows']);
    const other = Object.entries(s).filter(([k]) => !known.has(k));
    if (other.length) table(t, ['other', 'value'], other.map(([k, v]) => [k, fmt(v)]));
  }

  function rotorSketch(parent, M) {
    const shaft = M.shaft || [];
    const L = M.length || (shaft.length ? shaft[shaft.length - 1].z1 : 1);
    const segs = [];
    for (const e of shaft) {
      const last = segs[segs.length - 1];
      if (last && last.od === e.od && last.id === e.id && Math.abs(last.z1 - e.z0) < 1e-12)
        last.z1 = e.z1;
      else segs.push(Object.assign({}, e));
    }
    const rAt = (z) => {
      let r = 0;
      for (const s of segs) if (z >= s.z0 - 1e-9 && z <= s.z1 + 1e-9) r = Math.max(r, s.od / 2);
      return r || (segs.length ? segs[0].od / 2 : 0.05);
    };
    const shapes = [];
    let Y = 0;
    for (const s of segs) {
      shapes.push({type: 'rect', x0: s.z0, x1: s.z1, y0: -s.od / 2, y1: s.od / 2,
        fillcolor: '#c9ced6', line: {color: '#8a929e', width: 1}, layer: 'below'});
      if (s.id > 0)
        shapes.push({type: 'rect', x0: s.z0, x1: s.z1, y0: -s.id / 2, y1: s.id / 2,
          fillcolor: '#eef0f3', line: {width: 0}, layer: 'below'});
      Y = Math.max(Y, s.od / 2);
    }
    const rect = (z0, z1, y0, y1, color, mirror) => {
      shapes.push({type: 'rect', x0: z0, x1: z1, y0: y0, y1: y1, fillcolor: color, opacity: 0.85,
        line: {width: 0}});
      if (mirror)
        shapes.push({type: 'rect', x0: z0, x1: z1, y0: -y1, y1: -y0, fillcolor: color,
          opacity: 0.85, line: {width: 0}});
      Y = Math.max(Y, Math.abs(y1), Math.abs(y0));
    };
    const comps = Object.entries(M.components || {}).sort((a, b) => a[1].at - b[1].at);
    const styles = {
      disk: ['disk', '#4c78a8', 'square'], bb: ['radial backup bearing', '#f58518', 'circle'],
      abb: ['axial backup bearing', '#e45756', 'diamond'],
      amb_radial: ['radial AMB', '#b279a2', 'square'], amb_axial: ['axial AMB', '#9d755d', 'square'],
      support: ['support', '#54a24b', 'triangle-up'], unbalance: ['unbalance', '#222222', 'star'],
    };
    const describe = (n, c) => {
      const parts = [n + ' (' + c.type + (c.bb_type ? ', ' + c.bb_type : '') + ')',
        'at ' + fmt(c.at) + ' m, node ' + c.node];
      if (c.clearance !== undefined) parts.push('clearance ' + fmt(c.clearance * UM) + ' \u00b5m');
      if (c.journal_radius !== undefined) parts.push('journal radius ' + fmt(c.journal_radius) + ' m');
      if (c.radius !== undefined) parts.push('R_ABB ' + fmt(c.radius) + ' m');
      if (c.airgap !== undefined) parts.push('airgap ' + fmt(c.airgap * UM) + ' \u00b5m');
      if (c.pads !== undefined)
        parts.push(c.pads ? c.pads + ' pads' : (c.ring_model === 'distributed' ? 'distributed ring' : 'ring'));
      if (c.mass !== undefined) parts.push('mass ' + fmt(c.mass) + ' kg, Ip ' + fmt(c.Ip) + ' kg m\u00b2');
      return parts.join('<br>');
    };
    for (const [, c] of comps) {
      const z = c.at, r = rAt(z);
      if (c.type === 'disk') {
        const rd = c.mass > 0 && c.Ip > 0 ? Math.sqrt(2 * c.Ip / c.mass) : 1.6 * r;
        rect(z - 0.006 * L, z + 0.006 * L, -Math.max(rd, r * 1.05), Math.max(rd, r * 1.05), '#4c78a8', false);
      } else if (c.type === 'bb') {
        const rj = c.journal_radius || r;
        rect(z - 0.012 * L, z + 0.012 * L, rj * 1.05, rj * 1.45, '#f58518', true);
      } else if (c.type === 'amb_radial') {
        rect(z - 0.035 * L, z + 0.035 * L, r * 1.08, r * 1.6, '#b279a2', true);
      } else if (c.type === 'amb_axial') {
        rect(z + 0.01 * L, z + 0.03 * L, r * 1.1, r * 2.0, '#9d755d', true);
      } else if (c.type === 'abb') {
        const R = c.radius || r * 1.2;
        const dz = c.side === '-z' ? 0.004 * L : -0.004 * L;
        shapes.push({type: 'line', x0: z + dz, x1: z + dz, y0: R * 0.7, y1: R * 1.05,
          line: {color: '#e45756', width: 4}});
        shapes.push({type: 'line', x0: z + dz, x1: z + dz, y0: -R * 0.7, y1: -R * 1.05,
          line: {color: '#e45756', width: 4}});
        Y = Math.max(Y, R * 1.05);
      }
    }
    const levels = 3;
    const traces = [];
    const byKind = {};
    comps.forEach(([n, c], i) => {
      const k = c.type in styles ? c.type : 'other';
      (byKind[k] = byKind[k] || []).push([n, c, i]);
    });
    for (const [k, list] of Object.entries(byKind)) {
      const st = styles[k] || [k, '#555', 'circle'];
      traces.push({type: 'scatter', mode: 'markers+text', name: st[0],
        x: list.map(([, c]) => c.at), y: list.map(([, , i]) => Y * (1.3 + 0.32 * (i % levels))),
        text: list.map(([n]) => n), textposition: 'top center', textfont: {size: 10},
        hovertext: list.map(([n, c]) => describe(n, c)), hoverinfo: 'text',
        marker: {color: st[1], symbol: st[2], size: 8}});
    }
    if (M.node_z)
      traces.push({type: 'scatter', mode: 'markers', name: 'FE nodes', x: M.node_z,
        y: M.node_z.map(() => 0), marker: {size: 3, color: '#666'},
        hovertext: M.node_z.map((z, i) => 'node ' + i + ' at ' + fmt(z) + ' m'), hoverinfo: 'text'});
    plot(parent, traces, baseLayout({
      title: 'Rotor layout: ' + (M.name || '') + ' \u2014 ' + fmt(M.mass) + ' kg, ' + fmt(L) +
          ' m, ' + (M.nodes || '?') + ' nodes (radial scale exaggerated; disks by sqrt(2 Ip/m))',
      shapes: shapes, showlegend: true, hovermode: 'closest',
      xaxis: axisTitle('axial position z (m)'),
      yaxis: Object.assign(axisTitle('radius (m)'), {range: [-Y * 1.15, Y * (1.3 + 0.32 * levels + 0.25)],
        zeroline: false}),
    }), {height: 420});
    table(parent, ['component', 'type', 'at (m)', 'node', 'details'], comps.map(([n, c]) => {
      const extra = Object.entries(c).filter(([k]) => !['type', 'at', 'node'].includes(k))
          .map(([k, v]) => k + ' ' + fmt(v)).join(', ');
      return [n, c.type, fmt(c.at), fmt(c.node), extra];
    }));
  }

  function orbits(parent) {
    const names = Object.keys(S.orbits || {});
    if (!names.length) return;
    const s = sub(parent, 'Orbits per time window',
        'Rotor centre relative to the BB housing centre (<BB>.x, <BB>.y) inside the clearance ' +
        'circle (model.json), one plot per time window after the drop. Each plot draws ' +
        'consecutive samples only (the first ones of its window, at full resolution), so every ' +
        'line is a path the rotor travelled. The centre goes beyond the circle by the contact ' +
        'deflection.');
    for (const bb of names) {
      const wins = (S.orbits[bb] || {}).windows || [];
      if (!wins.length) continue;
      const comp = model && model.components ? model.components[bb] : null;
      const c = comp && isNum(comp.clearance) ? comp.clearance * UM : null;
      let R = c || 0;
      const data = wins.map((w) => {
        const X = w.x.map((v) => (v === null ? null : v * UM));
        const Y = w.y.map((v) => (v === null ? null : v * UM));
        for (let i = 0; i < X.length; ++i)
          if (X[i] !== null && Y[i] !== null) R = Math.max(R, Math.hypot(X[i], Y[i]));
        return {w: w, X: X, Y: Y};
      });
      R = R * 1.15 || 1;
      const shapes = c ? [{type: 'circle', xref: 'x', yref: 'y', x0: -c, x1: c, y0: -c, y1: c,
        line: {color: '#f58518', width: 2, dash: 'dot'}}] : [];
      const g = grid(sub(s, bb + (c ? ' \u2014 clearance ' + fmt(c, 4) + ' \u00b5m'
          : ' (clearance unknown: no model.json)')));
      for (const {w, X, Y} of data) {
        const part = w.t1 < w.window_end ? ' (first ' + fmt(w.t1 - w.t0, 3) + ' s of the window ' +
            'up to ' + fmt(w.window_end) + ' s)' : '';
        plot(g, [{type: 'scatter', mode: 'lines', name: bb, x: X, y: Y,
          line: {color: '#1f77b4', width: 1}}], baseLayout({
          title: bb + ', t = ' + fmt(w.t0) + '\u2013' + fmt(w.t1) + ' s' + part,
          shapes: shapes, hovermode: 'closest', showlegend: false,
          xaxis: Object.assign(axisTitle('x (\u00b5m)'), {range: [-R, R], constrain: 'domain'}),
          yaxis: Object.assign(axisTitle('y (\u00b5m)'), {range: [-R, R], scaleanchor: 'x', scaleratio: 1}),
        }), {height: 380});
      }
    }
  }

  function timeHistories(parent) {
    const ch = S.channels || {};
    const all = Object.keys(ch);
    const used = new Set();
    const bbs = Object.keys(S.orbits || {});
    const take = (pred) => all.filter((n) => !used.has(n) && pred(n));
    const groups = [];
    const bbDisp = take((n) => bbs.some((b) => n === b + '.x' || n === b + '.y'));
    bbDisp.forEach((n) => used.add(n));
    groups.push(['Rotor centre at the backup bearings', bbDisp, UM, '\u00b5m']);
    const pads = take((n) => /\.pad\d+\.force$/.test(n));
    pads.forEach((n) => used.add(n));
    const forces = take((n) => /\.force$/.test(n));
    forces.forEach((n) => used.add(n));
    groups.push(['Contact forces', forces, KN, 'kN']);
    groups.push(['ABB pad forces', pads, KN, 'kN']);
    const ambDisp = take((n) => /\.(x|y)$/.test(n));
    ambDisp.forEach((n) => used.add(n));
    groups.push(['Rotor at the magnetic bearings', ambDisp, UM, '\u00b5m']);
    const axial = take((n) => /\.z$/.test(n));
    axial.forEach((n) => used.add(n));
    const tilt = take((n) => /\.tilt$/.test(n));
    tilt.forEach((n) => used.add(n));
    const speeds = take((n) => n === 'rotor.speed' || /speed/.test(n));
    speeds.forEach((n) => used.add(n));
    const rest = take(() => true);
    const s = sub(parent, 'Time histories',
        'Each trace shows at most about ' + (S.max_points || 4000) + ' of the ' + S.samples +
        ' samples: per bucket the minimum and maximum are kept, so peaks survive decimation.');
    const mk = (n, scale, axis) => ({type: 'scatter', mode: 'lines', name: n, x: ch[n].t,
      y: scaled(ch[n].y, scale), line: {width: 1.2}, yaxis: axis || 'y'});
    for (const [title, names, scale, unit] of groups) {
      if (!names.length) continue;
      const m = dropMarks();
      plot(s, names.map((n) => mk(n, scale)), baseLayout({title: title, hovermode: 'x',
        shapes: m.shapes, annotations: m.annotations,
        xaxis: axisTitle('time (s)'), yaxis: axisTitle(unit)}));
    }
    if (axial.length || tilt.length) {
      const m = dropMarks();
      const traces = axial.map((n) => mk(n, UM)).concat(tilt.map((n) => mk(n, 1e3, 'y2')));
      plot(s, traces, baseLayout({title: 'Axial position and tilt', hovermode: 'x',
        shapes: m.shapes, annotations: m.annotations, xaxis: axisTitle('time (s)'),
        yaxis: axisTitle('axial position (\u00b5m, + toward the ABB face)'),
        yaxis2: Object.assign(axisTitle('tilt (mrad)'), {overlaying: 'y', side: 'right', showgrid: false}),
        margin: {l: 64, r: 64, t: 44, b: 48}}));
    }
    if (speeds.length) {
      const m = dropMarks();
      plot(s, speeds.map((n) => mk(n, 1)), baseLayout({title: 'Spin speed and inner race speed',
        hovermode: 'x', shapes: m.shapes, annotations: m.annotations,
        xaxis: axisTitle('time (s)'), yaxis: axisTitle('rad/s')}));
    }
    // Run-down: the same channels against the rotor speed (rpm), for long spin-downs where a
    // time axis shows a solid band.
    const withRpm = groups.filter(([, names]) => names.length && ch[names[0]].rpm);
    if (withRpm.length) {
      const r = sub(parent, 'Run-down against speed',
          'The traces above plotted against the rotor speed (rotor.speed in rpm, at the same ' +
          'samples); the speed falls from right to left as the rotor runs down.');
      for (const [title, names, scale, unit] of withRpm)
        plot(r, names.map((n) => ({type: 'scatter', mode: 'lines', name: n, x: ch[n].rpm,
          y: scaled(ch[n].y, scale), line: {width: 1.2}})), baseLayout({title: title +
          ' against speed', hovermode: 'closest', xaxis: axisTitle('rotor speed (rpm)'),
          yaxis: axisTitle(unit)}));
    }
    for (const n of rest) {
      const m = dropMarks();
      plot(s, [mk(n, 1)], baseLayout({title: n, hovermode: 'x', shapes: m.shapes,
        annotations: m.annotations, xaxis: axisTitle('time (s)'), yaxis: axisTitle(n)}),
      {height: 280});
    }
  }

  function vvalWindows(parent) {
    const W = summary.vval_windows || {};
    const s = sub(parent, 'Vval', 'Seed eqs. (8)\u2013(9): path length of the rotor centre ' +
        'per clearance and second, per window of metrics.window after the drop.');
    const names = Object.keys(W);
    const any = names.some((b) => (W[b] || []).length);
    if (any) {
      plot(s, names.map((b) => ({type: 'bar', name: b,
        x: W[b].map((w) => (w.t_start + w.t_end) / 2), y: W[b].map((w) => w.vval),
        text: W[b].map((w) => fmt(w.t_start) + '\u2013' + fmt(w.t_end) + ' s'), textposition: 'none',
        hovertemplate: '%{fullData.name} %{text}: %{y:.4g} 1/s<extra></extra>'})),
      baseLayout({title: 'Vval per window', barmode: 'group', xaxis: axisTitle('window centre (s)'),
        yaxis: axisTitle('Vval (1/s)')}));
    }
    const whole = summary.vval || {};
    if (Object.keys(whole).length) {
      if (!any) note(s, 'No complete window: the record after the drop is shorter than ' +
          'metrics.window; the whole-record Vval is shown.');
      plot(s, [{type: 'bar', name: 'whole record', x: Object.keys(whole), y: Object.values(whole),
        marker: {color: '#4c78a8'}}], baseLayout({title: 'Vval over the whole record after the drop',
        xaxis: axisTitle('backup bearing'), yaxis: axisTitle('Vval (1/s)'), showlegend: false}),
      {height: 300});
    }
  }

  if (S) {
    const s = section('simulation', 'Rotor drop simulation');
    if (summary) summarySection(s);
    if (model) rotorSketch(sub(s, 'Rotor and components', 'From model.json.'), model);
    else note(s, 'No model.json in this directory (written by simulate since the report ' +
        'command exists): no rotor sketch and no clearance circles.');
    if (S.truncated)
      note(s, 'timeseries.csv is TRUNCATED: the run was stopped while writing it; the plots show ' +
          'its ' + (S.samples || 0) + ' complete samples.');
    if (S.channels) {
      orbits(s);
      timeHistories(s);
    } else note(s, S.truncated ? 'timeseries.csv holds no complete line.'
        : 'No timeseries.csv: no orbits and time histories.');
    if (summary) vvalWindows(s);
  } else if (model) {
    rotorSketch(section('rotor', 'Rotor and components'), model);
  }

  // ---------------------------------------------------------------- modes
  function campbell(parent, Mo) {
    const C = Mo.campbell || {speeds_rpm: Mo.speeds_rpm, modes: Mo.modes};
    const sp = C.speeds_rpm || [];
    if (sp.length < 2) { note(parent, 'Fewer than two speeds: no Campbell diagram.'); return; }
    const series = {};
    // Degenerate lateral pairs at standstill are "mixed": for tracking, the lower of a pair of
    // (nearly) equal frequencies continues as backward and the upper as forward.
    const trackKeys = (list) => {
      const keys = list.map((m) => (m.kind === 'lateral' ? m.whirl : m.kind));
      for (let i = 0; i + 1 < list.length; ++i) {
        const a = list[i], b = list[i + 1];
        if (keys[i] === 'mixed' && keys[i + 1] === 'mixed' && b.kind === 'lateral' &&
            Math.abs(b.frequency_hz - a.frequency_hz) <= 1e-3 * Math.abs(b.frequency_hz)) {
          keys[i] = 'backward';
          keys[i + 1] = 'forward';
          ++i;
        }
      }
      return keys;
    };
    sp.forEach((rpm, i) => {
      const rank = {};
      const list = C.modes[i] || [];
      const keys = trackKeys(list);
      for (const [j, m] of list.entries()) {
        const key = keys[j];
        rank[key] = (rank[key] || 0) + 1;
        const id = key + ' ' + rank[key];
        const s = series[id] = series[id] || {key: key, x: [], y: [], t: []};
        s.x.push(rpm);
        s.y.push(m.frequency_hz);
        s.t.push(m.kind + ', ' + m.whirl + ', log dec ' + fmt(m.log_dec, 3));
      }
    });
    const traces = [];
    const shown = new Set();
    let fmax = 0;
    for (const s of Object.values(series)) {
      const color = WHIRL_COLORS[s.key] || KIND_COLORS[s.key] || '#555';
      traces.push({type: 'scatter', mode: 'lines+markers', name: s.key, legendgroup: s.key,
        showlegend: !shown.has(s.key), x: s.x, y: s.y, text: s.t,
        hovertemplate: '%{x:.0f} rpm, %{y:.4g} Hz<br>%{text}<extra></extra>',
        line: {color: color, width: 1.5}, marker: {color: color, size: 4}});
      shown.add(s.key);
      fmax = Math.max(fmax, ...s.y.filter(isNum));
    }
    const smax = Math.max(...sp);
    traces.push({type: 'scatter', mode: 'lines', name: '1x (rpm/60)', x: [0, smax], y: [0, smax / 60],
      line: {color: '#000', dash: 'dash', width: 1.5}});
    const crit = Mo.critical_speeds || (Mo.critical_speeds_rpm || []).map((r) => ({speed_rpm: r}));
    if (crit.length)
      traces.push({type: 'scatter', mode: 'markers+text', name: 'critical speeds',
        x: crit.map((c) => c.speed_rpm), y: crit.map((c) => c.speed_rpm / 60),
        text: crit.map((c) => fmt(c.speed_rpm, 4) + ' rpm'),
        textposition: crit.map((c, i) => (i % 2 ? 'bottom right' : 'top left')),
        marker: {symbol: 'diamond', size: 10, color: '#ff7f0e', line: {color: '#000', width: 1}}});
    const shapes = [], annotations = [];
    if (C.operating_speed_rpm > 0) {
      shapes.push({type: 'line', x0: C.operating_speed_rpm, x1: C.operating_speed_rpm, yref: 'paper',
        y0: 0, y1: 1, line: {color: '#2ca02c', dash: 'dot', width: 1.5}});
      annotations.push({x: C.operating_speed_rpm, y: 1, yref: 'paper', text: 'operating speed',
        showarrow: false, xanchor: 'right', yanchor: 'top', font: {size: 10, color: '#2ca02c'}});
    }
    plot(parent, traces, baseLayout({title: 'Campbell diagram (damped frequencies)',
      hovermode: 'closest', shapes: shapes, annotations: annotations,
      xaxis: Object.assign(axisTitle('spin speed (rpm)'), {range: [0, smax]}),
      yaxis: Object.assign(axisTitle('frequency (Hz)'), {range: [0, Math.max(fmax, smax / 60) * 1.05]})}),
    {height: 520});
  }
  if (D.modes) {
    const Mo = D.modes;
    const s = section('modes', 'Modes and Campbell diagram',
        'From modes.json (modes -o DIR): damped modes on the supports and the magnetic ' +
        'bearings (backup bearings out of contact); critical speeds are 1x crossings.');
    campbell(s, Mo);
    const crit = Mo.critical_speeds || (Mo.critical_speeds_rpm || []).map((r) => ({speed_rpm: r}));
    if (crit.length)
      table(s, ['critical speed (rpm)', 'whirl'], crit.map((c) => [fmt(c.speed_rpm), c.whirl || '']));
    const sp = Mo.speeds_rpm || [];
    if (sp.length) {
      const n = Math.max(...(Mo.modes || []).map((r) => r.length), 0);
      const head = ['#'];
      for (const r of sp) head.push(fmt(r) + ' rpm: f (Hz)', 'log dec', 'whirl / kind');
      const rows = [];
      for (let i = 0; i < n; ++i) {
        const row = [String(i + 1)];
        sp.forEach((r, j) => {
          const m = (Mo.modes[j] || [])[i];
          row.push(m ? fmt(m.frequency_hz) : '', m ? fmt(m.log_dec, 3) : '',
              m ? (m.kind === 'lateral' ? m.whirl : m.kind) : '');
        });
        rows.push(row);
      }
      table(s, head, rows);
    }
  }

  // ---------------------------------------------------------------- tables (sweep, history)
  function columns(T) {
    const cols = {};
    for (const c of T.columns) cols[c.name] = c;
    return cols;
  }
  function isVariable(name) {
    return PROBLEM_SECTIONS.some((p) => name === p || name.startsWith(p));
  }
  function tableDetails(parent, title, T) {
    const head = T.columns.map((c) => c.name);
    const rows = [];
    for (let i = 0; i < T.rows; ++i) rows.push(T.columns.map((c) => (c.numeric ? fmt(c.values[i]) : String(c.values[i]))));
    const d = el('details');
    d.append(el('summary', {text: title + ' (' + T.rows + ' rows)'}));
    table(d, head, rows);
    parent.append(d);
  }
  const INDEX_NAMES = /^(index|point|id|evaluation|eval|iteration|iter|run|n)$/i;
  function logAxis(values) {
    const v = values.filter(isNum);
    return v.length > 1 && v.every((x) => x > 0) && Math.max(...v) / Math.min(...v) > 100;
  }

  if (D.sweep) {
    const T = D.sweep;
    const cols = columns(T);
    const s = section('sweep', 'Sweep', 'From sweep.csv: one row per grid point (variables, then ' +
        'metrics); one curve per scenario and per value of the other variables.');
    const numeric = T.columns.filter((c) => c.numeric && !INDEX_NAMES.test(c.name));
    let vars = numeric.filter((c) => isVariable(c.name));
    if (!vars.length && numeric.length) vars = [numeric[0]];
    const metrics = numeric.filter((c) => !vars.includes(c));
    const scen = cols.scenario && !cols.scenario.numeric ? cols.scenario : null;
    if (!vars.length || !metrics.length) note(s, 'sweep.csv has no numeric variable and metric columns to plot.');
    else {
      const x = vars[0];
      const groups = {};
      for (let i = 0; i < T.rows; ++i) {
        const key = [scen ? scen.values[i] : null].concat(vars.slice(1).map((v) => v.name + ' = ' + fmt(v.values[i])))
            .filter((k) => k !== null && k !== '').join(', ') || 'all';
        (groups[key] = groups[key] || []).push(i);
      }
      const g = grid(s);
      for (const m of metrics) {
        const traces = Object.entries(groups).map(([key, idx]) => {
          idx = idx.slice().sort((a, b) => x.values[a] - x.values[b]);
          return {type: 'scatter', mode: 'lines+markers', name: key,
            x: idx.map((i) => x.values[i]), y: idx.map((i) => m.values[i])};
        });
        plot(g, traces, baseLayout({title: m.name, hovermode: 'closest',
          showlegend: traces.length > 1,
          xaxis: Object.assign(axisTitle(x.name), logAxis(x.values) ? {type: 'log'} : {}),
          yaxis: axisTitle(m.name)}), {height: 340});
      }
    }
    tableDetails(s, 'sweep.csv', T);
  }

  // ---------------------------------------------------------------- optimization
  const R = D.result || null;
  if ((D.kinds || []).includes('optimization')) {
    const s = section('optimization', 'Optimization', 'From history.csv (one row per evaluation), ' +
        'result.json and best.yaml.');
    const H = D.history;
    let best = null;
    if (H) {
      const cols = columns(H);
      const evalCol = H.columns.find((c) => c.numeric && INDEX_NAMES.test(c.name));
      const ev = evalCol ? evalCol.values : H.columns[0].values.map((_, i) => i + 1);
      const numeric = H.columns.filter((c) => c.numeric && c !== evalCol);
      const vars = numeric.filter((c) => isVariable(c.name) ||
          (R && R.best && Object.prototype.hasOwnProperty.call(R.best, c.name)));
      const obj = cols.objective || cols.cost || cols.f ||
          (R && R.objective_metric && cols[R.objective_metric]) ||
          numeric.find((c) => !vars.includes(c));
      const status = H.columns.find((c) => !c.numeric && /^(status|result|state)$/i.test(c.name));
      const feasible = cols.feasible;
      const failed = (i) => status && !/^(ok|success|completed|converged|)$/i.test(String(status.values[i]));
      const okRow = (i) => !failed(i) && isNum(obj.values[i]) &&
          (!feasible || feasible.values[i] === 1 || feasible.values[i] === true || feasible.values[i] === 'true');
      if (obj) {
        const bx = [], by = [];
        let b = Infinity;
        for (let i = 0; i < H.rows; ++i) {
          if (okRow(i) && obj.values[i] < b) { b = obj.values[i]; best = i; }
          if (isFinite(b)) { bx.push(ev[i]); by.push(b); }
        }
        const finite = obj.values.filter(isNum);
        const floor = finite.length ? Math.min(...finite) : 0;  // where failed runs without a value show
        const okIdx = [], badIdx = [];
        for (let i = 0; i < H.rows; ++i) (okRow(i) ? okIdx : badIdx).push(i);
        const traces = [{type: 'scatter', mode: 'markers', name: 'evaluation',
          x: okIdx.map((i) => ev[i]), y: okIdx.map((i) => obj.values[i]), marker: {size: 5, color: '#1f77b4'}},
        {type: 'scatter', mode: 'lines', name: 'best so far', x: bx, y: by, line: {shape: 'hv', color: '#d62728', width: 2}}];
        if (badIdx.length)
          traces.push({type: 'scatter', mode: 'markers', name: 'failed / infeasible',
            x: badIdx.map((i) => ev[i]), y: badIdx.map((i) => (isNum(obj.values[i]) ? obj.values[i] : floor)),
            text: badIdx.map((i) => (status ? String(status.values[i]) : 'infeasible')),
            marker: {symbol: 'x', size: 7, color: '#ff7f0e'}});
        plot(s, traces, baseLayout({title: 'Convergence: ' + obj.name, hovermode: 'closest',
          xaxis: axisTitle(evalCol ? evalCol.name : 'evaluation'),
          yaxis: Object.assign(axisTitle(obj.name), logAxis(obj.values) ? {type: 'log'} : {})}), {height: 400});
      }
      const others = numeric.filter((c) => c !== obj);
      if (others.length) {
        const g = grid(sub(s, 'Variables and other metrics per evaluation'));
        for (const c of others) {
          const traces = [{type: 'scatter', mode: 'lines+markers', name: c.name, x: ev, y: c.values,
            marker: {size: 4}, line: {width: 1}}];
          if (best !== null)
            traces.push({type: 'scatter', mode: 'markers', name: 'best', x: [ev[best]], y: [c.values[best]],
              marker: {size: 10, color: '#d62728', symbol: 'star'}});
          plot(g, traces, baseLayout({title: c.name, showlegend: false, hovermode: 'closest',
            xaxis: axisTitle(evalCol ? evalCol.name : 'evaluation'),
            yaxis: Object.assign(axisTitle(c.name), logAxis(c.values) ? {type: 'log'} : {})}), {height: 300});
        }
      }
      // Best design vs the start (first evaluation).
      const names = R && R.best ? Object.keys(R.best) : vars.map((c) => c.name);
      const rows = names.map((n) => {
        const start = cols[n] && H.rows ? cols[n].values[0] : null;
        const b = R && R.best && n in R.best ? R.best[n] : (best !== null && cols[n] ? cols[n].values[best] : null);
        const ch = isNum(start) && isNum(b) && start !== 0 ? fmt(100 * (b - start) / Math.abs(start), 3) + ' %' : '';
        return [n, fmt(start), fmt(b), ch];
      });
      if (obj) {
        const b = R && isNum(R.objective) ? R.objective : (best !== null ? obj.values[best] : null);
        const st = H.rows ? obj.values[0] : null;
        rows.push(['objective (' + obj.name + ')', fmt(st), fmt(b),
          isNum(st) && isNum(b) && st !== 0 ? fmt(100 * (b - st) / Math.abs(st), 3) + ' %' : '']);
      }
      table(sub(s, 'Best design vs the start'), ['', 'start (first evaluation)', 'best', 'change'], rows);
      tableDetails(s, 'history.csv', H);
    } else if (R && R.best) {
      table(sub(s, 'Best design'), ['variable', 'best'], Object.entries(R.best).map(([k, v]) => [k, fmt(v)]));
    }
    if (R && R.best) {
      const rows = [];
      for (const k of ['objective', 'nlopt_result', 'evaluations', 'failed_evaluations'])
        if (k in R) rows.push([k, fmt(R[k])]);
      for (const [k, v] of Object.entries(R.constraints || {})) rows.push(['constraint ' + k, fmt(v)]);
      if (rows.length) table(sub(s, 'Result'), ['', 'value'], rows);
    }
    if (D.best_yaml) details(s, 'best.yaml', D.best_yaml);
  }

  // ---------------------------------------------------------------- identification
  function baseChannel(n) {
    return n.replace(/(^|[._:])(measured|meas|fitted|fit|model|simulated|sim)(?=$|[._:])/gi, '')
        .replace(/^[._:]+|[._:]+$/g, '') || n;
  }
  if ((D.kinds || []).includes('identification')) {
    const s = section('identification', 'Identification', 'From result.json (parameters with ' +
        'standard errors from the covariance) and fit.csv (measured and fitted channels).');
    if (R && R.parameters) {
      const rows = Object.entries(R.parameters).map(([k, p]) => {
        const rel = isNum(p.std_error) && isNum(p.value) && p.value !== 0 ?
          fmt(100 * p.std_error / Math.abs(p.value), 3) + ' %' : '';
        const ci = isNum(p.std_error) && isNum(p.value) ?
          fmt(p.value - 1.96 * p.std_error) + ' \u2026 ' + fmt(p.value + 1.96 * p.std_error) : '';
        return [k, fmt(p.initial), fmt(p.value), fmt(p.std_error), rel, ci];
      });
      table(sub(s, 'Parameters'), ['parameter', 'initial', 'identified', 'std error',
        'rel. std error', '95 % interval (\u00b11.96\u03c3)'], rows);
      const info = [];
      for (const k of ['cost', 'termination', 'message']) if (k in R) info.push([k, fmt(R[k])]);
      for (const [k, v] of Object.entries(R.rms || {})) info.push(['rms ' + k, fmt(v)]);
      if (info.length) table(s, ['', 'value'], info);
      if (Array.isArray(R.correlation) && R.correlation.length) {
        const names = Object.keys(R.parameters);
        const labels = R.correlation.map((_, i) => names[i] || 'p' + (i + 1));
        plot(s, [{type: 'heatmap', z: R.correlation, x: labels, y: labels, zmin: -1, zmax: 1,
          colorscale: 'RdBu', reversescale: true, texttemplate: '%{z:.2f}'}],
        baseLayout({title: 'Parameter correlation', xaxis: {automargin: true},
          yaxis: {automargin: true, autorange: 'reversed'}}), {height: 300 + 40 * labels.length});
      }
    }
    if (D.fit && D.fit.channels) {
      const ch = D.fit.channels;
      const groups = {};
      for (const n of Object.keys(ch)) (groups[baseChannel(n)] = groups[baseChannel(n)] || []).push(n);
      const g = grid(sub(s, 'Measured vs fitted', 'fit.csv, decimated like the time histories.'));
      for (const [base, names] of Object.entries(groups)) {
        names.sort((a, b) => (/(measured|meas)/i.test(b) ? 1 : 0) - (/(measured|meas)/i.test(a) ? 1 : 0));
        plot(g, names.map((n) => {
          const measured = /(measured|meas)/i.test(n);
          return {type: 'scatter', mode: 'lines', name: n, x: ch[n].t, y: ch[n].y,
            line: {width: measured ? 1 : 1.8, color: measured ? '#888' : undefined,
              dash: measured ? 'solid' : 'solid'}};
        }), baseLayout({title: base, hovermode: 'x', xaxis: axisTitle(D.fit.time),
          yaxis: axisTitle(base)}), {height: 320});
      }
    } else if (D.fit && D.fit.table) {
      tableDetails(s, 'fit.csv', D.fit.table);
    }
  }
  if (R) details(main, 'result.json', JSON.stringify(R, null, 2));

  // ---------------------------------------------------------------- draw
  const config = {displaylogo: false, responsive: true,
    modeBarButtonsToRemove: ['select2d', 'lasso2d']};
  const status = document.getElementById('td-status');
  const pending = [];
  if (typeof Plotly === 'undefined') {
    window.tdReportError('plotly.js did not load');
  } else {
    for (const p of plots) {
      try {
        const r = Plotly.newPlot(p.div, p.traces, p.layout, config);
        pending.push(Promise.resolve(r).catch((e) => window.tdReportError('plot failed: ' + e)));
      } catch (e) {
        window.tdReportError('plot "' + ((p.layout.title || {}).text || '') + '" failed: ' + e);
      }
    }
  }
  function finish() {
    const rendered = plots.filter((p) => p.div.querySelector('.main-svg')).length;
    status.setAttribute('data-plots', String(plots.length));
    status.setAttribute('data-rendered', String(rendered));
    status.setAttribute('data-state', 'done');
    status.textContent = rendered + ' of ' + plots.length + ' plots rendered' +
        (window.tdErrors.length ? ', ' + window.tdErrors.length + ' error(s)' : '');
  }
  finish();  // synchronous state first (plotly draws SVG plots synchronously) ...
  Promise.all(pending).then(finish);  // ... updated once every plot promise settled
})();
