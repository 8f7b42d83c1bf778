// report.html of one verified run: the verdict header is static HTML written by the C++ side; this script
// adds the replay with its controls and one chart per constraint family, all on one clock.
import 'uplot/dist/uPlot.min.css';
import { el, float32s, pageData } from './data.js';
import { familyChart, resizeCharts } from './family_plots.js';
import { Replay } from './replay.js';

// The one time of the page: the slider's frame. Charts draw it, the replay shows it.
class Clock {
  constructor(t, onChange) {
    this.t = t;
    this.k = 0;
    this.onChange = onChange;
  }
  time() { return this.t[this.k]; }
  frameAt(time) {
    let lo = 0, hi = this.t.length - 1;
    while (hi - lo > 1) {
      const mid = (lo + hi) >> 1;
      if (this.t[mid] <= time) lo = mid; else hi = mid;
    }
    return Math.abs(this.t[hi] - time) < Math.abs(this.t[lo] - time) ? hi : lo;
  }
  set(k) {
    this.k = Math.max(0, Math.min(this.t.length - 1, k));
    this.onChange(this.k);
  }
  seek(time) { this.set(this.frameAt(time)); }
}

function activeViolations(data, time) {
  const tol = 0.5 / data.frame_rate_hz;
  return data.violations.filter((v) => time >= v.first_time - tol && time <= v.last_time + tol);
}

function main() {
  const data = pageData();
  const app = document.getElementById('app');
  if (!data || !app) return;
  const t = Array.from(float32s(data.t));
  const charts = [];
  const slider = el('input', { type: 'range', min: '0', max: String(t.length - 1), value: '0', step: '1',
    id: 'time-slider', 'aria-label': 'time' });
  const clockText = el('span', { id: 'time-text', class: 'clock' });
  const now = el('div', { id: 'now', class: 'now' });
  const play = el('button', { id: 'play', type: 'button' }, 'play');
  let replay = null;
  const clock = new Clock(t, (k) => {
    slider.value = String(k);
    clockText.textContent = `t = ${t[k].toFixed(3)} s of ${data.trajectory_duration_s.toFixed(3)} s` +
      (t[k] > data.trajectory_duration_s ? ' (holding the goal)' : '');
    const active = activeViolations(data, t[k]);
    now.textContent = active.length
      ? 'in violation now: ' + active.map((v) => `${v.check} ${v.subject}`).join('; ')
      : 'no violated check at this time';
    now.classList.toggle('bad', active.length > 0);
    if (replay) replay.setFrame(k);
    for (const c of charts) c.redraw(false, false);
  });
  slider.addEventListener('input', () => { stop(); clock.set(Number(slider.value)); });

  let timer = null, started = 0, startTime = 0;
  function stop() {
    if (timer !== null) cancelAnimationFrame(timer);
    timer = null;
    play.textContent = 'play';
  }
  function tick(now_ms) {
    const time = startTime + (now_ms - started) / 1000;
    if (time >= t[t.length - 1]) { clock.set(t.length - 1); stop(); return; }
    clock.seek(time);
    timer = requestAnimationFrame(tick);
  }
  play.addEventListener('click', () => {
    if (timer !== null) { stop(); return; }
    if (clock.k >= t.length - 1) clock.set(0);
    started = performance.now();
    startTime = clock.time();
    play.textContent = 'pause';
    timer = requestAnimationFrame(tick);
  });

  const stage = el('section', { id: 'replay', class: 'replay' });
  app.append(el('h2', {}, 'Replay of the executed motion'),
    el('div', { class: 'controls' }, play, slider, clockText), now, stage,
    el('p', { class: 'note' }, data.replay_note));
  replay = new Replay(stage, data);
  const plots = el('section', { id: 'plots' });
  app.append(el('h2', {}, 'Constraint families against their limits'),
    el('p', { class: 'note' }, data.plot_note), plots);
  for (const family of data.families) charts.push(familyChart(plots, t, family, clock));
  window.addEventListener('resize', () => {
    if (replay) replay.resize(stage.clientWidth);
    resizeCharts(charts, plots);
  });
  clock.set(0);
  document.body.dataset.ready = '1';
}

main();
