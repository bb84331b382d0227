// deixis HTML report: charts (Vega-Lite through vega-embed), the pair panel and
// the episode drill-down. One script for both kinds of page: the index
// (DATA.page == 'index') and an environment's page ('env'). All data comes from the JSON block #deixis-data;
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
  const INDEX = DATA.page === 'index';
  // Above this many environments the index's per-environment charts show one
  // chosen environment (a select) instead of all: the tables hold every row,
  // and the page still draws in a few seconds at 200 environments.
  const MANY = 24;
  const many = envCount > MANY;

  // ---------- summary ----------
  function summaryChart() {
    if (!INDEX) return;
    const values = DATA.coverage.filter(function (r) { return r.value !== null; });
    if (!values.length) return;
    const spec = {
      data: { values: values },
      transform: [],
      facet: { column: { field: 'metric', type: 'nominal', sort: ['existence', 'coverage', 'success over feasible pairs', 'success rate (all)'],
        title: null, header: { labelFontSize: 13, labelFontWeight: 'bold' } } },
      spec: {
        width: 230,
        height: Math.max(60, (many ? 1 : envCount) * DATA.sets.length * 13 + 10),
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
    spec.spec.layer[1].encoding.x.axis = Object.assign({ title: 'share (%), 95% interval' }, pct);
    spec.spec.layer[0].encoding.x.axis = Object.assign({ title: null }, pct);
    spec.spec.layer[2].encoding.x.axis = Object.assign({ title: null }, pct);
    spec.params = [];
    if (DATA.swept) {
      spec.params.push({ name: 'point', value: 0, bind: { input: 'select', options: DATA.sweep_labels.map(function (_, i) { return i; }),
        labels: DATA.sweep_labels, name: 'sweep point ' } });
      spec.transform.push({ filter: 'datum.sweep == point' });
    }
    if (many) {
      spec.params.push({ name: 'senv', value: DATA.environments[0], bind: { input: 'select', options: DATA.environments, name: ' environment ' } });
      spec.transform.push({ filter: 'datum.env == senv' });
    }
    if (!spec.params.length) delete spec.params;
    embed('chart-summary', spec);
  }

  // ---------- catalog question ----------
  function neededChart() {
    if (!INDEX || !DATA.needed.length) return;
    const domain = DATA.sets.concat(['covered, but a larger set fails', 'not covered', 'unknown (budget or search cut)', 'unreachable']);
    const range = DATA.set_colours.concat(['#000000', '#bbbbbb', '#f6d27a', '#eeeeee']);
    embed('chart-needed', {
      title: { text: 'Pairs by the first primitive set that covers them', anchor: 'start', fontSize: 13 },
      data: { values: DATA.needed },
      mark: 'bar',
      width: 420,
      height: Math.max(40, envCount * 22),
      encoding: {
        y: { field: 'env', type: 'nominal', title: null, sort: DATA.environments },
        x: { field: 'pairs', type: 'quantitative', aggregate: 'sum', title: 'start-goal pairs (count)', axis: { tickMinStep: 1, format: 'd' } },
        // labelLimit: the longest class name whole (Vega-Lite cuts labels at 160 px).
        color: { field: 'first_set', type: 'nominal', scale: { domain: domain, range: range }, title: 'first covering set', sort: domain,
                 legend: { labelLimit: 260 } },
        order: { field: 'order', type: 'quantitative' },
        tooltip: [{ field: 'env' }, { field: 'first_set', title: 'first covering set' }, { field: 'pairs', aggregate: 'sum', title: 'pairs' }],
      },
      transform: [{ calculate: 'indexof(' + JSON.stringify(domain) + ', datum.first_set)', as: 'order' }],
    });
  }

  function primitivesChart() {
    if (!INDEX || !DATA.primitive_use.length) return;
    embed('chart-primitives', {
      title: { text: 'Commands by primitive in the plans of covered pairs', anchor: 'start', fontSize: 13 },
      data: { values: DATA.primitive_use },
      mark: 'bar',
      width: { step: 16 },
      height: 180,
      encoding: {
        x: { field: 'primitive', type: 'nominal', title: null, axis: { labelAngle: -30 } },
        xOffset: { field: 'set', type: 'nominal', sort: DATA.sets },
        y: { field: 'commands', type: 'quantitative', title: 'commands issued (count; 0: never used)', axis: { tickMinStep: 1, format: 'd' } },
        color: { field: 'set', type: 'nominal', scale: SETS, sort: DATA.sets, title: 'primitive set' },
        tooltip: [{ field: 'set' }, { field: 'primitive' }, { field: 'commands' }],
      },
    });
  }

  function landmarksChart() {
    if (!INDEX) return;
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
        x: { field: 'plans', type: 'quantitative', aggregate: 'sum', title: 'found plans using it (count)', axis: { tickMinStep: 1, format: 'd' } },
        color: { field: 'set', type: 'nominal', scale: SETS, sort: DATA.sets, title: 'primitive set' },
        tooltip: [{ field: 'label', title: 'landmark' }, { field: 'landmark', title: 'id' }, { field: 'set' }, { field: 'plans' }],
      },
    });
  }

  // ---------- failures ----------
  function failuresChart() {
    if (!INDEX || !DATA.outcomes.length) return;
    // Only the outcomes that occur, in the fixed order and colours.
    const present = {};
    DATA.outcomes.forEach(function (r) { present[r.outcome] = true; });
    const domain = [], range = [];
    OUTCOMES.domain.forEach(function (o, i) { if (present[o]) { domain.push(o); range.push(OUTCOMES.range[i]); } });
    Object.keys(present).forEach(function (o) { if (domain.indexOf(o) < 0) { domain.push(o); range.push('#17becf'); } });
    // Shares of runs by outcome, one bar per set.
    function shares(tooltip) {
      return {
        y: { field: 'set', type: 'nominal', title: null, sort: DATA.sets },
        x: { field: 'episodes', type: 'quantitative', aggregate: 'sum', stack: 'normalize', title: 'share of runs (%)', axis: pct },
        color: { field: 'outcome', type: 'nominal', scale: { domain: domain, range: range }, title: 'outcome' },
        order: { field: 'order', type: 'quantitative' },
        tooltip: tooltip,
      };
    }
    if (many) {
      // One environment at a time, or all pooled.
      const envs = ['(all environments)'].concat(DATA.environments);
      const rows = DATA.outcomes.concat(DATA.outcomes.map(function (r) { return Object.assign({}, r, { env: '(all environments)' }); }));
      embed('chart-failures', {
        data: { values: rows },
        params: [{ name: 'fenv', value: envs[0], bind: { input: 'select', options: envs, name: 'environment ' } }],
        transform: [{ filter: 'datum.env == fenv' }, { calculate: 'indexof(' + JSON.stringify(domain) + ', datum.outcome)', as: 'order' }],
        width: 560,
        height: { step: 16 },
        mark: 'bar',
        encoding: shares([{ field: 'set' }, { field: 'outcome' }, { field: 'episodes', aggregate: 'sum', title: 'runs' }]),
      });
      return;
    }
    embed('chart-failures', {
      data: { values: DATA.outcomes },
      facet: { row: { field: 'env', type: 'nominal', title: null, sort: DATA.environments,
        header: { labelAngle: 0, labelAlign: 'left', labelFontWeight: 'bold', labelFontSize: 12 } } },
      spec: {
        width: 560,
        height: { step: 16 },
        mark: 'bar',
        encoding: shares([{ field: 'env' }, { field: 'set' }, { field: 'outcome' }, { field: 'episodes', aggregate: 'sum', title: 'executions' }]),
      },
      transform: [{ calculate: 'indexof(' + JSON.stringify(domain) + ', datum.outcome)', as: 'order' }],
      resolve: { scale: { y: 'independent' } },
    });
  }

  // ---------- distributions and planning cost (pre-computed boxes) ----------
  function boxLayers(yTitle, log) {
    const y = { type: 'quantitative', title: yTitle, scale: log ? { type: 'symlog' } : { zero: false } };
    const x = { field: 'set', type: 'nominal', title: 'primitive set', sort: DATA.sets, axis: { labelAngle: -30 } };
    const colour = { field: 'set', type: 'nominal', scale: SETS, sort: DATA.sets, legend: null };
    const tip = [{ field: 'set' }, { field: 'measure' }, { field: 'n', title: 'values' }, { field: 'min' }, { field: 'q1' },
      { field: 'median' }, { field: 'q3' }, { field: 'max' }, { field: 'mean' }];
    return [
      { mark: { type: 'rule' }, encoding: { x: x, y: Object.assign({ field: 'min' }, y), y2: { field: 'max' }, color: colour, tooltip: tip } },
      { mark: { type: 'bar', size: 22, opacity: 0.75 }, encoding: { x: x, y: Object.assign({ field: 'q1' }, y), y2: { field: 'q3' }, color: colour, tooltip: tip } },
      { mark: { type: 'tick', color: '#000', size: 22, thickness: 2 }, encoding: { x: x, y: Object.assign({ field: 'median' }, y), tooltip: tip } },
      { mark: { type: 'point', filled: true, color: '#000', size: 24 }, encoding: { x: x, y: Object.assign({ field: 'mean' }, y), tooltip: tip } },
    ];
  }
  const COST_MEASURES = ['expansions (nodes)', 'rollouts (runs)', 'simulated steps (control periods)', 'planning wall time (s)'];
  const MEASURES = ['SPL (0–1)', 'SoftSPL (0–1)', 'path length / reference (ratio)', 'simulated time (s)', 'minimum clearance (m)',
    'distance to goal at the end (m)', 'planning wall time (s)', 'expansions (nodes)'];

  function distributionsChart() {
    if (!INDEX || !DATA.boxes.length) return;
    const present = MEASURES.filter(function (mm) { return DATA.boxes.some(function (b) { return b.measure === mm; }); });
    if (!present.length) return;
    const envs = ['(all environments)'].concat(DATA.environments);
    embed('chart-distributions', {
      data: { values: DATA.boxes },
      params: [
        { name: 'measure', value: present[0], bind: { input: 'select', options: present, name: 'measure ' } },
        { name: 'denv', value: '(all environments)', bind: { input: 'select', options: envs, name: ' environment ' } },
      ],
      transform: [{ filter: 'datum.measure == measure && datum.env == denv' }],
      title: { text: { expr: 'measure' }, anchor: 'start', fontSize: 13 },
      width: Math.max(160, 70 * DATA.sets.length),
      height: 220,
      layer: boxLayers(null, false),
    });
  }

  function costsChart() {
    if (!INDEX) return;
    const rows = DATA.boxes.filter(function (b) { return b.env === '(all environments)' && COST_MEASURES.indexOf(b.measure) >= 0; });
    if (!rows.length) return;
    embed('chart-costs', {
      data: { values: rows },
      facet: { column: { field: 'measure', type: 'nominal', sort: COST_MEASURES, title: null,
        header: { labelFontSize: 12, labelFontWeight: 'bold' } } },
      spec: { width: 180, height: 180, layer: boxLayers(null, true) },
      resolve: { scale: { y: 'independent' } },
    });
  }

  // ---------- parameter study ----------
  function paramCharts() {
    const box = document.getElementById('param-charts');
    if (!INDEX || !box || !DATA.params.length) return;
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
            { mark: { type: 'errorbar', ticks: true }, encoding: { y: { field: 'lo', type: 'quantitative',
              title: metric === 'mean SPL' ? 'mean SPL (0–1), 95% interval' : metric + ' (%), 95% interval',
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
  const TASKS = DATA.tasks || [];
  const TRACES = DATA.traces || [];
  TASKS.forEach(function (t, i) {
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
    const words = t.words || t.commands.map(function (c) { return c.primitive + ' ' + c.labels.join(' + '); }).join(', then ');
    // A found plan keeps a budget only when it was never accepted and the search was cut.
    if (t.budget)
      return words + ' (never accepted; the search stopped at ' +
        (t.budget === 'max_validated' ? 'planner.max_validated candidates' : 'the budget ' + t.budget) +
        ' first: a robust plan may exist)';
    return words;
  }

  function selectPair(article, taskIndex) {
    const t = TASKS[taskIndex];
    const ids = (byEnds[[t.env, t.sweep, t.start, t.goal].join('\u0000')] || []).slice()
      .sort(function (a, b) { return setRank(TASKS[a].set) - setRank(TASKS[b].set); });
    article.querySelectorAll('td.cell.selected').forEach(function (c) { c.classList.remove('selected'); });
    ids.forEach(function (i) {
      article.querySelectorAll('td.cell[data-task="' + i + '"]').forEach(function (c) { c.classList.add('selected'); });
    });
    const map = article.querySelector('.map-box svg');
    if (map) {
      map.querySelectorAll('.trace.on').forEach(function (g) { g.classList.remove('on'); });
      ids.forEach(function (i) {
        TASKS[i].traces.forEach(function (tr) {
          const g = map.querySelector('.trace.t' + tr);
          if (g) g.classList.add('on');
        });
      });
    }
    const panel = article.querySelector('.pair-panel');
    panel.textContent = '';
    panel.appendChild(el('h4', {}, t.start + ' → ' + t.goal + (DATA.swept ? ' · ' + DATA.sweep_labels[t.sweep] : '')));
    ids.forEach(function (i) {
      const u = TASKS[i];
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
      row.appendChild(el('br'));
      u.episodes.forEach(function (e) {
        const a = el('a', { href: '#run=' + i + '.' + e.rep, class: e.success ? 'run-ok' : 'run-bad' },
          'rep ' + e.rep + (e.trace >= 0 ? ' ◆' : ''));
        a.title = e.outcome + (e.trace >= 0 ? ' (trace stored)' : ' (no trace: replay it)');
        row.appendChild(a);
        row.appendChild(document.createTextNode(' '));
      });
      panel.appendChild(row);
    });
    if (!ids.some(function (i) { return TASKS[i].traces.length; }) && panel)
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
  // A click in a "needed" matrix or the pairs table opens the pair on the map.
  document.querySelectorAll('table.needed, table.pairs').forEach(function (table) {
    table.addEventListener('click', function (ev) {
      const cell = ev.target.closest('td[data-task]');
      if (!cell) return;
      const t = TASKS[+cell.dataset.task];
      const article = document.querySelector('article.env');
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

  // ---------- tables: sort by a header click, filter by text ----------
  function cellKey(td) {
    if (!td) return '';
    if (td.dataset.sort !== undefined) return +td.dataset.sort;
    const t = td.textContent.trim();
    const n = parseFloat(t.replace(/[%,]/g, ''));
    return isNaN(n) || !/^[-\d.]/.test(t) ? t.toLowerCase() : n;
  }
  document.querySelectorAll('table.sortable').forEach(function (table) {
    table.querySelectorAll('thead th').forEach(function (th, col) {
      th.classList.add('sort-head');
      th.title = 'sort by this column';
      th.addEventListener('click', function () {
        const body = table.tBodies[0];
        const dir = th.dataset.dir === 'asc' ? 'desc' : 'asc';
        table.querySelectorAll('thead th').forEach(function (h) { delete h.dataset.dir; });
        th.dataset.dir = dir;
        const rows = Array.from(body.rows);
        rows.sort(function (a, b) {
          const x = cellKey(a.cells[col]), y = cellKey(b.cells[col]);
          const c = typeof x === 'number' && typeof y === 'number' ? x - y : String(x).localeCompare(String(y));
          return dir === 'asc' ? c : -c;
        });
        rows.forEach(function (r) { body.appendChild(r); });
      });
    });
  });
  function applyFilters(id) {
    const table = document.getElementById(id);
    if (!table) return;
    const f = document.querySelector('input.table-filter[data-table="' + id + '"]');
    const w = document.querySelector('input.only-worse[data-table="' + id + '"]');
    const q = f ? f.value.trim().toLowerCase() : '';
    Array.from(table.tBodies[0].rows).forEach(function (r) {
      r.hidden = (q && r.textContent.toLowerCase().indexOf(q) < 0) || (w && w.checked && !r.classList.contains('worse'));
    });
  }
  document.querySelectorAll('input.table-filter, input.only-worse').forEach(function (i) {
    i.addEventListener('input', function () { applyFilters(i.dataset.table); });
    i.addEventListener('change', function () { applyFilters(i.dataset.table); });
  });
  const envNav = document.getElementById('env-nav');
  if (envNav) envNav.addEventListener('change', function () { window.location.href = envNav.value; });

  // ---------- maps: zoom (buttons and the wheel with Ctrl), drag to pan ----------
  function zoomable(box) {
    const svg = box.querySelector('svg.deixis-map');
    if (!svg || svg.dataset.zoom) return;
    svg.dataset.zoom = '1';
    const vb0 = svg.getAttribute('viewBox').split(' ').map(Number);
    let vb = vb0.slice();
    const set = function () { svg.setAttribute('viewBox', vb.map(function (v) { return v.toFixed(1); }).join(' ')); };
    const zoom = function (k, cx, cy) {
      const w = Math.min(vb0[2], vb[2] / k), h = Math.min(vb0[3], vb[3] / k);
      cx = cx === undefined ? vb[0] + vb[2] / 2 : cx;
      cy = cy === undefined ? vb[1] + vb[3] / 2 : cy;
      vb = [Math.max(0, Math.min(vb0[2] - w, cx - w / 2)), Math.max(0, Math.min(vb0[3] - h, cy - h / 2)), w, h];
      set();
    };
    const bar = el('div', { class: 'zoom-bar' });
    [['+', function () { zoom(1.5); }], ['−', function () { zoom(1 / 1.5); }], ['reset', function () { vb = vb0.slice(); set(); }]]
      .forEach(function (b) {
        const btn = el('button', { type: 'button' }, b[0]);
        btn.addEventListener('click', b[1]);
        bar.appendChild(btn);
      });
    box.insertBefore(bar, box.firstChild);
    svg.addEventListener('wheel', function (ev) {
      if (!ev.ctrlKey) return;
      ev.preventDefault();
      const r = svg.getBoundingClientRect();
      zoom(ev.deltaY < 0 ? 1.25 : 0.8, vb[0] + (ev.clientX - r.left) / r.width * vb[2], vb[1] + (ev.clientY - r.top) / r.height * vb[3]);
    }, { passive: false });
    let drag = null;
    svg.addEventListener('mousedown', function (ev) { drag = [ev.clientX, ev.clientY, vb[0], vb[1]]; });
    window.addEventListener('mouseup', function () { drag = null; });
    svg.addEventListener('mousemove', function (ev) {
      if (!drag || vb[2] >= vb0[2]) return;
      const r = svg.getBoundingClientRect();
      vb[0] = Math.max(0, Math.min(vb0[2] - vb[2], drag[2] - (ev.clientX - drag[0]) / r.width * vb[2]));
      vb[1] = Math.max(0, Math.min(vb0[3] - vb[3], drag[3] - (ev.clientY - drag[1]) / r.height * vb[3]));
      set();
    });
  }
  document.querySelectorAll('article.env .map-box').forEach(zoomable);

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
    const layers = [
      { data: { values: rules }, mark: { type: 'rule', color: '#bbb', strokeDash: [3, 3] },
        encoding: { x: { field: 't', type: 'quantitative' }, tooltip: [{ field: 'command', title: 'command starts' }, { field: 't', title: 't (s)' }] } },
      { data: { values: seriesRows(tr, fields) }, mark: { type: 'line', strokeWidth: 1.6 },
        encoding: {
          x: { field: 't', type: 'quantitative', title: 'time (s)' },
          y: { field: 'value', type: 'quantitative', title: unit },
          color: { field: 'series', type: 'nominal', title: null, scale: { domain: fields.map(function (f) { return f[1]; }), range: colours } },
          tooltip: [{ field: 'series' }, { field: 't', title: 't (s)' }, { field: 'value', format: '.2f' }],
        } },
    ];
    if (tr.failure) {
      // The failure point: where the failed run ended, and why.
      const f = [{ t: tr.failure.t, outcome: tr.failure.outcome }];
      layers.push({ data: { values: f }, mark: { type: 'rule', color: '#d55e00', strokeWidth: 2.5 },
        encoding: { x: { field: 't', type: 'quantitative' }, tooltip: [{ field: 'outcome' }, { field: 't', title: 't (s)' }] } });
      layers.push({ data: { values: f }, mark: { type: 'text', color: '#a33f00', align: 'right', dx: -4, dy: 8, fontWeight: 'bold', baseline: 'top' },
        encoding: { x: { field: 't', type: 'quantitative' }, y: { value: 0 }, text: { field: 'outcome' } } });
    }
    return embed(target, { title: { text: title, anchor: 'start', fontSize: 13 }, width: 520, height: 150, layer: layers });
  }

  function clearCharts() {
    ['chart-cameras', 'chart-head', 'chart-speed'].forEach(function (id) {
      const n = document.getElementById(id);
      if (n) n.textContent = '';
    });
  }

  // One run: facts, the command that replays it, and (with a trace) its path and time plots.
  function showRun(taskIndex, rep) {
    const t = TASKS[taskIndex];
    if (!t) return Promise.resolve();
    const ep = t.episodes.find(function (e) { return e.rep === rep; }) || { rep: rep };
    const sel = document.getElementById('trace-select');
    if (sel) {
      const v = taskIndex + '.' + rep;
      if (!Array.from(sel.options).some(function (o) { return o.value === v; })) sel.appendChild(el('option', { value: v }, runLabel(t, ep)));
      sel.value = v;
    }
    const facts = document.getElementById('drill-facts');
    facts.textContent = '';
    const head = el('div');
    head.appendChild(el('b', {}, t.env + ': ' + t.start + ' → ' + t.goal + ' · ' + t.set + (DATA.swept ? ' · ' + DATA.sweep_labels[t.sweep] : '') + ' · repetition ' + rep + ' · '));
    head.appendChild(el('span', { class: ep.success ? 'outcome-ok' : 'outcome-bad', id: 'drill-outcome-text' }, ep.outcome || t.plan_status || '?'));
    facts.appendChild(head);
    if (ep.detail) facts.appendChild(el('div', {}, ep.detail));
    facts.appendChild(el('div', {}, 'plan: ' + planText(t)));
    const nums = [];
    const add = function (v, text) { if (v !== null && v !== undefined) nums.push(text(v)); };
    add(ep.path_m, function (v) { return 'path ' + v + ' m'; });
    add(ep.ref_m, function (v) { return 'shortest ' + v + ' m'; });
    add(ep.spl, function (v) { return 'SPL ' + v; });
    add(ep.soft_spl, function (v) { return 'SoftSPL ' + v; });
    add(ep.goal_distance_m, function (v) { return v + ' m from the goal at the end'; });
    add(ep.time_s, function (v) { return v + ' s simulated'; });
    add(ep.clearance_m, function (v) { return 'min clearance ' + v + ' m'; });
    if (ep.executed) nums.push(ep.commands_issued + ' command(s) issued');
    else nums.push('never executed');
    facts.appendChild(el('div', {}, nums.join(' · ')));
    if (t.plan_status === 'found' && ep.seed !== undefined) {
      facts.appendChild(el('div', { class: 'cmd-title' }, 'replay this run:'));
      facts.appendChild(el('code', { class: 'replay' }, t.replay + ' --seed ' + ep.seed));
    }
    facts.appendChild(el('div', { class: 'cmd-title' }, 'its full stored trace:'));
    facts.appendChild(el('code', { class: 'replay' }, 'deixis trace ' + DATA.db + ' ' + t.task_id + ' ' + rep + ' --csv'));
    const box = document.getElementById('drill-map');
    box.textContent = '';
    clearCharts();
    const index = ep.trace === undefined ? -1 : ep.trace;
    const tr = TRACES[index];
    if (!tr) {
      box.appendChild(el('p', { class: 'hint' }, 'No trace of this run is embedded: replay it with the command above.'));
      return Promise.resolve();
    }
    // The path on a copy of the environment's map, with only this trace shown.
    const article = document.querySelector('article.env');
    const map = article && article.querySelector('.map-box svg');
    if (map) {
      const copy = map.cloneNode(true);
      copy.removeAttribute('data-zoom');
      copy.querySelectorAll('.trace.on').forEach(function (g) { g.classList.remove('on'); });
      const g = copy.querySelector('.trace.t' + index);
      if (g) g.classList.add('on');
      box.appendChild(copy);
      zoomable(box);
    } else {
      box.appendChild(el('p', { class: 'warning' }, 'No map for this environment.'));
    }
    if (tr.stored_points > tr.t.length)
      box.appendChild(el('p', { class: 'hint' }, 'Thinned for display: ' + tr.t.length + ' of ' + tr.stored_points + ' samples.'));
    return Promise.all([
      timeChart('chart-cameras', tr, 'Camera pans relative to the head (cf. Figure 4)', [['cam_left', 'left camera'], ['cam_right', 'right camera']], 'pan angle (degrees)', ['#0072b2', '#e69f00']),
      timeChart('chart-head', tr, 'Head pan relative to the base (cf. Figure 5)', [['head_pan', 'head pan']], 'pan angle (degrees)', ['#009e73']),
      timeChart('chart-speed', tr, 'Speed', [['speed', 'speed']], 'speed (m/s)', ['#56b4e9']),
    ]);
  }

  function runLabel(t, e) {
    return t.start + ' → ' + t.goal + ' · ' + t.set + (DATA.swept ? ' · ' + DATA.sweep_labels[t.sweep] : '') + ' · rep ' + e.rep +
      ' · ' + e.outcome + (e.trace >= 0 ? ' ◆' : '');
  }

  // The run menu holds the runs that pass the filters (set, pair, outcome, traced).
  function fillRuns(keep) {
    const sel = document.getElementById('trace-select');
    if (!sel) return null;
    const fs = document.getElementById('drill-set').value, fp = document.getElementById('drill-pair').value;
    const fo = document.getElementById('drill-outcome').value, ft = document.getElementById('drill-traced').checked;
    sel.textContent = '';
    let first = null, n = 0;
    TASKS.forEach(function (t, i) {
      if (fs && t.set !== fs) return;
      if (fp && t.start + '\u001f' + t.goal !== fp) return;
      t.episodes.forEach(function (e) {
        if (!e.executed) return;  // a pair without a plan has no runs (its panel says why)
        if (fo === 'failed' ? e.success : fo && e.outcome !== fo) return;
        if (ft && !(e.trace >= 0)) return;
        ++n;
        const v = i + '.' + e.rep;
        if (n <= 2000) sel.appendChild(el('option', { value: v }, runLabel(t, e)));
        // Prefer a run with a trace to show first.
        if (first === null || (first[2] < 0 && e.trace >= 0)) first = [i, e.rep, e.trace >= 0 ? e.trace : -1];
      });
    });
    document.getElementById('drill-count').textContent = n + ' run' + (n === 1 ? '' : 's') + (n > 2000 ? ' (first 2000 listed)' : '');
    if (!keep && first) showRun(first[0], first[1]);
    return first;
  }

  // #run=TASK.REP opens a run; #outcome=X (failed: any failure), #set=S, #traced=1 filter the drill-down.
  function applyHash() {
    const h = decodeURIComponent(window.location.hash.replace(/^#/, ''));
    const kv = {};
    h.split('&').forEach(function (p) { const i = p.indexOf('='); if (i > 0) kv[p.slice(0, i)] = p.slice(i + 1); });
    if (kv.outcome !== undefined || kv.set !== undefined) {
      if (kv.outcome !== undefined) document.getElementById('drill-outcome').value = kv.outcome;
      document.getElementById('drill-traced').checked = kv.traced === '1';
      if (kv.set !== undefined) document.getElementById('drill-set').value = kv.set;
      fillRuns(false);
      document.getElementById('drilldown').scrollIntoView();
      return true;
    }
    if (kv.run) {
      const p = kv.run.split('.');
      showRun(+p[0], +p[1]);
      document.getElementById('drilldown').scrollIntoView();
      return true;
    }
    return false;
  }

  const traceSel = document.getElementById('trace-select');
  if (traceSel) {
    traceSel.addEventListener('change', function () { const p = traceSel.value.split('.'); showRun(+p[0], +p[1]); });
    ['drill-set', 'drill-pair', 'drill-outcome', 'drill-traced'].forEach(function (id) {
      document.getElementById(id).addEventListener('change', function () { fillRuns(false); });
    });
    window.addEventListener('hashchange', applyHash);
  }

  summaryChart();
  neededChart();
  primitivesChart();
  landmarksChart();
  failuresChart();
  distributionsChart();
  costsChart();
  paramCharts();
  if (traceSel && !applyHash()) {
    // Start on the first run with a trace (a failure if there is one).
    document.getElementById('drill-traced').checked = TRACES.length > 0;
    fillRuns(true);
    const failed = TRACES.findIndex(function (tr) { return tr.failure; });
    const tr = TRACES[failed >= 0 ? failed : 0];
    if (tr) showRun(tr.task, tr.rep);
    else fillRuns(false);
    document.getElementById('drill-traced').checked = false;
    fillRuns(true);
    if (tr) traceSel.value = tr.task + '.' + tr.rep;
  }
  Promise.all(pending).then(function () {
    // When the page finished drawing, ms after navigation started (docs/reports.md reports it).
    document.body.setAttribute('data-render-ms', String(Math.round(performance.now())));
    document.body.setAttribute('data-rendered', 'true');
  }, function (err) {
    document.body.setAttribute('data-rendered', 'error');
    document.body.setAttribute('data-render-error', String(err));
  });
  document.body.setAttribute('data-charts', String(pending.length));
})();
