// deixis HTML report: charts (Vega-Lite through vega-embed), the pair panel and
// the episode drill-down. All data comes from the JSON block #deixis-data;
// names in it are plain text and are only ever placed with textContent or as
// Vega data (never as HTML). When every chart has drawn, <body> gets
// data-rendered="true" (data-rendered="error" if one failed).
(function () {
  'use strict';
  const DATA = JSON.parse(document.getElementById('deixis-data').textContent);
  const pending = [];
  const OPTS = { renderer: 'svg', actions: { export: true, source: false, compiled: false, editor: false } };
  const SETS = { domain: DATA.sets, range: DATA.set_colours };
  const OUTCOMES = {
    domain: ['reached', 'missed_goal', 'collision', 'target_lost', 'stuck', 'timeout', 'no_visible_landmark', 'no_plan',
      'budget_exhausted', 'unreachable', 'error', 'crashed'],
    range: ['#54a24b', '#f2cf5b', '#e45756', '#b279a2', '#9d755d', '#ff9da6', '#c7c7c7', '#9e9e9e', '#e8b84a', '#dedede',
      '#222222', '#555555'],
  };
  const CONFIG = { font: 'system-ui, "DejaVu Sans", sans-serif', view: { stroke: null }, axis: { labelFontSize: 11 } };

  function el(tag, attrs, text) {
    const e = document.createElement(tag);
    for (const [k, v] of Object.entries(attrs || {})) e.setAttribute(k, v);
    if (text !== undefined) e.textContent = text;
    return e;
  }

  function embed(target, spec) {
    const node = typeof target === 'string' ? document.getElementById(target) : target;
    if (!node) return Promise.resolve();
    spec.config = Object.assign({}, CONFIG, spec.config || {});
    const p = vegaEmbed(node, spec, OPTS).catch(function (err) {
      node.classList.add('chart-error');
      node.textContent = 'This chart could not be drawn: ' + err;
      throw err;
    });
    pending.push(p);
    return p;
  }

  const pct = { format: '.0%' };
  const envCount = DATA.environments.length;

  // ---------- summary ----------
  function summaryChart() {
    const values = DATA.coverage.filter(function (r) { return r.value !== null; });
    if (!values.length) return;
    const spec = {
      data: { values: values },
      transform: [],
      facet: { column: { field: 'metric', type: 'nominal', sort: ['existence', 'coverage', 'success of found plans', 'success rate'],
        title: null, header: { labelFontSize: 13, labelFontWeight: 'bold' } } },
      spec: {
        width: 230,
        height: Math.max(60, envCount * DATA.sets.length * 13 + 10),
        layer: [
          { mark: { type: 'rule', strokeWidth: 7, opacity: 0.3 },
            encoding: { x: { field: 'value', type: 'quantitative' }, x2: { field: 'high' } } },
          { mark: { type: 'rule', strokeWidth: 2 },
            encoding: { x: { field: 'lo', type: 'quantitative' }, x2: { field: 'hi' } } },
          { mark: { type: 'point', filled: true, size: 60 },
            encoding: { x: { field: 'value', type: 'quantitative' } } },
        ],
        encoding: {
          y: { field: 'env', type: 'nominal', title: null, sort: DATA.environments },
          yOffset: { field: 'set', type: 'nominal', sort: DATA.sets },
          color: { field: 'set', type: 'nominal', scale: SETS, title: 'primitive set', sort: DATA.sets },
          tooltip: [{ field: 'env' }, { field: 'set' }, { field: 'metric' }, { field: 'value', format: '.1%' },
            { field: 'lo', title: '95% low', format: '.1%' }, { field: 'hi', title: '95% high', format: '.1%' },
            { field: 'n', title: 'out of' }, { field: 'high', title: 'coverage high', format: '.1%' }],
        },
      },
      resolve: { scale: { x: 'shared' } },
    };
    spec.spec.layer[1].encoding.x.scale = { domain: [0, 1] };
    spec.spec.layer[1].encoding.x.axis = Object.assign({ title: '95% interval' }, pct);
    spec.spec.layer[0].encoding.x.axis = Object.assign({ title: null }, pct);
    spec.spec.layer[2].encoding.x.axis = Object.assign({ title: null }, pct);
    if (DATA.swept) {
      spec.params = [{ name: 'point', value: 0, bind: { input: 'select', options: DATA.sweep_labels.map(function (_, i) { return i; }),
        labels: DATA.sweep_labels, name: 'sweep point ' } }];
      spec.transform.push({ filter: 'datum.sweep == point' });
    }
    embed('chart-summary', spec);
  }

  // ---------- catalog question ----------
  function neededChart() {
    if (!DATA.needed.length) return;
    const domain = DATA.sets.concat(['not covered', 'unknown (budget exhausted)', 'unreachable']);
    const range = DATA.set_colours.concat(['#f3a59f', '#f6d27a', '#dedede']);
    embed('chart-needed', {
      title: { text: 'Pairs by the first primitive set that covers them', anchor: 'start', fontSize: 13 },
      data: { values: DATA.needed },
      mark: 'bar',
      width: 420,
      height: Math.max(40, envCount * 22),
      encoding: {
        y: { field: 'env', type: 'nominal', title: null, sort: DATA.environments },
        x: { field: 'pairs', type: 'quantitative', aggregate: 'sum', title: 'start-goal pairs', axis: { tickMinStep: 1, format: 'd' } },
        color: { field: 'first_set', type: 'nominal', scale: { domain: domain, range: range }, title: 'first covering set', sort: domain },
        order: { field: 'order', type: 'quantitative' },
        tooltip: [{ field: 'env' }, { field: 'first_set', title: 'first covering set' }, { field: 'pairs', aggregate: 'sum', title: 'pairs' }],
      },
      transform: [{ calculate: 'indexof(' + JSON.stringify(domain) + ', datum.first_set)', as: 'order' }],
    });
  }

  function primitivesChart() {
    if (!DATA.primitive_use.length) return;
    embed('chart-primitives', {
      title: { text: 'Commands by primitive in the plans of covered pairs', anchor: 'start', fontSize: 13 },
      data: { values: DATA.primitive_use },
      mark: 'bar',
      width: { step: 16 },
      height: 180,
      encoding: {
        x: { field: 'primitive', type: 'nominal', title: null, axis: { labelAngle: -30 } },
        xOffset: { field: 'set', type: 'nominal', sort: DATA.sets },
        y: { field: 'commands', type: 'quantitative', title: 'commands issued', axis: { tickMinStep: 1, format: 'd' } },
        color: { field: 'set', type: 'nominal', scale: SETS, sort: DATA.sets, title: 'primitive set' },
        tooltip: [{ field: 'set' }, { field: 'primitive' }, { field: 'commands' }],
      },
    });
  }

  function landmarksChart() {
    if (!DATA.landmark_use.length) {
      const n = document.getElementById('chart-landmarks');
      if (n) n.textContent = 'No plan was found, so no landmark was used.';
      return;
    }
    embed('chart-landmarks', {
      data: { values: DATA.landmark_use },
      mark: 'bar',
      width: 420,
      height: { step: 18 },
      encoding: {
        y: { field: 'label', type: 'nominal', title: null, sort: { field: 'total', order: 'descending' }, axis: { labelLimit: 320 } },
        x: { field: 'plans', type: 'quantitative', aggregate: 'sum', title: 'plans using it', axis: { tickMinStep: 1, format: 'd' } },
        color: { field: 'set', type: 'nominal', scale: SETS, sort: DATA.sets, title: 'primitive set' },
        tooltip: [{ field: 'label', title: 'landmark' }, { field: 'landmark', title: 'id' }, { field: 'set' }, { field: 'plans' }],
      },
    });
  }

  // ---------- failures ----------
  function failuresChart() {
    if (!DATA.outcomes.length) return;
    // Only the outcomes that occur, in the fixed order and colours.
    const present = {};
    DATA.outcomes.forEach(function (r) { present[r.outcome] = true; });
    const domain = [], range = [];
    OUTCOMES.domain.forEach(function (o, i) { if (present[o]) { domain.push(o); range.push(OUTCOMES.range[i]); } });
    Object.keys(present).forEach(function (o) { if (domain.indexOf(o) < 0) { domain.push(o); range.push('#17becf'); } });
    embed('chart-failures', {
      data: { values: DATA.outcomes },
      facet: { row: { field: 'env', type: 'nominal', title: null, sort: DATA.environments,
        header: { labelAngle: 0, labelAlign: 'left', labelFontWeight: 'bold', labelFontSize: 12 } } },
      spec: {
        width: 560,
        height: { step: 16 },
        mark: 'bar',
        encoding: {
          y: { field: 'set', type: 'nominal', title: null, sort: DATA.sets },
          x: { field: 'episodes', type: 'quantitative', aggregate: 'sum', stack: 'normalize', title: 'share of executions', axis: pct },
          color: { field: 'outcome', type: 'nominal', scale: { domain: domain, range: range }, title: 'outcome' },
          order: { field: 'order', type: 'quantitative' },
          tooltip: [{ field: 'env' }, { field: 'set' }, { field: 'outcome' }, { field: 'episodes', aggregate: 'sum', title: 'executions' }],
        },
      },
      transform: [{ calculate: 'indexof(' + JSON.stringify(domain) + ', datum.outcome)', as: 'order' }],
      resolve: { scale: { y: 'independent' } },
    });
  }

  // ---------- planning cost ----------
  function costsChart() {
    if (!DATA.costs.length) return;
    const metrics = ['expansions', 'rollouts', 'simulated steps', 'planning wall time (s)'];
    embed('chart-costs', {
      data: { values: DATA.costs },
      facet: { column: { field: 'metric', type: 'nominal', sort: metrics, title: null,
        header: { labelFontSize: 12, labelFontWeight: 'bold' } } },
      spec: {
        width: 200,
        height: 180,
        mark: { type: 'boxplot', extent: 'min-max' },
        encoding: {
          x: { field: 'set', type: 'nominal', title: null, sort: DATA.sets, axis: { labelAngle: -30 } },
          y: { field: 'value', type: 'quantitative', title: null, scale: { type: 'symlog' } },
          color: { field: 'set', type: 'nominal', scale: SETS, sort: DATA.sets, title: 'primitive set' },
        },
      },
      resolve: { scale: { y: 'independent' } },
    });
  }

  // ---------- parameter study ----------
  function paramCharts() {
    const box = document.getElementById('param-charts');
    if (!box || !DATA.params.length) return;
    const envs = ['(all environments)'].concat(DATA.environments);
    const names = [];
    DATA.params.forEach(function (r) { if (names.indexOf(r.param) < 0) names.push(r.param); });
    names.forEach(function (name, i) {
      const rows = DATA.params.filter(function (r) { return r.param === name; });
      const variant = name === 'variant';
      const numeric = rows.every(function (r) { return r.numeric; });
      const xEnc = variant
        ? { field: 'x', type: 'ordinal', title: 'variant (listed below)' }
        : numeric ? { field: 'x', type: 'quantitative', title: rows[0].param_full, scale: { zero: false } }
          : { field: 'x', type: 'nominal', title: rows[0].param_full };
      const h = el('h3', {}, variant ? 'Metrics by variant' : 'Metrics against ' + rows[0].param_full);
      box.appendChild(h);
      const node = el('div', { class: 'chart', id: 'chart-param-' + i });
      box.appendChild(node);
      const panel = function (metric) {
        return {
          title: { text: metric, anchor: 'start', fontSize: 13 },
          width: 260,
          height: 200,
          transform: [{ filter: { field: 'metric', equal: metric } }],
          encoding: {
            x: xEnc,
            color: { field: 'set', type: 'nominal', scale: SETS, sort: DATA.sets, title: 'primitive set' },
          },
          layer: [
            { mark: { type: 'errorbar', ticks: true }, encoding: { y: { field: 'lo', type: 'quantitative', title: null,
              scale: { domain: [0, 1] }, axis: metric === 'mean SPL' ? {} : pct }, y2: { field: 'hi' } } },
            { mark: { type: 'line', point: true }, encoding: { y: { field: 'value', type: 'quantitative' },
              tooltip: [{ field: 'set' }, { field: 'x_label', title: name }, { field: 'value', format: '.3f' },
                { field: 'lo', format: '.3f', title: '95% low' }, { field: 'hi', format: '.3f', title: '95% high' },
                { field: 'n', title: 'out of' }] } },
          ],
        };
      };
      embed(node, {
        data: { values: rows },
        params: [{ name: 'env', value: '(all environments)', bind: { input: 'select', options: envs, name: 'environment ' } }],
        transform: [{ filter: 'datum.env == env' }],
        hconcat: ['success rate', 'coverage', 'mean SPL'].map(panel),
      });
      if (variant) {
        const list = el('ol', { class: 'variant-list' });
        DATA.sweep_labels.forEach(function (l) { list.appendChild(el('li', {}, l.replace(/^#\d+ /, ''))); });
        box.appendChild(list);
      }
    });
  }

  // ---------- pair panel ----------
  const byEnds = {};
  DATA.tasks.forEach(function (t, i) {
    const k = [t.env, t.sweep, t.start, t.goal].join('\u0000');
    (byEnds[k] = byEnds[k] || []).push(i);
  });
  const setRank = function (s) { return DATA.sets.indexOf(s); };

  function outcomesText(t) {
    return Object.entries(t.outcomes).map(function (kv) { return kv[0] + ' ×' + kv[1]; }).join(', ');
  }

  function planText(t) {
    if (t.status !== 'done') return 'task ' + t.status + ': ' + t.error;
    if (t.plan_status === 'budget_exhausted')
      return 'unknown: the planning budget ran out' + (t.budget ? ' (' + t.budget + ')' : '') + (t.plan_detail ? ': ' + t.plan_detail : '');
    if (t.plan_status === 'no_plan') return 'none within the bounds (proved)' + (t.plan_detail ? ': ' + t.plan_detail : '');
    if (t.plan_status !== 'found') return 'no plan (' + t.plan_status + ')' + (t.plan_detail ? ': ' + t.plan_detail : '');
    return t.words || t.commands.map(function (c) { return c.primitive + ' ' + c.labels.join(' + '); }).join(', then ');
  }

  function selectPair(article, taskIndex) {
    const t = DATA.tasks[taskIndex];
    const ids = (byEnds[[t.env, t.sweep, t.start, t.goal].join('\u0000')] || []).slice()
      .sort(function (a, b) { return setRank(DATA.tasks[a].set) - setRank(DATA.tasks[b].set); });
    article.querySelectorAll('td.cell.selected').forEach(function (c) { c.classList.remove('selected'); });
    ids.forEach(function (i) {
      article.querySelectorAll('td.cell[data-task="' + i + '"]').forEach(function (c) { c.classList.add('selected'); });
    });
    const map = article.querySelector('.map-box svg');
    if (map) {
      map.querySelectorAll('.trace.on').forEach(function (g) { g.classList.remove('on'); });
      ids.forEach(function (i) {
        DATA.tasks[i].traces.forEach(function (tr) {
          const g = map.querySelector('.trace.t' + tr);
          if (g) g.classList.add('on');
        });
      });
    }
    const panel = article.querySelector('.pair-panel');
    panel.textContent = '';
    panel.appendChild(el('h4', {}, t.start + ' → ' + t.goal + (DATA.swept ? ' · ' + DATA.sweep_labels[t.sweep] : '')));
    ids.forEach(function (i) {
      const u = DATA.tasks[i];
      const row = el('div', { class: 'set-row' });
      row.style.borderLeftColor = DATA.set_colours[setRank(u.set)] || '#999';
      row.appendChild(el('b', {}, u.set));
      row.appendChild(document.createTextNode(': ' + u.successes + ' of ' + u.reps + ' executions reached the goal (' +
        outcomesText(u) + ')' + (u.reps ? ', 95% ' + Math.round(100 * u.ci[0]) + '–' + Math.round(100 * u.ci[1]) + '%' : '') +
        (u.validation_runs ? '; validation ' + u.validation_successes + '/' + u.validation_runs +
          (u.accepted ? ' (accepted)' : ' (below the required success)') : '') + (u.reference_m !== null && u.reference_m >= 0 ? '; shortest path ' + u.reference_m + ' m' : '')));
      row.appendChild(el('br'));
      row.appendChild(document.createTextNode('plan: ' + planText(u)));
      const fail = u.plan_status === 'found' && u.episodes.find(function (e) { return !e.success; });
      if (fail) {
        row.appendChild(el('br'));
        row.appendChild(document.createTextNode('first failure: ' + fail.outcome + (fail.detail ? ' – ' + fail.detail : '')));
      }
      if (u.traces.length) {
        row.appendChild(el('br'));
        u.traces.forEach(function (tr) {
          const a = el('a', { href: '#drilldown' }, 'drill down: repetition ' + DATA.traces[tr].rep);
          a.addEventListener('click', function () { showTrace(tr); });
          row.appendChild(a);
          row.appendChild(document.createTextNode(' '));
        });
      } else {
        row.appendChild(el('br'));
        row.appendChild(el('small', {}, 'no stored trace'));
      }
      panel.appendChild(row);
    });
    if (!ids.some(function (i) { return DATA.tasks[i].traces.length; }))
      panel.appendChild(el('p', { class: 'hint' }, 'No stored trace for this pair: no path to draw.'));
  }

  document.querySelectorAll('article.env').forEach(function (article) {
    article.addEventListener('click', function (ev) {
      const cell = ev.target.closest('td.cell[data-task]');
      if (cell) selectPair(article, +cell.dataset.task);
    });
    article.addEventListener('keydown', function (ev) {
      const cell = ev.target.closest && ev.target.closest('td.cell[data-task]');
      if (cell && (ev.key === 'Enter' || ev.key === ' ')) { ev.preventDefault(); selectPair(article, +cell.dataset.task); }
    });
    const sel = article.querySelector('select.env-sweep');
    if (sel) sel.addEventListener('change', function () {
      article.querySelectorAll('.sweep-block').forEach(function (b) { b.hidden = b.dataset.sweep !== sel.value; });
    });
  });
  // A click in a "needed" matrix opens the pair in its environment.
  document.querySelectorAll('table.needed').forEach(function (table) {
    table.addEventListener('click', function (ev) {
      const cell = ev.target.closest('td.cell[data-task]');
      if (!cell) return;
      const t = DATA.tasks[+cell.dataset.task];
      const article = document.getElementById('env-' + DATA.environments.indexOf(t.env));
      if (!article) return;
      const sel = article.querySelector('select.env-sweep');
      if (sel && sel.value !== String(t.sweep)) { sel.value = String(t.sweep); sel.dispatchEvent(new Event('change')); }
      selectPair(article, +cell.dataset.task);
      article.scrollIntoView({ behavior: 'smooth' });
    });
  });
  const catSel = document.querySelector('select.catalog-sweep');
  if (catSel) catSel.addEventListener('change', function () {
    document.querySelectorAll('.needed-block').forEach(function (b) { b.hidden = b.dataset.sweep !== catSel.value; });
  });

  // ---------- drill-down ----------
  function seriesRows(tr, fields) {
    const rows = [];
    for (let i = 0; i < tr.t.length; ++i)
      fields.forEach(function (f) { rows.push({ t: tr.t[i], series: f[1], value: tr[f[0]][i] }); });
    return rows;
  }

  function commandStarts(tr) {
    const out = [];
    let last = -1;
    for (let i = 0; i < tr.t.length; ++i)
      if (tr.command[i] >= 0 && tr.command[i] !== last) { last = tr.command[i]; out.push({ t: tr.t[i], command: last + 1 }); }
    return out;
  }

  function timeChart(target, tr, title, fields, unit, colours) {
    const rules = commandStarts(tr);
    return embed(target, {
      title: { text: title, anchor: 'start', fontSize: 13 },
      width: 520,
      height: 150,
      layer: [
        { data: { values: rules }, mark: { type: 'rule', color: '#bbb', strokeDash: [3, 3] },
          encoding: { x: { field: 't', type: 'quantitative' }, tooltip: [{ field: 'command', title: 'command starts' }, { field: 't', title: 't (s)' }] } },
        { data: { values: seriesRows(tr, fields) }, mark: { type: 'line', strokeWidth: 1.6 },
          encoding: {
            x: { field: 't', type: 'quantitative', title: 'time (s)' },
            y: { field: 'value', type: 'quantitative', title: unit },
            color: { field: 'series', type: 'nominal', title: null, scale: { domain: fields.map(function (f) { return f[1]; }), range: colours } },
            tooltip: [{ field: 'series' }, { field: 't', title: 't (s)' }, { field: 'value', format: '.2f' }],
          } },
      ],
    });
  }

  function showTrace(index) {
    const tr = DATA.traces[index];
    if (!tr) return Promise.resolve();
    const t = DATA.tasks[tr.task];
    const sel = document.getElementById('trace-select');
    if (sel && sel.value !== String(index)) sel.value = String(index);
    const ep = t.episodes.find(function (e) { return e.rep === tr.rep; }) || {};
    const facts = document.getElementById('drill-facts');
    facts.textContent = '';
    const head = el('div');
    head.appendChild(el('b', {}, t.env + ': ' + t.start + ' → ' + t.goal + ' · ' + t.set + ' · repetition ' + tr.rep + ' · '));
    head.appendChild(el('span', { class: ep.success ? 'outcome-ok' : 'outcome-bad' }, ep.outcome || '?'));
    facts.appendChild(head);
    if (ep.detail) facts.appendChild(el('div', {}, ep.detail));
    facts.appendChild(el('div', {}, 'plan: ' + planText(t)));
    const nums = [];
    if (ep.path_m !== null && ep.path_m !== undefined) nums.push('path ' + ep.path_m + ' m');
    if (ep.ref_m !== null && ep.ref_m !== undefined && ep.ref_m >= 0) nums.push('shortest ' + ep.ref_m + ' m');
    if (ep.spl !== null && ep.spl !== undefined) nums.push('SPL ' + ep.spl);
    if (ep.time_s !== null && ep.time_s !== undefined) nums.push(ep.time_s + ' s simulated');
    if (ep.clearance_m !== null && ep.clearance_m !== undefined) nums.push('min clearance ' + ep.clearance_m + ' m');
    nums.push(ep.commands_issued + ' command(s) issued');
    facts.appendChild(el('div', {}, nums.join(' · ')));
    // The path on a copy of the environment's map, with only this trace shown.
    const box = document.getElementById('drill-map');
    box.textContent = '';
    const article = document.getElementById('env-' + tr.env_index);
    const map = article && article.querySelector('.map-box svg');
    if (map) {
      const copy = map.cloneNode(true);
      copy.querySelectorAll('.trace.on').forEach(function (g) { g.classList.remove('on'); });
      const g = copy.querySelector('.trace.t' + index);
      if (g) g.classList.add('on');
      box.appendChild(copy);
    } else {
      box.appendChild(el('p', { class: 'warning' }, 'No map for this environment.'));
    }
    return Promise.all([
      timeChart('chart-cameras', tr, 'Camera pans relative to the head (cf. Figure 4)', [['cam_left', 'left camera'], ['cam_right', 'right camera']], 'degrees', ['#4c78a8', '#e45756']),
      timeChart('chart-head', tr, 'Head pan relative to the base (cf. Figure 5)', [['head_pan', 'head pan']], 'degrees', ['#54a24b']),
      timeChart('chart-speed', tr, 'Speed', [['speed', 'speed']], 'm/s', ['#9d755d']),
    ]);
  }

  const traceSel = document.getElementById('trace-select');
  if (traceSel) traceSel.addEventListener('change', function () { showTrace(+traceSel.value); });

  summaryChart();
  neededChart();
  primitivesChart();
  landmarksChart();
  failuresChart();
  costsChart();
  paramCharts();
  if (DATA.traces.length) showTrace(0);
  Promise.all(pending).then(function () {
    document.body.setAttribute('data-rendered', 'true');
  }, function (err) {
    document.body.setAttribute('data-rendered', 'error');
    document.body.setAttribute('data-render-error', String(err));
  });
  document.body.setAttribute('data-charts', String(pending.length));
})();
