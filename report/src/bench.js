// report.html of a benchmark, from the rows of its runs.csv: success per method and solver, the distribution
// of compute time (empirical CDF, log time), and T per task. The header and the table of figures are static
// HTML written by the C++ side.
import 'uplot/dist/uPlot.min.css';
import uPlot from 'uplot';
import { el, pageData, palette } from './data.js';

// The rows per method (and solver, when several ran), in the summary's column order.
function groups(data) {
  const by = new Map(data.groups.map((g) => [g, []]));
  for (const r of data.rows) {
    if (!by.has(r.group)) by.set(r.group, []);
    by.get(r.group).push(r);
  }
  return [...by.entries()].filter(([, rows]) => rows.length > 0);
}

function ecdfChart(parent, grouped, width) {
  // One x array for all series: every compute time of every group, each series stepping up at its own.
  const all = [...new Set(grouped.flatMap(([, rows]) => rows.map((r) => r.compute_s)))]
    .filter((x) => x > 0).sort((a, b) => a - b);
  const series = [{ label: 'compute [s]' }];
  const data = [all];
  grouped.forEach(([key, rows], i) => {
    const times = rows.map((r) => r.compute_s).sort((a, b) => a - b);
    let j = 0;
    data.push(all.map((x) => {
      while (j < times.length && times[j] <= x) ++j;
      return j / times.length;
    }));
    series.push({ label: key, stroke: palette[i % palette.length], width: 2, points: { show: false } });
  });
  return new uPlot({
    width, height: 280, series,
    scales: { x: { time: false, distr: 3 }, y: { range: [0, 1] } },
    axes: [{ label: 'compute time [s] (log)' }, { label: 'fraction of runs' }],
  }, data, parent);
}

function durationChart(parent, grouped, width) {
  const tasks = [...new Set(grouped.flatMap(([, rows]) => rows.map((r) => r.task)))].sort((a, b) => a - b);
  const series = [{ label: 'task' }];
  const data = [tasks];
  grouped.forEach(([key, rows], i) => {
    // The median T of the task's successful runs; null where none succeeded.
    data.push(tasks.map((task) => {
      const ts = rows.filter((r) => r.task === task && r.success).map((r) => r.duration_s).sort((a, b) => a - b);
      return ts.length ? ts[Math.floor((ts.length - 1) / 2)] : null;
    }));
    series.push({ label: key, stroke: palette[i % palette.length], width: 0,
      points: { show: true, size: 6, fill: palette[i % palette.length] } });
  });
  return new uPlot({
    width, height: 280, series,
    scales: { x: { time: false } },
    axes: [{ label: 'task' }, { label: 'T [s] (median of successful runs)' }],
  }, data, parent);
}

function main() {
  const data = pageData();
  const app = document.getElementById('app');
  if (!data || !app) return;
  const grouped = groups(data);
  const width = Math.max(360, app.clientWidth - 8);
  const cdf = el('section', { id: 'compute-cdf' });
  const dur = el('section', { id: 'duration-per-task' });
  app.append(el('h2', {}, 'Compute time per method and solver'), cdf,
    el('h2', {}, 'Duration T per task'), dur);
  const charts = [ecdfChart(cdf, grouped, width), durationChart(dur, grouped, width)];
  window.addEventListener('resize', () => {
    for (const c of charts) c.setSize({ width: Math.max(360, app.clientWidth - 8), height: c.height });
  });
  document.body.dataset.ready = '1';
}

main();
