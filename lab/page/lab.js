// The lab page: controls generated from the wasm module's catalog (lab/lab_api.cpp, which
// reads the C++ registries), runs through lab_run, motion panels and plots. Nothing here
// knows a scene or a solver by name: a scene registered in C++ appears with its parameters.
// Query string (shared links, the report's "open in the lab"): scene, solvers (comma
// separated), dt, t_end and p.NAME=VALUE per scene parameter (reports/lab_link.h writes it).
'use strict';
(async function () {
  const $ = (id) => document.getElementById(id);
  const status = (text, isError) => { $('status').textContent = text; $('status').className = isError ? 'error' : 'note'; };
  const M = await createSolverlab();
  const api = {
    catalog: M.cwrap('lab_catalog', 'string', []),
    run: M.cwrap('lab_run', 'string', ['string', 'string', 'string', 'number', 'number', 'number']),
    frames: M.cwrap('lab_frames', 'number', []),
    stepSeconds: M.cwrap('lab_step_seconds', 'number', ['string', 'string', 'string', 'number', 'number', 'number']),
  };
  const catalog = JSON.parse(api.catalog());
  if (catalog.error) { status('the module could not list its scenes: ' + catalog.error, true); return; }
  let pageData = {};
  try { pageData = JSON.parse($('lab-data').textContent); } catch (e) { pageData = {}; }
  const claims = pageData.claims || [];
  const MAX_FRAMES = 1000, SLOTS = 4;
  const COLOURS = ['#1f77b4', '#d62728', '#2ca02c', '#9467bd'];
  const GREY = '#9a9a9a';
  const scenes = new Map(catalog.scenes.map((s) => [s.name, s]));
  const solvers = new Map(catalog.solvers.map((s) => [s.name, s]));
  const stepping = catalog.solvers.filter((s) => !s.adaptive);
  const reference = catalog.solvers.find((s) => s.reference && s.adaptive);

  // What this build leaves out, from the native binary's list (solverlab lab writes it).
  if (pageData.native_solvers) {
    const missing = pageData.native_solvers.filter((s) => !solvers.has(s.name));
    $('native-only').textContent = missing.length === 0 ? 'Every solver of the native build is here.' :
      'Native-only (not in this WebAssembly build: GSL and SUNDIALS are C libraries built for the ' +
      'native binary, and the implicit solvers factor with SUNDIALS\' band LU): ' +
      missing.map((s) => s.name + ' (' + s.family + ')').join(', ') + '.';
  }

  // ---- state, from the query string ----
  const query = new URLSearchParams(location.search);
  const state = { scene: null, params: {}, solvers: [], dt: 0.01, tEnd: 10 };
  function defaultSolvers(scene) {
    const wanted = stepping.filter((s) => fits(s, scene));
    const pick = [];
    for (const s of wanted) if (pick.length < 3 && (s.order === 1 || s.order === 4 || s.symplectic) &&
      !pick.some((p) => solvers.get(p).order === s.order && solvers.get(p).symplectic === s.symplectic)) pick.push(s.name);
    return pick;
  }
  function fits(solver, scene) {
    if (solver.mechanical && scene.positions === 0) return false;
    if (solver.position_only && scene.force_type === 'velocity-dependent') return false;
    return true;
  }
  function readQuery() {
    const name = query.get('scene');
    state.scene = scenes.get(name) || catalog.scenes[0];
    if (name && !scenes.has(name)) status('unknown scene "' + name + '"; the scenes are ' + [...scenes.keys()].join(', '), true);
    state.params = {};
    for (const p of state.scene.parameters) state.params[p.name] = query.has('p.' + p.name) ? query.get('p.' + p.name) : p.text;
    state.solvers = query.has('solvers') ? query.get('solvers').split(',').filter((s) => s).slice(0, SLOTS) : defaultSolvers(state.scene);
    if (query.has('dt')) state.dt = Number(query.get('dt'));
    state.tEnd = query.has('t_end') ? Number(query.get('t_end')) :
      state.scene.period ? Number((10 * state.scene.period).toPrecision(3)) : 10;
  }
  function queryString() {
    const q = new URLSearchParams();
    q.set('scene', state.scene.name);
    for (const p of state.scene.parameters) if (state.params[p.name] !== p.text) q.set('p.' + p.name, state.params[p.name]);
    q.set('solvers', state.solvers.filter((s) => s).join(','));
    q.set('dt', String(state.dt));
    q.set('t_end', String(state.tEnd));
    return q.toString();
  }

  // ---- controls, generated from the catalog ----
  function buildSceneSelect() {
    const sel = $('scene');
    sel.innerHTML = '';
    for (const s of catalog.scenes) sel.add(new Option(s.name, s.name));
    sel.value = state.scene.name;
    sel.onchange = () => {
      state.scene = scenes.get(sel.value);
      state.params = {};
      for (const p of state.scene.parameters) state.params[p.name] = p.text;
      state.solvers = state.solvers.filter((n) => solvers.has(n) && fits(solvers.get(n), state.scene));
      if (state.solvers.length === 0) state.solvers = defaultSolvers(state.scene);
      state.tEnd = state.scene.period ? Number((10 * state.scene.period).toPrecision(3)) : 10;
      buildAll();
      schedule();
    };
  }
  function buildParameters() {
    const box = $('parameters');
    box.innerHTML = '';
    $('scene-summary').textContent = state.scene.summary;
    for (const p of state.scene.parameters) {
      const label = document.createElement('label');
      label.title = p.help + ' (valid: ' + p.range + ')';
      label.append(p.name + ' ');
      let input;
      if (p.choices.length > 0) {
        input = document.createElement('select');
        for (const c of p.choices) input.add(new Option(c, c));
        input.value = state.params[p.name];
        input.onchange = () => { state.params[p.name] = input.value; schedule(); };
      } else {
        input = document.createElement('input');
        input.type = 'text';
        input.value = state.params[p.name];
        input.onchange = () => { state.params[p.name] = input.value.trim(); schedule(); };
      }
      input.dataset.parameter = p.name;
      input.dataset.unit = p.unit;
      label.append(input);
      if (p.unit) label.append(' ' + p.unit);
      const range = document.createElement('span');
      range.className = 'note';
      range.textContent = ' ' + p.range;
      label.append(range);
      box.append(label);
    }
  }
  function buildSolverChoice() {
    const box = $('solver-choice');
    box.innerHTML = '';
    for (let k = 0; k < SLOTS; ++k) {
      const sel = document.createElement('select');
      sel.dataset.slot = k;
      sel.add(new Option('(none)', ''));
      for (const s of stepping) {
        const o = new Option(s.name, s.name);
        if (!fits(s, state.scene)) { o.disabled = true; o.text += ' (does not fit this scene)'; }
        o.title = s.summary + ' — ' + s.properties;
        sel.add(o);
      }
      sel.value = state.solvers[k] || '';
      sel.style.borderColor = COLOURS[k];
      sel.onchange = () => {
        const list = [];
        box.querySelectorAll('select').forEach((x) => list.push(x.value));
        state.solvers = list;
        buildPanels();
        schedule();
      };
      const label = document.createElement('label');
      label.append('solver ' + (k + 1) + ' ', sel);
      box.append(label);
    }
  }
  function buildTimeControls() {
    const slider = $('dt-slider'), dt = $('dt'), tEnd = $('t-end');
    slider.value = Math.log10(state.dt);
    dt.value = String(state.dt);
    tEnd.value = String(state.tEnd);
    $('time-unit').textContent = state.scene.time_unit;
    slider.oninput = () => {
      state.dt = Number(Math.pow(10, Number(slider.value)).toPrecision(3));
      dt.value = String(state.dt);
      schedule();
    };
    dt.onchange = () => { state.dt = Number(dt.value); slider.value = Math.log10(state.dt); schedule(); };
    tEnd.onchange = () => { state.tEnd = Number(tEnd.value); schedule(); };
  }
  function buildPanels() {
    const box = $('panels');
    box.innerHTML = '';
    state.solvers.forEach((name, k) => {
      if (!name) return;
      const div = document.createElement('div');
      div.className = 'panel';
      div.innerHTML = '<h3 style="color:' + COLOURS[k] + '"></h3><canvas width="270" height="270"></canvas><div class="facts"></div>';
      div.querySelector('h3').textContent = name;
      div.dataset.slot = k;
      box.append(div);
    });
  }
  function buildAll() { buildSceneSelect(); buildParameters(); buildSolverChoice(); buildTimeControls(); buildPanels(); }

  // ---- runs ----
  let runs = [], ref = null, pending = false, lastComputeMs = 0;
  // The run with the most rows (one that stopped early has fewer): the time axis and the frames.
  const longest = () => runs.filter((r) => r && !r.error).reduce((a, r) => (!a || r.rows > a.rows ? r : a), null);
  function schedule() {
    if (pending) return;
    pending = true;
    requestAnimationFrame(() => { pending = false; compute(); });
  }
  function settingsText() {
    return state.scene.parameters.filter((p) => state.params[p.name] !== p.text)
      .map((p) => p.name + '=' + state.params[p.name]).join(';');
  }
  function runOne(spec, dt, tEnd) {
    const r = JSON.parse(api.run(state.scene.name, settingsText(), spec, dt, tEnd, MAX_FRAMES));
    if (r.error) return r;
    const ptr = api.frames();
    r.data = new Float64Array(M.HEAPF64.buffer, ptr, r.rows * r.width).slice();
    r.row = (i) => r.data.subarray(i * r.width, (i + 1) * r.width);
    return r;
  }
  function compute() {
    history.replaceState(null, '', '?' + queryString());
    $('share').href = '?' + queryString();
    const t0 = performance.now();
    runs = state.solvers.map((name, k) => name ? Object.assign(runOne(name, state.dt, state.tEnd), { slot: k, name }) : null);
    const first = longest();
    if (first && !first.has_exact && reference && first.rows > 1) {
      // The reference: the declared truth solver at a tight tolerance, sampled at the runs'
      // frames; computed again only when the scene, its settings, the frames or T change.
      const interval = first.row(1)[0] - first.row(0)[0];
      const key = [state.scene.name, settingsText(), interval, state.tEnd].join('|');
      if (!ref || ref.key !== key) {
        const r = runOne(reference.name + ':rtol=1e-10,atol=1e-10', interval, state.tEnd);
        ref = !r.error && !r.failed ? Object.assign(r, { name: reference.name, key }) : null;
      }
    } else {
      ref = null;
    }
    const ms = performance.now() - t0;
    lastComputeMs = ms;
    const errors = runs.filter((r) => r && r.error);
    status(errors.length ? errors.map((r) => r.name + ': ' + r.error).join(' · ') :
      'computed in ' + ms.toFixed(0) + ' ms' + (ref ? '; reference: ' + ref.name + ' at tolerance 1e-10' :
        first && first.has_exact ? '; grey: the exact solution' : ''), errors.length > 0);
    writeFinalStates();
    drawStability();
    drawPlots();
    drawClaims();
    frame = 0;
    if (query.has('at') && first && first.rows > 1) {  // ?at=T: start paused at time T (a still for a slide)
      frame = Math.min(first.rows - 1, Math.max(0, Math.round(Number(query.get('at')) / (first.row(1)[0] - first.row(0)[0]))));
      playing = false;
      $('play').textContent = 'play';
    }
    fitView();
  }
  function writeFinalStates() {
    const out = { scene: state.scene.name, settings: settingsText(), dt: state.dt, t_end: state.tEnd, runs: [] };
    for (const r of runs) if (r) out.runs.push(r.error ? { solver: r.name, error: r.error } :
      { solver: r.name, failed: r.failed, failure: r.failure, t_final: r.t_final, steps: r.steps, final_state: r.final_state });
    $('final-states').textContent = JSON.stringify(out);
    $('final-states').dataset.done = '1';
  }

  // ---- stability: omega_max dt against each solver's limit ----
  function drawStability() {
    const box = $('stability');
    box.innerHTML = '';
    const first = longest();
    if (!first) return;
    const w = first.omega_max;
    if (w === null || w === undefined) {
      box.innerHTML = '<p class="note">This scene declares no highest frequency ω<sub>max</sub>: no stability limit to compare dt with.</p>';
      return;
    }
    const z = w * state.dt;
    const warnings = [], rows = [];
    for (const r of runs) {
      if (!r || r.error) continue;
      const s = solvers.get(r.name);
      const limit = s.limit ? (s.limit.value === 'infinity' ? Infinity : s.limit.value) : null;
      const verdict = limit === null ? 'no declared limit' : z <= limit ? 'below the limit' : 'ABOVE the limit';
      rows.push('<tr><td>' + r.name + '</td><td>' + (limit === null ? '—' : limit === Infinity ? '∞ (stable for every dt)' : String(Number(limit.toPrecision(4)))) +
        '</td><td>' + (s.limit ? s.limit.source : '') + '</td><td>' + verdict + '</td></tr>');
      if (limit !== null && z > limit)
        warnings.push(limit === 0 ?
          r.name + ' is unstable on an undamped oscillation at every dt (its limit is 0): the amplitude grows each step; a smaller dt only slows the growth.' :
          r.name + ': ω_max·dt = ' + z.toPrecision(3) + ' is above its limit ' + Number(limit.toPrecision(4)) +
          ': the fastest oscillation grows every step. Take dt below ' + (limit / w).toPrecision(3) + '.');
    }
    box.innerHTML = warnings.map((t) => '<p class="warning"></p>').join('') +
      '<p>ω<sub>max</sub> = ' + w.toPrecision(4) + ' rad/' + state.scene.time_unit + ', ω<sub>max</sub>·dt = <b>' + z.toPrecision(4) +
      '</b>, against each solver\'s limit on the imaginary axis (where an undamped oscillation puts hλ):</p>' +
      '<table><tr><th>solver</th><th>limit of ω·dt</th><th>from</th><th>here</th></tr>' + rows.join('') + '</table>';
    box.querySelectorAll('.warning').forEach((p, i) => { p.textContent = warnings[i]; });
  }

  // ---- plots ----
  let energyPlot = null, errorPlot = null;
  const TINY = 1e-14;  // a log axis has no 0, and uPlot 1.6's log ticks stop at 1e-16: smaller errors are drawn at 1e-14
  const HUGE = 1e15;   // and at 1e16: larger ones run off the top
  function seriesOf(fn) {
    const first = longest();
    const xs = [];
    for (let i = 0; i < first.rows; ++i) xs.push(first.row(i)[0]);
    const data = [xs], series = [{ label: 't' }];
    for (const r of runs) {
      if (!r || r.error) continue;
      const ys = xs.map((_, i) => i < r.rows ? fn(r, i) : null);
      data.push(ys.map((y) => y === null || !isFinite(y) ? null : Math.max(y, TINY)));
      series.push({ label: r.name, stroke: COLOURS[r.slot], width: 1.5, points: { show: false } });
    }
    return { data, series };
  }
  function makePlot(old, target, d, ylabel) {
    if (old) old.destroy();
    target.innerHTML = '';
    delete target.dataset.yTicks;
    return new uPlot({ width: 420, height: 260, series: d.series, legend: { live: false },
      scales: { x: { time: false }, y: { distr: 3, range: (u, lo, hi) => {
        // Whole decades from TINY to at most HUGE (a blow-up runs off the top), at least one tall:
        // uPlot 1.6's log ticks exist from 1e-16 to 1e16 only (up to 1e20 the axis had none).
        const a = Math.max(TINY, Math.pow(10, Math.floor(Math.log10(lo || TINY))));
        return [a, Math.min(HUGE, Math.max(a * 10, Math.pow(10, Math.ceil(Math.log10(hi || TINY)))))];
      } } },
      axes: [{ label: 't (' + state.scene.time_unit + ')' },
        { label: ylabel, size: 60, values: (u, ticks) => {
          // At most 6 labels, on decades that are multiples of 1, 2, 5 or 10 (uPlot labels
          // every decade of a tall range, 9 px apart on the energy axis of a blow-up).
          const decades = ticks.filter((v) => v !== null).length;
          const every = [1, 2, 5, 10, 20].find((k) => decades / k <= 6) || 20;
          const labels = ticks.map((v) => v === null || Math.round(Math.log10(v)) % every !== 0 ? '' : v.toExponential(0));
          target.dataset.yTicks = labels.filter((l) => l).join(' ');  // read by the browser test
          return labels;
        } }] }, d.data, target);
  }
  function maxDiff(a, b, dim) {
    let m = 0;
    for (let j = 1; j <= dim; ++j) m = Math.max(m, Math.abs(a[j] - b[j]));
    return m;
  }
  function truthRow(r, i) {  // the exact state (columns after the energy) or the reference's row
    if (r.has_exact) return r.row(i).subarray(1 + r.dim + (r.has_energy ? 1 : 0) - 1);
    return ref && i < ref.rows ? ref.row(i) : null;
  }
  function drawPlots() {
    const first = longest();
    if (!first) return;
    if (first.has_energy) {
      energyPlot = makePlot(energyPlot, $('energy-plot'), seriesOf((r, i) => {
        const e0 = r.row(0)[1 + r.dim];
        return Math.abs(r.row(i)[1 + r.dim] - e0) / r.energy_scale;
      }), 'relative energy error');
    } else {
      if (energyPlot) energyPlot.destroy();
      energyPlot = null;
      $('energy-plot').textContent = 'This scene has no energy.';
    }
    if (first.has_exact || ref) {
      $('state-error-caption').textContent = 'State error max_i |s_i − s_i(' + (first.has_exact ? 'exact' : ref.name + ', tol 1e-10') + ')|';
      errorPlot = makePlot(errorPlot, $('error-plot'), seriesOf((r, i) => {
        const t = truthRow(r, i);
        return t ? maxDiff(r.row(i), t, r.dim) : null;
      }), 'state error');
    } else {
      if (errorPlot) errorPlot.destroy();
      errorPlot = null;
      $('error-plot').textContent = 'No exact solution and no reference for this scene.';
    }
  }

  // ---- motion: each solver's panel, the exact or reference motion in grey ----
  // Points of the picture: position components named xK/yK pair up; a lone coordinate is
  // drawn on a horizontal line; a non-mechanical scene's first two components are a point.
  function pointPairs() {
    const names = state.scene.components, n = state.scene.positions || Math.min(2, names.length);
    const pairs = [];
    for (let j = 0; j < n; ++j) {
      if (/^y/.test(names[j]) && names.indexOf('x' + names[j].slice(1)) >= 0 && names.indexOf('x' + names[j].slice(1)) < n) continue;
      const y = /^x/.test(names[j]) ? names.indexOf('y' + names[j].slice(1)) : -1;
      if (y >= 0 && y < n) pairs.push([j, y]);
      else if (state.scene.positions === 0 && n === 2 && j === 0) { pairs.push([0, 1]); break; }
      else pairs.push([j, -1]);
    }
    return pairs;
  }
  let view = null, pairs = [];
  function fitView() {
    pairs = pointPairs();
    let lo = [Infinity, Infinity], hi = [-Infinity, -Infinity];
    const grow = (row) => {
      for (const [a, b] of pairs) {
        const x = row[1 + a], y = b >= 0 ? row[1 + b] : 0;
        if (!isFinite(x) || !isFinite(y)) continue;
        lo = [Math.min(lo[0], x), Math.min(lo[1], y)];
        hi = [Math.max(hi[0], x), Math.max(hi[1], y)];
      }
    };
    const first = longest();
    if (!first) return;
    // The view is the truth's (or the first run's) extent: a solver that leaves it has left the motion.
    for (let i = 0; i < first.rows; ++i) {
      const t = truthRow(first, i);
      if (t) grow(first.has_exact ? Float64Array.of(0, ...t.subarray(1)) : t); else grow(first.row(i));
    }
    if (state.scene.anchored) grow([0, 0, 0]), lo = [Math.min(lo[0], 0), Math.min(lo[1], 0)], hi = [Math.max(hi[0], 0), Math.max(hi[1], 0)];
    if (state.scene.floor) lo[1] = Math.min(lo[1], 0);
    const span = Math.max(hi[0] - lo[0], hi[1] - lo[1], 1e-9) * 1.15;
    view = { cx: (lo[0] + hi[0]) / 2, cy: (lo[1] + hi[1]) / 2, span };
  }
  function drawPicture(ctx, row, colour, offset) {
    const W = ctx.canvas.width, H = ctx.canvas.height, s = W / view.span;
    const X = (x) => W / 2 + (x - view.cx) * s, Y = (y) => H / 2 - (y - view.cy) * s;
    ctx.strokeStyle = colour;
    ctx.fillStyle = colour;
    const pts = pairs.map(([a, b]) => [row[offset + a], b >= 0 ? row[offset + b] : 0]);
    if (state.scene.anchored) {
      ctx.beginPath();
      ctx.moveTo(X(0), Y(0));
      for (const [x, y] of pts) ctx.lineTo(X(x), Y(y));
      ctx.stroke();
    }
    const r = pts.length > 20 ? 1.5 : 4;
    for (const [x, y] of pts) {
      ctx.beginPath();
      ctx.arc(X(x), Y(y), r, 0, 2 * Math.PI);
      ctx.fill();
    }
    return { X, Y };
  }
  function drawPanels(i) {
    document.querySelectorAll('#panels .panel').forEach((div) => {
      const r = runs[Number(div.dataset.slot)];
      const ctx = div.querySelector('canvas').getContext('2d');
      ctx.clearRect(0, 0, ctx.canvas.width, ctx.canvas.height);
      if (!r || r.error) { div.querySelector('.facts').textContent = r ? r.error : ''; return; }
      const k = Math.min(i, r.rows - 1);
      const t = truthRow(r, Math.min(i, (r.has_exact ? r.rows : ref ? ref.rows : 0) - 1));
      const offset = r.has_exact ? 1 + r.dim + (r.has_energy ? 1 : 0) : 1;
      // Trails of the last point: the truth's whole path in grey, the solver's so far in colour.
      const last = pairs[pairs.length - 1];
      const trail = (get, count, colour, off) => {
        const W = ctx.canvas.width, H = ctx.canvas.height, sc = W / view.span;
        ctx.strokeStyle = colour;
        ctx.lineWidth = 1;
        ctx.beginPath();
        for (let j = 0; j < count; ++j) {
          const row = get(j), x = row[off + last[0]], y = last[1] >= 0 ? row[off + last[1]] : 0;
          if (!isFinite(x) || !isFinite(y)) break;
          const px = W / 2 + (x - view.cx) * sc, py = H / 2 - (y - view.cy) * sc;
          j === 0 ? ctx.moveTo(px, py) : ctx.lineTo(px, py);
        }
        ctx.stroke();
      };
      if (r.has_exact) trail((j) => r.row(j), r.rows, '#d0d0d0', offset);
      else if (ref) trail((j) => ref.row(j), ref.rows, '#d0d0d0', 1);
      trail((j) => r.row(j), k + 1, COLOURS[r.slot] + '80', 1);
      if (t) drawPicture(ctx, r.has_exact ? r.row(Math.min(i, r.rows - 1)) : t, GREY, r.has_exact ? offset : 1);
      const m = drawPicture(ctx, r.row(k), COLOURS[r.slot], 1);
      if (state.scene.floor) { ctx.strokeStyle = '#444'; ctx.beginPath(); ctx.moveTo(0, m.Y(0)); ctx.lineTo(ctx.canvas.width, m.Y(0)); ctx.stroke(); }
      div.querySelector('.facts').textContent = 't = ' + r.row(k)[0].toPrecision(4) + ' ' + state.scene.time_unit +
        (r.failed ? ' · stopped at t = ' + r.failure_time.toPrecision(4) + ': ' + r.failure : '') + ' · ' + r.steps + ' steps';
    });
  }
  function drawPhase(i) {
    const c = $('phase'), ctx = c.getContext('2d');
    ctx.clearRect(0, 0, c.width, c.height);
    const first = longest();
    if (!first) return;
    const n = state.scene.positions;
    const a = 0, b = n > 0 ? n : Math.min(1, first.dim - 1);
    $('phase-caption').textContent = 'Phase portrait: ' + state.scene.components[b] + ' against ' + state.scene.components[a];
    let lo = [Infinity, Infinity], hi = [-Infinity, -Infinity];
    const source = first.has_exact ? (j) => first.row(j).subarray(1 + first.dim + (first.has_energy ? 1 : 0) - 1) : ref ? (j) => ref.row(j) : (j) => first.row(j);
    const rows = first.has_exact ? first.rows : ref ? ref.rows : first.rows;
    for (let j = 0; j < rows; ++j) {
      const row = source(j);
      lo = [Math.min(lo[0], row[1 + a]), Math.min(lo[1], row[1 + b])];
      hi = [Math.max(hi[0], row[1 + a]), Math.max(hi[1], row[1 + b])];
    }
    const pad = [(hi[0] - lo[0]) * 0.2 + 1e-12, (hi[1] - lo[1]) * 0.2 + 1e-12];
    const X = (x) => 40 + (x - lo[0] + pad[0]) / (hi[0] - lo[0] + 2 * pad[0]) * (c.width - 50);
    const Y = (y) => c.height - 25 - (y - lo[1] + pad[1]) / (hi[1] - lo[1] + 2 * pad[1]) * (c.height - 35);
    ctx.fillStyle = '#444';
    ctx.font = '11px sans-serif';
    ctx.fillText(state.scene.components[a] + ' from ' + lo[0].toPrecision(3) + ' to ' + hi[0].toPrecision(3), 45, c.height - 6);
    ctx.save(); ctx.translate(12, c.height - 30); ctx.rotate(-Math.PI / 2);
    ctx.fillText(state.scene.components[b] + ' from ' + lo[1].toPrecision(3) + ' to ' + hi[1].toPrecision(3), 0, 0);
    ctx.restore();
    const path = (get, count, colour, upto) => {
      ctx.strokeStyle = colour;
      ctx.beginPath();
      for (let j = 0; j < Math.min(count, upto + 1); ++j) {
        const row = get(j);
        if (!isFinite(row[1 + a]) || !isFinite(row[1 + b])) break;
        j === 0 ? ctx.moveTo(X(row[1 + a]), Y(row[1 + b])) : ctx.lineTo(X(row[1 + a]), Y(row[1 + b]));
      }
      ctx.stroke();
    };
    if (first.has_exact || ref) path(source, rows, GREY, rows);
    for (const r of runs) if (r && !r.error) path((j) => r.row(j), r.rows, COLOURS[r.slot], i);
  }

  // ---- what the course says ----
  function drawClaims() {
    const box = $('claims');
    const chosen = new Set(state.solvers.filter((s) => s));
    const relevant = claims.filter((c) => (c.solvers || []).some((s) => chosen.has(s)));
    if (claims.length === 0) { box.innerHTML = '<p class="note">No claims in this page (write it with <code>solverlab lab --out DIR</code>).</p>'; return; }
    box.innerHTML = '';
    if (relevant.length === 0) box.innerHTML = '<p class="note">No claim of the course names these solvers.</p>';
    for (const c of relevant) {
      const div = document.createElement('div');
      div.className = 'claim';
      div.innerHTML = '<div><b></b> <q></q></div><div><span class="verdict"></span> <span class="detail"></span></div><div class="note evidence"></div>';
      div.querySelector('b').textContent = c.slide + ':';
      div.querySelector('q').textContent = c.quote;
      div.querySelector('.verdict').textContent = c.verdict;
      div.querySelector('.detail').textContent = c.detail;
      const ev = Object.entries(c.evidence || {}).slice(0, 4).map(([k, v]) => k + ' = ' + (typeof v === 'number' ? v.toPrecision(4) : v));
      div.querySelector('.evidence').textContent = (c.statement || '') + (ev.length ? ' Evidence: ' + ev.join('; ') + '.' : '') + ' (claim ' + c.id + ')';
      box.append(div);
    }
  }

  // ---- animation ----
  let frame = 0, playing = true, lastTime = 0;
  const frameTimes = [], frameIntervals = [];
  const measure = Number(query.get('measure_frames') || 0);
  function tick(now) {
    const t0 = performance.now();
    const first = longest();
    if (first) {
      drawPanels(frame);
      drawPhase(frame);
      if (playing) frame = (frame + 1) % first.rows;
    }
    if (measure > 0 && frameTimes.length < measure) {
      frameTimes.push(performance.now() - t0);
      if (lastTime) frameIntervals.push(now - lastTime);
      if (frameTimes.length === measure) {
        const median = (a) => a.slice().sort((x, y) => x - y)[Math.floor(a.length / 2)];
        $('frame-times').textContent = JSON.stringify({ frames: measure, median_work_ms: median(frameTimes),
          max_work_ms: Math.max(...frameTimes), median_interval_ms: median(frameIntervals), compute_ms: lastComputeMs });
        $('frame-times').dataset.done = '1';
      }
    }
    lastTime = now;
    requestAnimationFrame(tick);
  }
  $('play').onclick = () => { playing = !playing; $('play').textContent = playing ? 'pause' : 'play'; };

  readQuery();
  buildAll();
  compute();
  requestAnimationFrame(tick);

  // ?step_seconds=SOLVER,SOLVER&repeat=N: each solver's seconds per step on this scene at
  // this dt and T (the median of N timed runs, as `solverlab score --repeat N` times them),
  // for docs/performance.md's wasm column.
  if (query.has('step_seconds')) {
    const out = {};
    for (const s of query.get('step_seconds').split(','))
      out[s] = api.stepSeconds(state.scene.name, settingsText(), s, state.dt, state.tEnd, Number(query.get('repeat') || 7));
    $('step-times').textContent = JSON.stringify(out);
    $('step-times').dataset.done = '1';
  }
})();
