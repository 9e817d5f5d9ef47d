// The report page: everything comes from window.TEXGRAPH_REPORT (data.js, written by graphrun). Scripts,
// not fetch(): a page opened from file:// may load scripts beside it but not read files with fetch().
'use strict';
(function () {
  const R = window.TEXGRAPH_REPORT;
  // State a test (or a curious user in the console) can read.
  const page = (window.TEXGRAPH_PAGE = { model: { state: 'none' } });
  const byId = new Map(R.nodes.map((n) => [n.id, n]));

  function el(tag, attrs, ...children) {
    const e = document.createElement(tag);
    for (const [k, v] of Object.entries(attrs || {})) {
      if (k === 'class') e.className = v;
      else if (k.startsWith('on')) e.addEventListener(k.slice(2), v);
      else e.setAttribute(k, v);
    }
    for (const c of children) e.append(c instanceof Node ? c : document.createTextNode(String(c)));
    return e;
  }
  const svgEl = (tag, attrs) => {
    const e = document.createElementNS('http://www.w3.org/2000/svg', tag);
    for (const [k, v] of Object.entries(attrs || {})) e.setAttribute(k, v);
    return e;
  };
  const num = (v, digits = 4) => (Number.isInteger(v) ? String(v) : Number(v).toPrecision(digits));
  const ms = (s) => (s * 1000).toFixed(1) + ' ms';
  const bytes = (b) => (b >= 1 << 20 ? (b / (1 << 20)).toFixed(1) + ' MiB' : b >= 1024 ? (b / 1024).toFixed(1) + ' KiB' : b + ' B');
  const images = () => R.nodes.flatMap((n) => n.outputs.filter((o) => o.image).map((o) => ({ node: n, port: o })));
  const bust = '?g=' + R.run.generation;

  // ---- header
  document.getElementById('title').textContent = 'texgraph report: ' + R.run.graph.split('/').pop();
  const summary = document.getElementById('summary');
  summary.append(
    el('b', {}, `${R.run.computed} computed, ${R.run.hits} cache hits`), ` of ${R.nodes.length} nodes in `,
    el('b', {}, R.run.total_seconds.toFixed(3) + ' s'), ` · ${R.warnings.length} warning(s) · written ${R.run.written}`,
    ` · graphrun ${R.run.version}` + (R.run.watch ? ' · watching: this page reloads when the graph is re-run' : ''));
  if (R.run.sets.length) summary.append(el('div', {}, 'settings: ' + R.run.sets.join('  ')));
  if (R.run.description) summary.append(el('div', {}, R.run.description));

  // ---- graph: columns by longest path from the sources, rows ordered by their inputs' rows
  const W = 150, H = 40, DX = 184, DY = 52, PAD = 14;
  const rank = new Map();
  for (const n of R.nodes) {  // R.nodes is in topological order
    let r = 0;
    for (const i of n.inputs) if (rank.has(i.from)) r = Math.max(r, rank.get(i.from) + 1);
    rank.set(n.id, r);
  }
  const columns = [];
  for (const n of R.nodes) (columns[rank.get(n.id)] ||= []).push(n);
  const row = new Map();
  columns.forEach((col, c) => {
    if (c > 0) {
      const key = (n) => {
        const rows = n.inputs.filter((i) => row.has(i.from)).map((i) => row.get(i.from));
        return rows.length ? rows.reduce((a, b) => a + b, 0) / rows.length : 0;
      };
      col.sort((a, b) => key(a) - key(b));
    }
    col.forEach((n, r) => row.set(n.id, r));
  });
  const rowsMax = Math.max(...columns.map((c) => c.length));
  const pos = new Map();
  columns.forEach((col, c) => {
    const offset = ((rowsMax - col.length) * DY) / 2;
    col.forEach((n, r) => pos.set(n.id, { x: PAD + c * DX, y: PAD + offset + r * DY }));
  });
  const svgW = PAD * 2 + (columns.length - 1) * DX + W, svgH = PAD * 2 + (rowsMax - 1) * DY + H;
  // Scaled to the page's width (never above its natural size), so the whole graph is in view.
  const svg = svgEl('svg', { viewBox: `0 0 ${svgW} ${svgH}`, style: `max-width:${svgW}px` });
  for (const n of R.nodes)
    for (const i of n.inputs) {
      const a = pos.get(i.from), b = pos.get(n.id);
      if (!a) continue;
      const x1 = a.x + W, y1 = a.y + H / 2, x2 = b.x, y2 = b.y + H / 2, mx = (x1 + x2) / 2;
      const path = svgEl('path', { class: 'edge', d: `M${x1},${y1} C${mx},${y1} ${mx},${y2} ${x2},${y2}` });
      path.append(svgEl('title'));
      path.firstChild.textContent = `${i.from}${i.from_port ? '.' + i.from_port : ''} → ${n.id}.${i.port}`;
      svg.append(path);
    }
  const boxes = new Map();
  for (const n of R.nodes) {
    const p = pos.get(n.id);
    const g = svgEl('g', { class: 'gnode' + (n.is_output ? ' output' : ''), transform: `translate(${p.x},${p.y})`, 'data-node': n.id });
    g.append(svgEl('rect', { width: W, height: H, fill: n.cache === 'computed' ? 'var(--computed)' : 'var(--hit)' }));
    const t1 = svgEl('text', { x: 8, y: 17 });
    t1.textContent = n.id;
    const t2 = svgEl('text', { x: 8, y: 33, class: 'type' });
    t2.textContent = `${n.type} · ${n.cache === 'computed' ? ms(n.seconds) : n.source}`;
    g.append(t1, t2);
    g.addEventListener('click', () => select(n.id));
    boxes.set(n.id, g);
    svg.append(g);
  }
  document.getElementById('graph').append(svg);

  // ---- node details
  function select(id) {
    const n = byId.get(id);
    if (!n) return;
    for (const [k, g] of boxes) g.classList.toggle('selected', k === id);
    if (location.hash !== '#' + id) history.replaceState(null, '', '#' + id);
    const d = document.getElementById('details');
    d.replaceChildren(
      el('h3', {}, `${n.id} (${n.type})`),
      el('p', {}, n.doc || n.type_doc),
      el('p', {}, `${n.cache === 'computed' ? 'computed' : 'cache hit (' + n.source + ')'} in ${ms(n.seconds)}, ${bytes(n.bytes)}: ${n.summary}`));
    if (n.inputs.length)
      d.append(el('p', {}, 'inputs: ' + n.inputs.map((i) => `${i.port} ← ${i.from}${i.from_port ? '.' + i.from_port : ''}`).join(', ')));
    d.append(el('div', {}, 'params:'), el('pre', {}, JSON.stringify(n.params, null, 1)));
    for (const o of n.outputs) {
      const box = el('div', {}, el('b', {}, `output ${o.name}`), ` (${o.type}): ${o.summary || 'not in hand'}`);
      if (o.image) box.append(imageTable(o.image), el('img', { src: o.image.thumbnail + bust, alt: `${n.id}.${o.name}` }));
      if (o.files) for (const f of o.files) box.append(el('div', {}, el('a', { href: '../' + f.path }, f.path), ` ${bytes(f.bytes)}`));
      if (o.contacts) box.append(contactsTable(o.contacts.pairs));
      d.append(box);
    }
  }

  function imageTable(im) {
    const names = im.channels === 1 ? ['v'] : im.channels === 2 ? ['v', 'a'] : ['r', 'g', 'b', 'a', 'e', 'f'];
    const t = el('table', {}, el('tr', {}, el('th', {}, 'ch'), el('th', {}, 'min'), el('th', {}, 'max'), el('th', {}, 'mean'), el('th', {}, 'nonzero')));
    im.channel_stats.forEach((c, i) =>
      t.append(el('tr', {}, el('td', {}, names[i] || i), el('td', { class: 'num' }, num(c.min)), el('td', { class: 'num' }, num(c.max)),
        el('td', { class: 'num' }, num(c.mean)), el('td', { class: 'num' }, ((100 * c.nonzero) / (im.width * im.height * im.tiles)).toFixed(1) + '%'))));
    const bad = im.channel_stats.reduce((a, c) => a + c.non_finite, 0);
    if (bad) t.append(el('tr', {}, el('td', { colspan: 5 }, `${bad} NaN or infinite values`)));
    return t;
  }

  function contactsTable(rows) {
    const t = el('table', {}, el('tr', {}, el('th', {}, 'node'), el('th', {}, 'pair'), el('th', {}, 'scratcher'), el('th', {}, 'scratchee'), el('th', {}, 'contacts')));
    for (const r of rows)
      t.append(el('tr', {}, el('td', {}, r.node), el('td', { class: 'num' }, r.pair), el('td', {}, r.scratcher ?? '?'),
        el('td', {}, r.scratchee ?? '?'), el('td', { class: 'num' }, r.contacts.toLocaleString('en'))));
    return t;
  }

  // ---- images
  const grid = document.getElementById('images');
  const list = images();
  if (!list.length) grid.append(el('p', { class: 'none' }, 'No image values in this run.'));
  for (const { node, port } of list) {
    const im = port.image;
    const range = im.role === 'data' ? ` · shown ${num(im.shown_range[0])} (black) to ${num(im.shown_range[1])} (white)` : ' · sRGB';
    grid.append(el('div', { class: 'card', onclick: () => select(node.id) },
      el('h3', {}, `${node.id}${node.outputs.length > 1 ? '.' + port.name : ''}`),
      el('div', { class: 'thumb' }, el('img', { src: im.thumbnail + bust, alt: `${node.id}.${port.name}`, class: 'thumbnail' })),
      el('div', { class: 'meta' }, `${im.width}×${im.height}×${im.channels} ${im.role}${im.tiles > 1 ? `, ${im.tiles} UDIM tiles` : ''}${range}`),
      imageTable(im)));
  }

  // ---- warnings, contacts, timings
  const warnings = document.getElementById('warnings');
  if (!R.warnings.length) warnings.append(el('p', { class: 'none' }, 'No warnings.'));
  for (const w of R.warnings)
    warnings.append(el('div', { class: 'warning' }, el('b', {}, `${w.node} (${w.type})`), ': ' + w.message));
  const contacts = document.getElementById('contacts');
  contacts.append(R.contacts.length ? contactsTable(R.contacts) : el('p', { class: 'none' }, 'No contact values in this run.'));
  const slowest = Math.max(1e-9, ...R.nodes.map((n) => n.seconds));
  const timings = el('table', {}, el('tr', {}, ...['node', 'type', 'cache', 'from', 'time', '', 'size', 'value'].map((h) => el('th', {}, h))));
  for (const n of [...R.nodes].sort((a, b) => b.seconds - a.seconds))
    timings.append(el('tr', { onclick: () => select(n.id) }, el('td', {}, n.id), el('td', {}, n.type), el('td', {}, n.cache), el('td', {}, n.source),
      el('td', { class: 'num' }, ms(n.seconds)),
      el('td', {}, el('span', { class: 'bar ' + n.cache, style: `width:${Math.max(1, (160 * n.seconds) / slowest)}px` })),
      el('td', { class: 'num' }, bytes(n.bytes)), el('td', {}, n.summary)));
  document.getElementById('timings').append(timings);

  // ---- heat-map legend: the value each colour of the heat map stands for
  const L = R.heat_legend;
  if (L) {
    const how = L.normalize === 'percentile' ? `the ${L.percentile}th percentile of the texels with contacts`
      : L.normalize === 'max' ? 'the largest value' : 'a fixed value';
    const ticks = [0, 0.25, 0.5, 0.75, 1].map((t) => el('span', { style: `left:${100 * t}%` }, (t === 1 ? '\u2265 ' : '') + num(t * L.norm, 3)));
    document.getElementById('heat-legend').append(el('div', { class: 'panel heat-legend' },
      el('div', {}, el('b', {}, 'Heat map'), ` (${L.node}, ${L.map}): filtered contacts per texel; the top colour is ${how}, ` +
        `${num(L.norm)}, and everything above it. Transparent: no contact.`),
      el('div', { class: 'ramp', style: `background:linear-gradient(to right, ${L.stops.join(', ')})` }),
      el('div', { class: 'ticks' }, ...ticks)));
    page.legend = { norm: L.norm, map: L.map, stops: L.stops.length };
  }

  // ---- 3D view
  const model = document.getElementById('model');
  const loadScript = (src) => new Promise((resolve, reject) => {
    const s = el('script', { src });
    s.onload = resolve;
    s.onerror = () => reject(new Error('cannot load ' + src));
    document.head.append(s);
  });
  if (!R.model) {
    model.append(el('p', { class: 'none' }, 'This run wrote no .glb model (and there is no model.glb in the output folder).'));
  } else if (!R.model_viewer) {
    page.model.state = 'no viewer';
    model.append(el('p', { class: 'none' }, `${R.model.file}: no 3D view, @google/model-viewer was not found when this report was ` +
      'written (tools/install-report-deps.sh installs it).'));
  } else {
    page.model.state = 'loading';
    Promise.all([loadScript(R.model_viewer), loadScript('model.js'), loadScript('textures.js')]).then(showModel).catch((e) => {
      page.model = { state: 'error', message: String(e) };
      model.append(el('p', { class: 'warning' }, String(e)));
    });
  }

  function dataUrlToBlobUrl(url, type) {
    const bin = atob(url.slice(url.indexOf(',') + 1));
    const a = new Uint8Array(bin.length);
    for (let i = 0; i < bin.length; ++i) a[i] = bin.charCodeAt(i);
    return URL.createObjectURL(new Blob([a], { type }));
  }

  function showModel() {
    const viewer = el('model-viewer', { 'camera-controls': '', autoplay: '', 'shadow-intensity': '0.8', exposure: '1.1',
      'environment-image': 'neutral', 'camera-orbit': '20deg 60deg 80%', alt: 'the scratched model', 'interaction-prompt': 'none' });
    const albedo = el('button', { class: 'active' }, 'albedo');
    const heat = el('button', {}, 'heat map');
    const info = el('span', { class: 'meta' }, ` ${R.model.file}, ${bytes(R.model.bytes)}` + (R.model.written_by_run ? '' : ' (found in the output folder, not written by this run)'));
    if (!window.TEXGRAPH_HEAT_TEXTURE) heat.disabled = true;
    model.append(el('div', { class: 'toolbar' }, albedo, heat, info), viewer);
    let heatTexture = null;
    const originals = new Map();
    async function show(useHeat) {
      albedo.classList.toggle('active', !useHeat);
      heat.classList.toggle('active', useHeat);
      if (useHeat && !heatTexture) heatTexture = await viewer.createTexture(window.TEXGRAPH_HEAT_TEXTURE);
      let swapped = 0;
      for (const m of viewer.model.materials) {
        // A material only a variant uses (the model's heat-map variant) is loaded on first use.
        await m.ensureLoaded();
        const slot = m.pbrMetallicRoughness.baseColorTexture;
        if (!originals.has(m)) originals.set(m, slot.texture);
        if (!originals.get(m)) continue;  // an untextured part (the scratcher) keeps its colour
        slot.setTexture(useHeat ? heatTexture : originals.get(m));
        ++swapped;
      }
      page.model.showing = useHeat ? 'heat' : 'albedo';
      page.model.swapped = swapped;
    }
    albedo.addEventListener('click', () => show(false));
    heat.addEventListener('click', () => show(true));
    page.model.show = show;
    viewer.addEventListener('load', () => {
      page.model = Object.assign(page.model, { state: 'loaded', animations: viewer.availableAnimations, show });
      viewer.play();
    });
    viewer.addEventListener('error', (e) => {
      page.model = { state: 'error', message: JSON.stringify(e.detail && e.detail.type) };
    });
    viewer.src = dataUrlToBlobUrl(window.TEXGRAPH_MODEL, 'model/gltf-binary');
  }

  // ---- watch mode: version.js changes with every evaluation; reload then, keeping the selected node
  if (R.run.watch)
    setInterval(() => {
      const s = el('script', { src: 'version.js?t=' + Date.now() });
      s.onload = () => {
        s.remove();
        if (window.TEXGRAPH_REPORT_TOKEN && window.TEXGRAPH_REPORT_TOKEN !== R.run.token) location.reload();
      };
      s.onerror = () => s.remove();
      document.head.append(s);
    }, 500);

  if (location.hash.length > 1) select(decodeURIComponent(location.hash.slice(1)));
})();
