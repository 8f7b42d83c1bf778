// One uPlot chart per constraint family against its limit, over time, linked to the replay's time: a vertical
// line at the current time, a click on a chart moves the replay there, and the bins where the verifier's rule
// is broken (at any physics step inside the bin) shaded red.
import uPlot from 'uplot';
import { el, float32s, mask, palette } from './data.js';

function shadingPlugin(shade) {
  return {
    hooks: {
      drawClear: [(u) => {
        if (!shade.some((s) => s)) return;
        const { ctx } = u;
        const { top, height } = u.bbox;
        const xs = u.data[0];
        ctx.save();
        ctx.fillStyle = 'rgba(220, 40, 40, 0.18)';
        for (let i = 0; i < xs.length; ++i) {
          if (!shade[i]) continue;
          const a = u.valToPos(i > 0 ? 0.5 * (xs[i - 1] + xs[i]) : xs[i], 'x', true);
          const b = u.valToPos(i + 1 < xs.length ? 0.5 * (xs[i] + xs[i + 1]) : xs[i], 'x', true);
          ctx.fillRect(a, top, Math.max(b - a, 2), height);
        }
        ctx.restore();
      }],
    },
  };
}

function limitPlugin(lines) {
  return {
    hooks: {
      draw: [(u) => {
        const { ctx } = u;
        const { left, width } = u.bbox;
        ctx.save();
        ctx.strokeStyle = '#c00';
        ctx.setLineDash([6, 4]);
        ctx.lineWidth = 1.5;
        for (const v of lines) {
          const y = u.valToPos(v, 'y', true);
          ctx.beginPath();
          ctx.moveTo(left, y);
          ctx.lineTo(left + width, y);
          ctx.stroke();
        }
        ctx.restore();
      }],
    },
  };
}

function timePlugin(clock) {
  return {
    hooks: {
      draw: [(u) => {
        const x = u.valToPos(clock.time(), 'x', true);
        const { ctx } = u;
        const { top, height } = u.bbox;
        ctx.save();
        ctx.strokeStyle = '#111';
        ctx.lineWidth = 1.5;
        ctx.beginPath();
        ctx.moveTo(x, top);
        ctx.lineTo(x, top + height);
        ctx.stroke();
        ctx.restore();
      }],
      ready: [(u) => {
        u.over.addEventListener('click', (e) => clock.seek(u.posToVal(e.offsetX, 'x')));
      }],
    },
  };
}

// family: {key, title, unit, names[], values[] (base64 float32 per series), limits[], shade (mask), note}
export function familyChart(parent, t, family, clock) {
  const shade = mask(family.shade);
  const box = el('section', { class: 'family', 'data-family': family.key,
    'data-shaded-bins': String(shade.filter((s) => s).length) });
  box.append(el('h3', {}, family.title + (family.unit ? ` [${family.unit}]` : '')));
  if (family.note) box.append(el('p', { class: 'note' }, family.note));
  parent.append(box);
  const values = family.values.map((b64) => Array.from(float32s(b64)));
  const series = [{ label: 't [s]' }];
  family.names.forEach((name, i) => series.push({
    label: name, stroke: palette[i % palette.length], width: 1.5, points: { show: false },
  }));
  const lo = Math.min(...family.limits, ...values.map((v) => Math.min(...v)));
  const hi = Math.max(...family.limits, ...values.map((v) => Math.max(...v)));
  const pad = 0.08 * (hi - lo || 1);
  const opts = {
    width: Math.max(320, parent.clientWidth - 8),
    height: 200,
    series,
    scales: { x: { time: false }, y: { range: [lo - pad, hi + pad] } },
    axes: [{ label: 't [s]' }, {}],
    legend: { live: true },
    cursor: { drag: { x: false, y: false } },
    plugins: [shadingPlugin(shade), limitPlugin(family.limits), timePlugin(clock)],
  };
  const chart = new uPlot(opts, [t, ...values], box);
  return chart;
}

export function resizeCharts(charts, parent) {
  const width = Math.max(320, parent.clientWidth - 8);
  for (const c of charts) c.setSize({ width, height: c.height });
}
