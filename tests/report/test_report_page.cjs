// report.html in a real browser (Debian's Chromium, headless, through playwright-core). The pages of real runs:
// a plan-and-verify that passes, a verify of the same trajectory under a torque-model bound it breaks, and a
// small benchmark. Each loads from file:// with no console error, no page error and no network request; the
// passed page has its verdict header, one chart per family and no shaded bin, the failed one its first
// violation and the broken family's bins shaded; moving the time slider changes the 3-D canvas's pixels; play
// advances the time; a screenshot is saved. The benchmark page draws its compute-time and T charts.
// Usage: node test_report_page.cjs <knotspan program> <work folder> <screenshot.png>
// (NODE_PATH: the build's report/node_modules, for playwright-core). Exit 0 when every check holds, 77 (ctest's
// skip) when /usr/bin/chromium is not installed, 1 otherwise.
'use strict';
const fs = require('fs');
const { execFileSync } = require('child_process');
const os = require('os');
const path = require('path');
const { pathToFileURL } = require('url');

const kChromium = '/usr/bin/chromium';
const [knotspan, work, screenshot] = process.argv.slice(2);
if (!knotspan || !work || !screenshot) {
  console.error('usage: node test_report_page.cjs <knotspan program> <work folder> <screenshot.png>');
  process.exit(2);
}
if (!fs.existsSync(kChromium)) {
  console.log(`SKIP: ${kChromium} is not installed (Debian's chromium; scripts/setup-debian.sh installs it)`);
  process.exit(77);
}
const { chromium } = require('playwright-core');
let failures = 0;
function check(ok, what) {
  console.log(`${ok ? 'ok  ' : 'FAIL'} ${what}`);
  if (!ok) ++failures;
}

async function open(browser, file) {
  const page = await browser.newPage();
  const problems = [];
  page.on('console', (m) => { if (m.type() === 'error') problems.push('console: ' + m.text()); });
  page.on('pageerror', (e) => problems.push('page error: ' + e.message));
  page.on('requestfailed', (r) => problems.push('request failed: ' + r.url()));
  // Offline: a page that needs the network is broken.
  await page.route(/^(https?|wss?):/, (route) => { problems.push('network: ' + route.request().url()); route.abort(); });
  await page.goto(pathToFileURL(path.resolve(file)).href);
  await page.waitForSelector('body[data-ready="1"]', { state: 'attached', timeout: 30000 })
    .catch((e) => { throw new Error(problems.join('; ') || e.message); });
  return { page, problems };
}

// The 3-D canvas's RGB bytes, kept in the page (copying megabytes out of it costs tens of seconds).
async function snapshotCanvas(page, name) {
  await page.evaluate((key) => {
    const c = document.querySelector('#replay canvas');
    const copy = document.createElement('canvas');
    copy.width = c.width;
    copy.height = c.height;
    const ctx = copy.getContext('2d');
    ctx.drawImage(c, 0, 0);
    window[key] = ctx.getImageData(0, 0, c.width, c.height).data;
  }, 'knotspanSnapshot_' + name);
}

// Fraction of the pixels that differ (sum of |dR| + |dG| + |dB| above 24) between two snapshots.
function changedFraction(page, a, b) {
  return page.evaluate(([ka, kb]) => {
    const x = window[ka], y = window[kb];
    let changed = 0;
    for (let i = 0; i < x.length; i += 4)
      if (Math.abs(x[i] - y[i]) + Math.abs(x[i + 1] - y[i + 1]) + Math.abs(x[i + 2] - y[i + 2]) > 24) ++changed;
    return changed / (x.length / 4);
  }, ['knotspanSnapshot_' + a, 'knotspanSnapshot_' + b]);
}

function knotspanRun(args) {
  console.log('knotspan ' + args.join(' '));
  try {
    execFileSync(knotspan, args, { stdio: ['ignore', 'ignore', 'pipe'] });
    return 0;
  } catch (e) {
    return e.status;
  }
}

const shadedBins = (page) => page.$$eval('section.family', (s) => Object.fromEntries(
  s.map((e) => [e.dataset.family, Number(e.dataset.shadedBins)])));

(async () => {
  fs.rmSync(work, { recursive: true, force: true });
  fs.mkdirSync(work, { recursive: true });
  const passedDir = path.join(work, 'passed'), failedDir = path.join(work, 'failed'), benchDir = path.join(work, 'bench');
  check(knotspanRun(['plan-and-verify', '--task', '27', '--no-video', '--out', passedDir]) === 0, 'plan-and-verify passes');
  check(knotspanRun(['verify', path.join(passedDir, 'trajectory.json'), '--no-plot', '--max-torque-model-error', '0.01',
    '--out', failedDir]) === 4, 'verify under a torque-model bound of 0.01 N m fails (exit 4)');
  check(knotspanRun(['bench', '--methods', 'spdup1,spdup3', '--tasks', '0-5', '--runs', '1', '--guess', 'default',
    '--out', benchDir]) === 0, 'bench runs');

  const profile = fs.mkdtempSync(path.join(os.tmpdir(), 'knotspan-chromium-'));
  // A new empty profile (playwright passes it as --user-data-dir).
  const browser = await chromium.launchPersistentContext(profile, {
    executablePath: kChromium, headless: true, viewport: { width: 1200, height: 900 },
    args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
      '--disable-background-networking', '--disable-component-update', '--disable-sync',
      '--enable-unsafe-swiftshader'],
  });
  try {
    const { page, problems } = await open(browser, path.join(passedDir, 'report.html'));
    const verdict = (await page.textContent('#verdict')).trim();
    check(verdict.startsWith('PASSED in MuJoCo'), `the verdict heads the page: "${verdict.slice(0, 60)}"`);
    const facts = await page.textContent('#facts');
    for (const f of ['robot', 'scene', 'payload', 'solver', 'status', 'T (duration)', 'compute'])
      check(facts.includes(f), `the header names the ${f}`);
    check(facts.includes('none declared'), 'the payload is said to be none declared');
    const families = await page.$$eval('section.family', (s) => s.map((e) => e.dataset.family));
    for (const f of ['joint_position', 'joint_velocity', 'joint_acceleration', 'joint_torque', 'joint_torque_applied',
      'tcp_speed', 'scene_clearance', 'self_clearance', 'joint_tracking', 'tcp_tracking', 'torque_model'])
      check(families.includes(f), `a chart of ${f}`);
    check((await page.$$('section.family canvas')).length >= families.length, 'every chart is drawn');
    const shadedPassed = await shadedBins(page);
    check(Object.values(shadedPassed).every((n) => n === 0), 'a passed run shades no bin: ' + JSON.stringify(shadedPassed));
    check((await page.$$('#replay canvas')).length === 1, 'one 3-D canvas');
    await snapshotCanvas(page, 'start');
    const slider = page.locator('#time-slider');
    const max = Number(await slider.getAttribute('max'));
    const textBefore = await page.textContent('#time-text');
    await slider.fill(String(Math.round(0.6 * max)));
    await snapshotCanvas(page, 'moved');
    const fraction = await changedFraction(page, 'start', 'moved');
    check(fraction > 0.002, `moving the slider to 60 % changes ${(100 * fraction).toFixed(2)} % of the canvas's pixels (> 0.2 %)`);
    check((await page.textContent('#time-text')) !== textBefore, 'the time shown follows the slider');
    await slider.fill('0');
    await snapshotCanvas(page, 'back');
    check(await changedFraction(page, 'start', 'back') < 0.001, 'back at 0 the canvas is the first one again');
    const atStart = await page.textContent('#time-text');
    await page.click('#play');
    check((await page.textContent('#play')).trim() === 'pause', 'play starts the replay');
    // Animation frames come when the browser gets to them: on a loaded machine, wait up to 10 s for one.
    const advanced = await page.waitForFunction((text) => document.getElementById('time-text').textContent !== text,
      atStart, { timeout: 10000 }).then(() => true, () => false);
    await page.click('#play');
    check((await page.textContent('#play')).trim() === 'play', 'pause stops it');
    check(advanced, 'the replay advanced the time while playing');
    await slider.fill(String(Math.round(0.45 * max)));
    await page.setViewportSize({ width: 1200, height: 1400 });  // the header, the replay and the first charts
    await page.screenshot({ path: screenshot });
    check(fs.statSync(screenshot).size > 10000, `screenshot saved: ${screenshot}`);
    check(problems.length === 0, 'no console error, page error or request: ' + (problems.join('; ') || 'none'));
    await page.close();

    const failed = await open(browser, path.join(failedDir, 'report.html'));
    const failedVerdict = (await failed.page.textContent('#verdict')).trim();
    check(failedVerdict.startsWith('FAILED in MuJoCo') && failedVerdict.includes('first: torque_model'),
      `the failed verdict names its first violation: "${failedVerdict.slice(0, 90)}"`);
    const shadedFailed = await shadedBins(failed.page);
    check(shadedFailed.torque_model > 0, `the broken family's bins are shaded: ${shadedFailed.torque_model} of torque_model`);
    check((await failed.page.$$('#violations tr')).length >= 2, 'the violated checks are tabled');
    check(failed.problems.length === 0, 'failed page: no console error, page error or request: ' +
      (failed.problems.join('; ') || 'none'));
    await failed.page.close();

    const bench = await open(browser, path.join(benchDir, 'report.html'));
    check((await bench.page.$$('#compute-cdf canvas')).length >= 1 &&
      (await bench.page.$$('#duration-per-task canvas')).length >= 1,
    'the benchmark page draws its compute-time and duration charts');
    const summary = await bench.page.textContent('#summary');
    check(summary.includes('success') && summary.includes('spdup1') && summary.includes('spdup3'),
      'the benchmark page tables the success per method');
    check(bench.problems.length === 0, 'benchmark page: no console error, page error or request: ' +
      (bench.problems.join('; ') || 'none'));
  } finally {
    await browser.close();
    fs.rmSync(profile, { recursive: true, force: true });
  }
  console.log(`${failures === 0 ? 'passed' : 'FAILED'}: ${failures} failed check(s)`);
  process.exit(failures === 0 ? 0 : 1);
})().catch((e) => {
  console.error('FAIL', e);
  process.exit(1);
});
