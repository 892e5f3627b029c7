#!/usr/bin/env node
// The browser test of the crosscheck report's index.html (ctest browser.report; label browser).
//
//   node report.test.mjs --report REPORT/index.html --scenes SCENES_DIR --shots SHOTS_DIR
//
// Opens the page from its file:// URL in Debian's headless Chromium (/usr/bin/chromium, driven by
// playwright-core; no browser is ever downloaded) and checks, one printed line each:
//   - the file is under 5 MB;
//   - no console error, no uncaught exception, no request other than file: and data: (the page is offline);
//   - the page's script sets <body data-ready="1">;
//   - the matrix (#matrix tbody tr[data-scene]) lists exactly the scenes of SCENES_DIR/*.toml (their top-level
//     `name = "..."`), each once, and each has its <section class="scene" id="NAME">;
//   - at 1280 x 800, the page does not overflow sideways (document.documentElement.scrollWidth <= innerWidth),
//     with every section folded and with every section open; the matrix fits its box (#matrix-box scrollWidth <=
//     clientWidth), so matrix.png shows it whole at 1280 px;
//   - with every section folded, the page is shorter than a bound derived from the scene count S (foldedBound());
//   - a click on a scene in the matrix opens its section and brings it into view;
//   - a fresh page opened at index.html#SCENE (bounce_e08 if there is one, and the last scene) shows that
//     section open, its top in the viewport, its height > 0, its first content visible, and the element at the
//     middle of the viewport inside it (not a blank page); deeplink.png is the viewport;
//   - the first .replay widget plays: its section opened by a click on its summary, after a click on its
//     button.play its data-frame advances within 2 s and its input.time slider moves; a second click pauses it.
// Then saves matrix.png, replay.png, deeplink.png and overview.png into SHOTS_DIR. Exit 0 only if every check held,
// 1 if one failed, 2 on a bad command line.
import fs from 'node:fs';
import path from 'node:path';
import { pathToFileURL } from 'node:url';

const CHROMIUM = '/usr/bin/chromium';
// Flags for this closed-network machine (as root); playwright adds the fresh --user-data-dir itself.
const CHROMIUM_ARGS = ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
                       '--disable-background-networking', '--disable-component-update', '--disable-sync'];
const MAX_BYTES = 5_000_000;
const VIEWPORT = { width: 1280, height: 800 };
const READY_TIMEOUT_MS = 20_000;
const ADVANCE_TIMEOUT_MS = 2_000;
const WATCHDOG_MS = 150_000;  // the whole test; ctest's TIMEOUT is larger

const results = [];  // { ok, what }
function check(ok, what) {
  results.push({ ok, what });
  console.log(`${ok ? 'ok  ' : 'FAIL'} ${what}`);
  return ok;
}
function info(what) { console.log(`     ${what}`); }

function usage(msg) {
  console.error(`report.test: ${msg}`);
  console.error('usage: node report.test.mjs --report <index.html> --scenes <scenes dir> --shots <screenshots dir>');
  process.exit(2);
}

function parseArgs(argv) {
  const opts = {};
  for (let i = 0; i < argv.length; ++i) {
    const key = argv[i];
    if (!['--report', '--scenes', '--shots'].includes(key)) usage(`unknown argument '${key}'`);
    if (i + 1 >= argv.length) usage(`${key} needs a value`);
    opts[key.slice(2)] = argv[++i];
  }
  for (const k of ['report', 'scenes', 'shots']) if (!opts[k]) usage(`--${k} is required`);
  return opts;
}

// The scene's own name: the first `name = "..."` before any [table] header (bodies have names too).
function sceneName(file) {
  for (const raw of fs.readFileSync(file, 'utf8').split(/\r?\n/)) {
    const line = raw.trim();
    if (line.startsWith('[')) break;
    const m = /^name\s*=\s*(?:"((?:[^"\\]|\\.)*)"|'([^']*)')/.exec(line);
    if (m) return m[1] !== undefined ? JSON.parse(`"${m[1]}"`) : m[2];
  }
  return null;
}

function fmtList(xs, max = 10) {
  return xs.length <= max ? xs.join(', ') : `${xs.slice(0, max).join(', ')}, ... (${xs.length} in all)`;
}

const opts = parseArgs(process.argv.slice(2));
const reportPath = path.resolve(opts.report);
const shotsDir = path.resolve(opts.shots);
const SHOTS = ['matrix.png', 'replay.png', 'deeplink.png', 'overview.png', 'failure.png'];

// The height the page may have with every section folded, at 1280 px, for S scenes (each term generous by design;
// a section left open, or matrix rows of four lines or more, exceed it):
//   header (h1 and three paragraphs)                        260 px
//   table of contents: heading and links                     120 px + ceil(S / 4) rows of scene links x 22 px
//   matrix: heading and key, its two-line header with styles 190 px + S rows of at most three lines x 48 px
//   folded sections: S scenes, the errata, the profiles      (S + 2) x 36 px (a summary line and its rule)
//   bottom padding                                           60 px
function foldedBound(S) {
  const terms = { header: 260, toc: 120 + Math.ceil(S / 4) * 22, matrix: 190 + S * 48, folded: (S + 2) * 36,
                  padding: 60 };
  const total = Object.values(terms).reduce((a, b) => a + b, 0);
  return { total, text: `header 260 + TOC 120 + ${Math.ceil(S / 4)} x 22 + matrix 190 + ${S} x 48 + folded ` +
                        `${S + 2} x 36 + padding 60 = ${total} px` };
}
for (const f of SHOTS) fs.rmSync(path.join(shotsDir, f), { force: true });  // none left from an earlier run

const watchdog = setTimeout(() => {
  console.log(`FAIL the test did not finish within ${WATCHDOG_MS / 1000} s`);
  process.exit(1);
}, WATCHDOG_MS);

let playwright;
try {
  playwright = await import('playwright-core');
} catch (e) {
  console.log(`FAIL cannot load playwright-core (${e.code || e.message}): run scripts/setup, which installs ` +
              'tests/browser/node_modules with npm ci');
  process.exit(1);
}

// ---- The file itself -----------------------------------------------------------------------------------------
if (!fs.existsSync(reportPath)) {
  console.log(`FAIL no report at ${reportPath}`);
  process.exit(1);
}
const bytes = fs.statSync(reportPath).size;
check(bytes < MAX_BYTES, `size: ${reportPath} is ${bytes} bytes (${(bytes / 1e6).toFixed(2)} MB; limit ${MAX_BYTES})`);

// ---- The scenes it must list ---------------------------------------------------------------------------------
const sceneFiles = fs.existsSync(opts.scenes)
  ? fs.readdirSync(opts.scenes).filter(f => f.endsWith('.toml')).sort() : [];
const expected = [];
const unnamed = [];
for (const f of sceneFiles) {
  const n = sceneName(path.join(opts.scenes, f));
  if (n === null) unnamed.push(f); else expected.push(n);
}
check(sceneFiles.length > 0 && unnamed.length === 0,
      sceneFiles.length === 0 ? `scenes: no *.toml in ${opts.scenes}`
      : `scenes: ${sceneFiles.length} *.toml in ${opts.scenes}` +
        (unnamed.length ? `; without a top-level name = "...": ${fmtList(unnamed)}` : ', each with its name'));

// ---- The page in the browser ---------------------------------------------------------------------------------
const consoleErrors = [];
const pageErrors = [];
const offlineViolations = [];
const failedLocal = [];
const otherFiles = new Set();
const reportUrl = pathToFileURL(reportPath).href;
const isLocal = url => url.startsWith('file:') || url.startsWith('data:');

let browser;
try {
  browser = await playwright.chromium.launch({ executablePath: CHROMIUM, headless: true, args: CHROMIUM_ARGS });
} catch (e) {
  console.log(`FAIL cannot start ${CHROMIUM}: ${e.message.split('\n')[0]} (scripts/setup installs Debian's chromium)`);
  process.exit(1);
}

let page;
try {
  const context = await browser.newContext({ viewport: VIEWPORT, deviceScaleFactor: 1 });
  // Nothing may leave the machine: record every non-local request, and abort it too.
  context.on('request', req => {
    const url = req.url();
    if (!isLocal(url)) offlineViolations.push(`${req.method()} ${url}`);
    else if (url.startsWith('file:') && url.split('#')[0] !== reportUrl) otherFiles.add(url);
  });
  context.on('requestfailed', req => {
    if (isLocal(req.url())) failedLocal.push(`${req.url().slice(0, 120)}: ${req.failure()?.errorText}`);
  });
  await context.route(url => !isLocal(url.href), route => route.abort('blockedbyclient'));
  page = await context.newPage();
  page.on('websocket', ws => offlineViolations.push(`websocket ${ws.url()}`));
  page.on('console', msg => {
    if (msg.type() === 'error') {
      const loc = msg.location();
      consoleErrors.push(`${msg.text()}${loc && loc.url ? ` (${path.basename(loc.url)}:${loc.lineNumber})` : ''}`);
    }
  });
  page.on('pageerror', err => pageErrors.push(err.stack ? err.stack.split('\n').slice(0, 2).join(' | ') : String(err)));

  await page.goto(reportUrl, { waitUntil: 'load' });

  // ---- Ready -------------------------------------------------------------------------------------------------
  const t0 = Date.now();
  let ready = true;
  try {
    await page.waitForFunction(() => document.body && document.body.dataset.ready === '1', null,
                               { timeout: READY_TIMEOUT_MS });
  } catch {
    ready = false;
  }
  check(ready, ready ? `ready: body[data-ready="1"] ${Date.now() - t0} ms after load`
                     : `ready: body never got data-ready="1" (waited ${READY_TIMEOUT_MS / 1000} s after load)`);

  // ---- The matrix --------------------------------------------------------------------------------------------
  const matrix = await page.evaluate(() => {
    const t = document.getElementById('matrix');
    if (!t) return null;
    return {
      tag: t.tagName,
      rows: [...t.querySelectorAll(':scope > tbody > tr[data-scene]')].map(r => r.dataset.scene),
      sections: [...document.querySelectorAll('section.scene[id]')].map(s => s.id),
    };
  });
  if (check(matrix !== null && matrix.tag === 'TABLE',
            matrix === null ? 'matrix: no element with id="matrix"'
                            : `matrix: #matrix is a <${matrix.tag.toLowerCase()}> with ${matrix.rows.length} scene rows`)) {
    const want = new Set(expected);
    const seen = new Map();
    for (const r of matrix.rows) seen.set(r, (seen.get(r) || 0) + 1);
    const missing = expected.filter(n => !seen.has(n));
    const extra = [...seen.keys()].filter(n => !want.has(n));
    const doubled = [...seen].filter(([, c]) => c > 1).map(([n, c]) => `${n} x${c}`);
    check(missing.length === 0 && extra.length === 0 && doubled.length === 0,
          `matrix lists the ${expected.length} scenes, each once` +
          (missing.length ? `; missing: ${fmtList(missing)}` : '') +
          (extra.length ? `; not a scene: ${fmtList(extra)}` : '') +
          (doubled.length ? `; listed more than once: ${fmtList(doubled)}` : ''));
    const sections = new Set(matrix.sections);
    const noSection = expected.filter(n => !sections.has(n));
    check(noSection.length === 0,
          `sections: a <section class="scene" id=NAME> for each scene` +
          (noSection.length ? `; missing for: ${fmtList(noSection)}` : ` (${matrix.sections.length})`));
  }

  // ---- Layout at 1280 px: no sideways overflow, the matrix whole, the folded height -------------------------------
  const setAll = open => page.evaluate(o => {
    for (const d of document.querySelectorAll('details.fold')) d.open = o;
    return document.querySelectorAll('details.fold').length;
  }, open);
  const widths = () => page.evaluate(() => {
    const box = document.getElementById('matrix-box');
    return { page: document.documentElement.scrollWidth, inner: window.innerWidth,
             height: document.documentElement.scrollHeight,
             box: box ? { scroll: box.scrollWidth, client: box.clientWidth } : null };
  });
  const folds = await setAll(false);
  const folded = await widths();
  check(folded.page <= folded.inner,
        `no sideways overflow, every section folded: scrollWidth ${folded.page} <= innerWidth ${folded.inner}`);
  check(folded.box !== null && folded.box.scroll <= folded.box.client,
        folded.box === null ? 'matrix box: no #matrix-box'
        : `matrix fits its box at ${VIEWPORT.width} px: #matrix-box scrollWidth ${folded.box.scroll} <= clientWidth ` +
          `${folded.box.client}`);
  const bound = foldedBound(expected.length);
  check(folds > 0 && folded.height <= bound.total,
        `folded height: ${folded.height} px with ${folds} folded sections <= bound ${bound.text}`);
  await setAll(true);
  const opened = await widths();
  check(opened.page <= opened.inner,
        `no sideways overflow, every section open: scrollWidth ${opened.page} <= innerWidth ${opened.inner} ` +
        `(page ${opened.height} px tall)`);
  await setAll(false);

  // A section is shown: open, its top in the viewport, not empty, its first content visible, and the middle of
  // the viewport inside it.
  const shown = (pg, id) => pg.evaluate(name => {
    const s = document.getElementById(name);
    if (!s) return { error: `no element with id "${name}"` };
    const d = s.querySelector(':scope > details');
    const r = s.getBoundingClientRect();
    const first = d && d.querySelector(':scope > :not(summary)');
    const fr = first ? first.getBoundingClientRect() : null;
    const mid = document.elementFromPoint(window.innerWidth / 2, window.innerHeight / 2);
    return { open: !!(d && d.open), top: Math.round(r.top), height: Math.round(r.height), inner: window.innerHeight,
             firstVisible: !!(first && first.checkVisibility() && fr.height > 0 && fr.top < window.innerHeight),
             middleInside: !!(mid && s.contains(mid)) };
  }, id);
  const isShown = v => !v.error && v.open && v.top >= -1 && v.top < v.inner && v.height > 0 && v.firstVisible &&
                       v.middleInside;
  const describe = v => v.error ? v.error
    : `open ${v.open}, top ${v.top} px of ${v.inner}, height ${v.height}, first content visible ${v.firstVisible}, ` +
      `middle of the viewport inside ${v.middleInside}`;

  // A click on a scene in the matrix opens its section.
  if (expected.length > 0) {
    const target = expected[Math.floor(expected.length / 2)];
    await page.evaluate(() => window.scrollTo(0, 0));
    await page.locator(`#matrix tr[data-scene="${target}"] th a`).click({ timeout: 5_000 });
    await page.waitForTimeout(200);
    const v = await shown(page, target);
    check(isShown(v), `matrix link: a click on ${target} shows its section (${describe(v)})`);
    await setAll(false);
  }

  // ---- Deep links in a fresh page ----------------------------------------------------------------------------------
  const deepTargets = [...new Set([expected.includes('bounce_e08') ? 'bounce_e08' : expected[0],
                                   expected[expected.length - 1]])].filter(Boolean);
  for (const [n, target] of deepTargets.entries()) {
    const fresh = await context.newPage();
    fresh.on('pageerror', err => pageErrors.push(`(#${target}) ${err.message}`));
    fresh.on('console', msg => { if (msg.type() === 'error') consoleErrors.push(`(#${target}) ${msg.text()}`); });
    await fresh.goto(`${reportUrl}#${encodeURIComponent(target)}`, { waitUntil: 'load' });
    await fresh.waitForFunction(() => document.body && document.body.dataset.ready === '1', null,
                                { timeout: READY_TIMEOUT_MS }).catch(() => {});
    await fresh.waitForTimeout(200);
    const v = await shown(fresh, target);
    check(isShown(v), `deep link: a fresh page at index.html#${target} shows its section (${describe(v)})`);
    if (n === 0) {
      fs.mkdirSync(shotsDir, { recursive: true });
      await fresh.screenshot({ path: path.join(shotsDir, 'deeplink.png') });
    }
    await fresh.close();
  }

  // ---- The first replay plays ----------------------------------------------------------------------------------
  const replay = page.locator('div.replay').first();
  if (await page.locator('div.replay').count() > 0) {
    // Its section is folded: open it as a reader would, by a click on its summary.
    await page.locator('section.scene:has(div.replay) > details > summary').first().click({ timeout: 5_000 });
  }
  let replayOk = false;
  if (ready && await page.locator('div.replay').count() > 0) {
    const state = await replay.evaluate(r => ({
      scene: r.dataset.scene, frame: r.dataset.frame, frames: r.dataset.frames,
      canvases: r.querySelectorAll('canvas').length, play: !!r.querySelector('button.play'),
      time: r.querySelector('input[type="range"].time')?.value ?? null, speed: !!r.querySelector('select.speed'),
    }));
    const f0 = Number(state.frame);
    const frames = Number(state.frames);
    replayOk = check(state.canvases > 0 && state.play && state.time !== null && state.speed &&
                     Number.isInteger(f0) && state.frame !== undefined && Number.isInteger(frames) && frames >= 2,
                     `replay: first is data-scene="${state.scene}", data-frame=${state.frame} of data-frames=${state.frames}, ` +
                     `${state.canvases} canvas, button.play ${state.play ? 'yes' : 'NO'}, input.time ` +
                     `${state.time !== null ? `value ${state.time}` : 'NO'}, select.speed ${state.speed ? 'yes' : 'NO'}` +
                     (Number.isInteger(frames) && frames < 2 ? ' (fewer than 2 frames: nothing to play)' : ''));
    if (replayOk) {
      const s0 = state.time;
      await replay.locator('button.play').click({ timeout: 5_000 });
      const tClick = Date.now();
      const frameHandle = await replay.elementHandle();
      let advanced = true;
      try {
        await page.waitForFunction(([r, f]) => Number(r.dataset.frame) !== f, [frameHandle, f0],
                                   { timeout: ADVANCE_TIMEOUT_MS, polling: 20 });
      } catch {
        advanced = false;
      }
      const dt = Date.now() - tClick;
      const now = await replay.evaluate(r => ({ frame: r.dataset.frame, time: r.querySelector('input.time').value }));
      replayOk = check(advanced && Number(now.frame) > f0,
                       advanced ? `play: data-frame went from ${f0} to ${now.frame} within ${dt} ms of the click`
                                : `play: data-frame stayed ${f0} for ${ADVANCE_TIMEOUT_MS / 1000} s after the click on button.play`);
      // The slider follows the frame (allow it the next animation frame or so).
      let moved = now.time !== s0;
      if (!moved) {
        try {
          await page.waitForFunction(([r, v]) => r.querySelector('input.time').value !== v, [frameHandle, s0],
                                     { timeout: 500, polling: 20 });
          moved = true;
        } catch { /* stays false */ }
      }
      const tNow = await replay.evaluate(r => r.querySelector('input.time').value);
      replayOk = check(moved, moved ? `time slider: moved from ${s0} to ${tNow}`
                                    : `time slider: input.time stayed at ${s0}` +
                                      (advanced ? ` while data-frame went to ${now.frame}` : '')) && replayOk;

      // A second click pauses it: the frame then stays put and the slider shows it. If the replay already
      // ran to its end and stopped by itself, a click would start it again, so that case is only reported.
      const before = Number(await replay.getAttribute('data-frame'));
      await page.waitForTimeout(300);
      const stillPlaying = Number(await replay.getAttribute('data-frame')) !== before;
      if (stillPlaying) {
        await replay.locator('button.play').click({ timeout: 5_000 });
        await page.waitForTimeout(300);
        const a = await replay.evaluate(r => ({ frame: r.dataset.frame, time: r.querySelector('input.time').value }));
        await page.waitForTimeout(600);
        const b = await replay.evaluate(r => ({ frame: r.dataset.frame, time: r.querySelector('input.time').value }));
        check(a.frame === b.frame && Number(b.time) === Number(b.frame),
              a.frame !== b.frame ? `pause: data-frame still moving (${a.frame} -> ${b.frame}) after the second click`
                                  : `pause: stopped at frame ${b.frame}, slider value ${b.time}` +
                                    (Number(b.time) === Number(b.frame) ? '' : ' (slider does not show the frame)'));
      } else {
        info(`pause: not tried, the replay had stopped by itself at frame ${before}`);
      }
    }
  } else if (ready) {
    check(false, 'replay: the page has no div.replay');
  }

  // ---- Screenshots -------------------------------------------------------------------------------------------
  fs.mkdirSync(shotsDir, { recursive: true });
  const shots = [];
  if (await page.locator('#matrix').count() > 0) {
    // The whole table at once: the window is made as tall as the page down to the table's end (its header row is
    // sticky, so a shot pieced together while scrolling would show it mid-table), and, only where the table is
    // wider than its box (the check above then failed), the boxes around it let it overflow and the window is
    // widened to its right edge; all put back after.
    const extent = await page.locator('#matrix').evaluate(t => {
      for (let e = t.parentElement; e && e !== document.body; e = e.parentElement)
        if (getComputedStyle(e).overflowX !== 'visible') {
          e.dataset.shotOverflow = e.style.overflow;
          e.style.overflow = 'visible';
        }
      const r = t.getBoundingClientRect();
      return { right: Math.ceil(r.right + window.scrollX), bottom: Math.ceil(r.bottom + window.scrollY) };
    });
    const size = { width: Math.max(VIEWPORT.width, extent.right + 16), height: Math.max(VIEWPORT.height, extent.bottom + 16) };
    await page.setViewportSize(size);
    await page.evaluate(() => window.scrollTo(0, 0));
    await page.locator('#matrix').screenshot({ path: path.join(shotsDir, 'matrix.png') });
    await page.setViewportSize(VIEWPORT);
    await page.evaluate(() => {
      for (const e of document.querySelectorAll('[data-shot-overflow]')) {
        e.style.overflow = e.dataset.shotOverflow;
        delete e.dataset.shotOverflow;
      }
    });
    info(`matrix.png: the window ${size.width} x ${size.height} for the shot (${size.width === VIEWPORT.width
      ? `the table whole at ${VIEWPORT.width} px` : `widened: the table is wider than ${VIEWPORT.width} px`})`);
    shots.push('matrix.png');
  }
  if (replayOk) {
    await replay.screenshot({ path: path.join(shotsDir, 'replay.png') });
    shots.push('replay.png');
  }
  // One viewport that shows the end of the matrix (its last ~300 px at the top) and the first replay: whole if it
  // fits, else at least its controls and first row of views (~400 px); failing both, the top of the page.
  const box = await page.evaluate(() => {
    const m = document.getElementById('matrix');
    const r = document.querySelector('div.replay');
    if (!m || !r) return null;
    const mb = m.getBoundingClientRect(), rb = r.getBoundingClientRect();
    return { matrixBottom: mb.bottom + window.scrollY, replayTop: rb.top + window.scrollY,
             replayBottom: rb.bottom + window.scrollY };
  });
  let scrollY = 0;
  let where = 'the top of the page (the matrix\'s end and the first replay are too far apart for one viewport)';
  if (box && box.replayTop > box.matrixBottom) {
    const top = Math.max(0, box.matrixBottom - 300);
    if (box.replayBottom + 20 <= top + VIEWPORT.height) {
      scrollY = Math.max(0, Math.min(top, box.replayBottom + 20 - VIEWPORT.height));
      where = 'the end of the matrix and the whole first replay';
    } else if (box.replayTop + 400 <= top + VIEWPORT.height) {
      scrollY = top;
      where = 'the end of the matrix and the top of the first replay';
    }
  }
  await page.evaluate(y => window.scrollTo(0, y), scrollY);
  await page.waitForTimeout(100);
  await page.screenshot({ path: path.join(shotsDir, 'overview.png') });
  shots.push('overview.png');
  if (fs.existsSync(path.join(shotsDir, 'deeplink.png'))) shots.push('deeplink.png');
  check(true, `screenshots: ${shots.join(', ')} in ${shotsDir} (overview: ${VIEWPORT.width}x${VIEWPORT.height} ` +
              `at scroll ${Math.round(scrollY)}, ${where})`);
} catch (e) {
  check(false, `the test itself failed: ${e.message.split('\n')[0]}`);
  try {
    if (page) {
      fs.mkdirSync(shotsDir, { recursive: true });
      await page.screenshot({ path: path.join(shotsDir, 'failure.png') });
      info(`screenshot of the page at the failure: ${path.join(shotsDir, 'failure.png')}`);
    }
  } catch { /* nothing more to save */ }
}

// ---- What the page did all along -------------------------------------------------------------------------------
check(consoleErrors.length === 0, consoleErrors.length === 0 ? 'console: no error messages'
      : `console: ${consoleErrors.length} error message(s): ${fmtList(consoleErrors, 5)}`);
check(pageErrors.length === 0, pageErrors.length === 0 ? 'page errors: no uncaught exception'
      : `page errors: ${pageErrors.length} uncaught: ${fmtList(pageErrors, 5)}`);
check(offlineViolations.length === 0, offlineViolations.length === 0 ? 'offline: no request other than file: and data:'
      : `offline: ${offlineViolations.length} request(s) off the machine (blocked): ${fmtList(offlineViolations, 5)}`);
check(failedLocal.length === 0, failedLocal.length === 0 ? 'local loads: none failed'
      : `local loads: ${failedLocal.length} failed: ${fmtList(failedLocal, 5)}`);
if (otherFiles.size) info(`note: the page also loaded ${otherFiles.size} other local file(s): ${fmtList([...otherFiles], 5)}`);

await browser.close().catch(() => {});
clearTimeout(watchdog);
const failed = results.filter(r => !r.ok).length;
console.log(`report.test: ${results.length - failed} passed, ${failed} failed`);
process.exit(failed ? 1 : 0);
