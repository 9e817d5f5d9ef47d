// Opens a graphrun report in headless Chromium (Debian's, driven by playwright-core) and checks it:
// no console error or page error, every thumbnail decoded, the 3D view loaded its model (when the report
// has one) and plays its animation, the heat-map toggle swaps a texture, and a screenshot is not blank.
// With --same-texture FILE.png (the albedo the model carries), the toggle is also checked for texture
// orientation and colour: with FILE.png put in place of the heat map, the model must look as it did.
// Usage: node check_report_page.js REPORT/index.html SCREENSHOT.png [--expect-model] [--same-texture FILE.png]
// Prints one line per check; exits 1 if any fails.
'use strict';
const path = require('path');
const { chromium } = require('playwright-core');

const [page_path, screenshot_path, ...flags] = process.argv.slice(2);
const expect_model = flags.includes('--expect-model');
const same_texture = flags.includes('--same-texture') ? flags[flags.indexOf('--same-texture') + 1] : null;
const failures = [];
const check = (ok, what) => {
  console.log(`${ok ? 'ok' : 'FAIL'}: ${what}`);
  if (!ok) failures.push(what);
};

// Decoded-PNG statistics without a PNG library: the screenshot is drawn onto a canvas in the page.
async function imageSpread(page, file) {
  const b64 = require('fs').readFileSync(file).toString('base64');
  return page.evaluate(async (data) => {
    const img = new Image();
    img.src = 'data:image/png;base64,' + data;
    await img.decode();
    const c = document.createElement('canvas');
    c.width = img.width, c.height = img.height;
    const g = c.getContext('2d');
    g.drawImage(img, 0, 0);
    const px = g.getImageData(0, 0, c.width, c.height).data;
    const seen = new Set();
    let lo = 255, hi = 0;
    for (let i = 0; i < px.length; i += 4 * 7) {
      const l = (px[i] * 299 + px[i + 1] * 587 + px[i + 2] * 114) / 1000;
      lo = Math.min(lo, l), hi = Math.max(hi, l);
      seen.add((px[i] >> 3) * 1024 + (px[i + 1] >> 3) * 32 + (px[i + 2] >> 3));
    }
    return { width: c.width, height: c.height, colours: seen.size, lo, hi };
  }, b64);
}

// Mean absolute difference of two PNG screenshots (0..255), decoded in the page.
async function meanDifference(page, a, b) {
  const [da, db] = [a, b].map((f) => require('fs').readFileSync(f).toString('base64'));
  return page.evaluate(async ([x, y]) => {
    const pixels = async (data) => {
      const img = new Image();
      img.src = 'data:image/png;base64,' + data;
      await img.decode();
      const c = document.createElement('canvas');
      c.width = img.width, c.height = img.height;
      const g = c.getContext('2d');
      g.drawImage(img, 0, 0);
      return g.getImageData(0, 0, c.width, c.height).data;
    };
    const [p, q] = [await pixels(x), await pixels(y)];
    let sum = 0;
    for (let i = 0; i < p.length; ++i) if (i % 4 !== 3) sum += Math.abs(p[i] - q[i]);
    return sum / ((p.length / 4) * 3);
  }, [da, db]);
}

(async () => {
  const profile = require('fs').mkdtempSync(path.join(require('os').tmpdir(), 'texgraph-chromium-'));
  // A fresh profile (--user-data-dir) each run: no state from an earlier run or another test.
  const context = await chromium.launchPersistentContext(profile, {
    viewport: { width: 1280, height: 1500 },
    executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
    args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
      '--disable-background-networking', '--disable-component-update', '--disable-sync',
      // WebGL without a GPU: ANGLE on SwiftShader, which Chromium only uses when asked.
      '--use-angle=swiftshader', '--enable-unsafe-swiftshader'],
  });
  try {
    // Generous: on a loaded 2-core machine Chromium's software WebGL can stall the page for a while.
    context.setDefaultTimeout(120000);
    const page = context.pages()[0] || (await context.newPage());
    const errors = [];
    const requests = [];
    page.on('console', (m) => { if (m.type() === 'error') errors.push('console: ' + m.text()); });
    page.on('pageerror', (e) => errors.push('page error: ' + e.message));
    page.on('request', (r) => requests.push(r.url()));
    await page.goto('file://' + path.resolve(page_path), { waitUntil: 'load' });

    const thumbs = await page.evaluate(() =>
      [...document.querySelectorAll('img.thumbnail')].map((i) => ({ src: i.getAttribute('src'), ok: i.complete && i.naturalWidth > 0 })));
    check(thumbs.length > 0, `the page shows thumbnails (${thumbs.length})`);
    for (const t of thumbs) check(t.ok, `thumbnail ${t.src} decoded`);
    const nodes = await page.evaluate(() => document.querySelectorAll('#graph .gnode').length);
    const dataNodes = await page.evaluate(() => window.TEXGRAPH_REPORT.nodes.length);
    check(nodes > 0 && nodes === dataNodes, `the graph drawing has every node (${nodes} of ${dataNodes})`);
    await page.click('#graph .gnode');
    check(await page.evaluate(() => !!document.querySelector('#details pre')), 'clicking a node shows its params');
    const legend = await page.evaluate(() => {
      const r = document.querySelector('.heat-legend .ramp');
      return r ? { ramp: getComputedStyle(r).backgroundImage, ticks: document.querySelectorAll('.heat-legend .ticks span').length } : null;
    });
    check(legend && legend.ramp.startsWith('linear-gradient') && legend.ticks === 5,
      `the heat map has a legend (a colour ramp with ${legend ? legend.ticks : 0} values)`);

    if (expect_model) {
      await page.waitForFunction(() => ['loaded', 'error'].includes(window.TEXGRAPH_PAGE.model.state), null, { timeout: 60000 });
      const m = await page.evaluate(() => {
        const v = document.querySelector('model-viewer');
        return { state: window.TEXGRAPH_PAGE.model.state, message: window.TEXGRAPH_PAGE.model.message,
          loaded: v && v.loaded, animations: v ? v.availableAnimations.length : 0, paused: v ? v.paused : true };
      });
      check(m.state === 'loaded' && m.loaded === true, `model-viewer reports the model loaded (${m.state}${m.message ? ': ' + m.message : ''})`);
      check(m.animations > 0, `the model has animations (${m.animations})`);
      await page.waitForTimeout(500);
      const t = await page.evaluate(() => document.querySelector('model-viewer').currentTime);
      check(!m.paused && t > 0, `the animation plays (currentTime ${t.toFixed(2)} s)`);
      const heatAvailable = await page.evaluate(() => !!window.TEXGRAPH_HEAT_TEXTURE);
      if (heatAvailable) {
        await page.click('#model button:nth-of-type(2)');
        await page.waitForFunction(() => window.TEXGRAPH_PAGE.model.showing === 'heat', null, { timeout: 20000 });
        const swapped = await page.evaluate(() => window.TEXGRAPH_PAGE.model.swapped);
        check(swapped > 0, `the heat-map toggle put the heat map on ${swapped} material(s)`);
        await page.waitForTimeout(300);
        const heatShot = screenshot_path.replace(/\.png$/, '') + '-heat.png';
        await page.locator('model-viewer').screenshot({ path: heatShot });
        await page.click('#model button:nth-of-type(1)');
        await page.waitForFunction(() => window.TEXGRAPH_PAGE.model.showing === 'albedo', null, { timeout: 20000 });
      }
      await page.waitForTimeout(300);
      const modelShot = screenshot_path.replace(/\.png$/, '') + '-model.png';
      await page.locator('model-viewer').screenshot({ path: modelShot });
      const s = await imageSpread(page, modelShot);
      check(s.colours > 50 && s.hi - s.lo > 40, `the 3D view is not blank (${s.colours} colours, luminance ${s.lo.toFixed(0)}..${s.hi.toFixed(0)})`);
    }

    if (expect_model && same_texture) {
      // The model's own albedo through the toggle: any flip, offset or colour-space slip shows as a difference.
      const other = await context.newPage();
      await other.goto('file://' + path.resolve(page_path), { waitUntil: 'load' });
      await other.waitForFunction(() => window.TEXGRAPH_PAGE.model.state === 'loaded', null, { timeout: 60000 });
      const data = 'data:image/png;base64,' + require('fs').readFileSync(same_texture).toString('base64');
      await other.evaluate((d) => {
        window.TEXGRAPH_HEAT_TEXTURE = d;
        const v = document.querySelector('model-viewer');
        v.pause();
        v.currentTime = 0;
        v.setAttribute('camera-orbit', '0deg 30deg 60%');  // closer and from above: the scratched part fills the view
        v.jumpCameraToGoal();
      }, data);
      await other.waitForTimeout(1000);
      const before = screenshot_path.replace(/\.png$/, '') + '-same-before.png';
      const after = screenshot_path.replace(/\.png$/, '') + '-same-after.png';
      await other.locator('model-viewer').screenshot({ path: before });
      await other.evaluate(() => window.TEXGRAPH_PAGE.model.show(true));  // what the button does
      await other.waitForTimeout(1000);
      await other.locator('model-viewer').screenshot({ path: after });
      const d = await meanDifference(other, before, after);
      check(d < 0.1, `the toggle maps a texture as the model's own (the albedo through it: mean difference ${d.toFixed(2)} of 255)`);
      await other.close();
    }

    await page.screenshot({ path: screenshot_path, fullPage: false });
    const s = await imageSpread(page, screenshot_path);
    check(s.colours > 100 && s.hi - s.lo > 100, `the screenshot is not blank (${s.width}x${s.height}, ${s.colours} colours)`);
    const remote = requests.filter((u) => !u.startsWith('file:') && !u.startsWith('data:') && !u.startsWith('blob:'));
    check(remote.length === 0, `no network request (${remote.join(', ') || 'none'})`);
    check(errors.length === 0, `no console error${errors.length ? ': ' + errors.join(' | ') : ''}`);
  } finally {
    await context.close();
    require('fs').rmSync(profile, { recursive: true, force: true });
  }
  process.exit(failures.length ? 1 : 0);
})().catch((e) => {
  console.log('FAIL: ' + e.message);
  process.exit(1);
});
