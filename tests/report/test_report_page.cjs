// report.html in a real browser (Debian's Chromium, headless, through playwright-core): a page of a real
// plan-and-verify run loads from file:// with no console error and no failed request, its verdict header
// and one chart per family are there, moving the time slider changes the 3-D canvas's pixels, and a
// screenshot is saved. The same for a benchmark's report.html (its charts, no 3-D).
// Usage: node test_report_page.cjs <run report.html> <bench report.html> <screenshot.png>
// (NODE_PATH: the build's report/node_modules, for playwright-core). Exits 0 when every check holds.
'use strict';
const { chromium } = require('playwright-core');
const fs = require('fs');
const os = require('os');
const path = require('path');
const { pathToFileURL } = require('url');

const [runPage, benchPage, screenshot] = process.argv.slice(2);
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

// Fraction of the canvas's pixels that differ between two snapshots (RGBA bytes read in the page).
async function canvasPixels(page) {
  return page.evaluate(() => {
    const c = document.querySelector('#replay canvas');
    const copy = document.createElement('canvas');
    copy.width = c.width;
    copy.height = c.height;
    const ctx = copy.getContext('2d');
    ctx.drawImage(c, 0, 0);
    return Array.from(ctx.getImageData(0, 0, c.width, c.height).data);
  });
}

(async () => {
  const profile = fs.mkdtempSync(path.join(os.tmpdir(), 'knotspan-chromium-'));
  // A new empty profile (playwright passes it as --user-data-dir).
  const browser = await chromium.launchPersistentContext(profile, {
    executablePath: '/usr/bin/chromium', headless: true, viewport: { width: 1200, height: 900 },
    args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
      '--disable-background-networking', '--disable-component-update', '--disable-sync',
      '--enable-unsafe-swiftshader'],
  });
  try {
    const { page, problems } = await open(browser, runPage);
    const verdict = await page.textContent('#verdict');
    check(/^(PASSED|FAILED) in MuJoCo/.test(verdict.trim()), `the verdict heads the page: "${verdict.trim().slice(0, 60)}"`);
    const facts = await page.textContent('#facts');
    for (const f of ['robot', 'scene', 'payload', 'solver', 'status', 'T (duration)', 'compute'])
      check(facts.includes(f), `the header names the ${f}`);
    const families = await page.$$eval('section.family', (s) => s.map((e) => e.dataset.family));
    for (const f of ['joint_position', 'joint_velocity', 'joint_acceleration', 'joint_torque', 'tcp_speed',
      'scene_clearance', 'self_clearance', 'joint_tracking', 'tcp_tracking', 'torque_model'])
      check(families.includes(f), `a chart of ${f}`);
    check((await page.$$('section.family canvas')).length >= families.length, 'every chart is drawn');
    check((await page.$$('#replay canvas')).length === 1, 'one 3-D canvas');
    const before = await canvasPixels(page);
    const slider = page.locator('#time-slider');
    const max = Number(await slider.getAttribute('max'));
    const textBefore = await page.textContent('#time-text');
    await slider.focus();
    await slider.fill(String(Math.round(0.6 * max)));
    await page.waitForTimeout(200);
    const after = await canvasPixels(page);
    let changed = 0;
    for (let i = 0; i < before.length; i += 4)
      if (Math.abs(before[i] - after[i]) + Math.abs(before[i + 1] - after[i + 1]) + Math.abs(before[i + 2] - after[i + 2]) > 24) ++changed;
    const fraction = changed / (before.length / 4);
    check(fraction > 0.002, `moving the slider to 60 % changes ${(100 * fraction).toFixed(2)} % of the canvas's pixels (> 0.2 %)`);
    check((await page.textContent('#time-text')) !== textBefore, 'the time shown follows the slider');
    await slider.fill('0');
    const atStart = await page.textContent('#time-text');
    await page.click('#play');
    check((await page.textContent('#play')).trim() === 'pause', 'play starts the replay');
    await page.waitForTimeout(150);
    await page.click('#play');
    check((await page.textContent('#play')).trim() === 'play', 'pause stops it');
    check((await page.textContent('#time-text')) !== atStart, 'the replay advanced the time while playing');
    await slider.fill(String(Math.round(0.45 * max)));
    await page.waitForTimeout(100);
    await page.screenshot({ path: screenshot, fullPage: true });
    check(fs.statSync(screenshot).size > 10000, `screenshot saved: ${screenshot}`);
    check(problems.length === 0, 'no console error, page error or request: ' + (problems.join('; ') || 'none'));

    const bench = await open(browser, benchPage);
    check((await bench.page.$$('#compute-cdf canvas, #duration-per-task canvas')).length >= 2,
      "the benchmark page draws its compute-time and duration charts");
    check(/success/.test(await bench.page.textContent('header')), 'the benchmark page tables the success');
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
