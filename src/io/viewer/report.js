// armtraj experiment report: the convergence bands (paper Fig. 9) and the final times' box plots (Table 5) of every
// optimizer, per mode and joint group, from the #report-data element (times in s). Text through textContent only.
(function () {
  'use strict';
  const data = JSON.parse(document.getElementById('report-data').textContent);
  const $ = (id) => document.getElementById(id);
  const COLORS = ['#1565c0', '#c62828', '#2e7d32', '#ef6c00', '#6a1b9a', '#00838f', '#4e342e', '#546e7a'];
  const fade = (c) => c + '33';
  const state = { cell: 0, axis: 'iterations' };

  data.cells.forEach((c, i) => $('cell').add(new Option(`${c.mode} · ${c.group}`, String(i))));
  const convergence = new Chart($('convergence').getContext('2d'), {
    type: 'line', data: { datasets: [] },
    options: {
      animation: false, parsing: false, maintainAspectRatio: false,
      interaction: { mode: 'nearest', intersect: false },
      elements: { point: { radius: 0 }, line: { borderWidth: 2 } },
      scales: { x: { type: 'linear', title: { display: true } }, y: { title: { display: true, text: 'best total time [s]' } } },
      plugins: { title: { display: true }, legend: { labels: { filter: (item) => !item.text.startsWith('_') } } },
    },
  });
  const boxes = new Chart($('boxes').getContext('2d'), {
    type: 'bar', data: { labels: [], datasets: [] },
    options: {
      animation: false, maintainAspectRatio: false,
      scales: { x: { stacked: false }, y: { title: { display: true, text: 'final total time [s]' } } },
      plugins: { title: { display: true } },
    },
  });

  function drawConvergence(cell) {
    const sets = [];
    data.algorithms.forEach((a, i) => {
      const band = cell.algorithms[a.name][state.axis];
      const pts = (ys) => band.x.map((x, k) => ({ x: x, y: ys[k] }));
      sets.push({ label: `_q3 ${a.name}`, data: pts(band.q3), borderColor: 'transparent', backgroundColor: fade(COLORS[i % 8]),
                  fill: '+1', borderWidth: 0 });
      sets.push({ label: `_q1 ${a.name}`, data: pts(band.q1), borderColor: 'transparent', borderWidth: 0 });
      sets.push({ label: `${a.label} (median, quartiles shaded)`, data: pts(band.median), borderColor: COLORS[i % 8],
                  backgroundColor: COLORS[i % 8] });
    });
    if (cell.optimum !== null) {
      const xs = cell.algorithms[data.algorithms[0].name][state.axis].x;
      sets.push({ label: 'certified optimum', data: [{ x: xs[0], y: cell.optimum }, { x: xs[xs.length - 1], y: cell.optimum }],
                  borderColor: '#000', borderDash: [6, 4], borderWidth: 1 });
    }
    convergence.data.datasets = sets;
    convergence.options.scales.x.title.text = state.axis === 'iterations' ? 'iteration' : 'evaluations';
    convergence.options.plugins.title.text = `convergence — ${cell.mode}, ${cell.group} (${data.seeds} seeds)`;
    convergence.update('none');
  }
  function drawBoxes(cell) {
    const labels = data.algorithms.map((a) => a.label);
    const box = (a) => cell.algorithms[a.name].box;
    const sets = [
      { label: 'min – max', data: data.algorithms.map((a) => [box(a).min, box(a).max]), backgroundColor: '#90a4ae',
        barPercentage: 0.08, grouped: false },
      { label: 'quartiles', data: data.algorithms.map((a) => [box(a).q1, box(a).q3]),
        backgroundColor: data.algorithms.map((a, i) => fade(COLORS[i % 8])),
        borderColor: data.algorithms.map((a, i) => COLORS[i % 8]), borderWidth: 1.5, barPercentage: 0.5, grouped: false },
      { type: 'scatter', label: 'median', data: data.algorithms.map((a, i) => ({ x: labels[i], y: box(a).median })),
        pointStyle: 'line', pointRadius: 18, borderWidth: 3, borderColor: '#000' },
      { type: 'scatter', label: 'each seed', pointRadius: 2.5, backgroundColor: '#37474f',
        data: [].concat(...data.algorithms.map((a, i) => cell.algorithms[a.name].finals.map((y) => ({ x: labels[i], y: y })))) },
    ];
    if (cell.optimum !== null)
      sets.push({ type: 'line', label: 'certified optimum', data: labels.map(() => cell.optimum), borderColor: '#000',
                  borderDash: [6, 4], borderWidth: 1, pointRadius: 0 });
    const values = [].concat(...data.algorithms.map((a) => [box(a).min, box(a).max]), cell.optimum === null ? [] : [cell.optimum]);
    const lo = Math.min(...values), hi = Math.max(...values), pad = Math.max(0.05 * (hi - lo), 1e-4 * Math.abs(hi));
    boxes.options.scales.y.min = lo - pad;  // the boxes' range, not from 0
    boxes.options.scales.y.max = hi + pad;
    boxes.data.labels = labels;
    boxes.data.datasets = sets;
    boxes.options.plugins.title.text = `final times — ${cell.mode}, ${cell.group} (50 × 50)`;
    boxes.update('none');
  }
  function select(i) {
    state.cell = Math.min(Math.max(i | 0, 0), data.cells.length - 1);
    $('cell').value = String(state.cell);
    const cell = data.cells[state.cell];
    drawConvergence(cell);
    drawBoxes(cell);
  }
  $('cell').addEventListener('change', (e) => select(Number(e.target.value)));
  $('axis').addEventListener('change', (e) => { state.axis = e.target.value; select(state.cell); });
  document.title = `armtraj experiment · ${data.task}`;
  $('title').textContent = `armtraj experiment · ${data.task}`;
  $('subtitle').textContent = `${data.seeds} seeds · ${data.algorithms.map((a) => a.label).join(', ')}`;
  $('footer').textContent = `armtraj ${data.armtraj} · times in s · physical lower bound of the cycle ${data.bound_s} s`;
  select(0);

  // The test hook: what the charts hold.
  window.armtrajReport = {
    cells: data.cells.map((c) => `${c.mode} · ${c.group}`),
    select: (i) => { select(i); return state.cell; },
    /// The median curve drawn for each optimizer: [[x, y], …] per optimizer name.
    medians: () => Object.fromEntries(data.algorithms.map((a, i) =>
      [a.name, convergence.data.datasets[3 * i + 2].data.map((p) => [p.x, p.y])])),
    /// The box drawn for each optimizer: [q1, median, q3].
    boxes: () => Object.fromEntries(data.algorithms.map((a, i) =>
      [a.name, [boxes.data.datasets[1].data[i][0], boxes.data.datasets[2].data[i].y, boxes.data.datasets[1].data[i][1]]])),
    ready: true,
  };
})();
