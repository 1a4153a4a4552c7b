// Screenshots and load-time measurements of the reconcile web app, in Debian's Chromium driven
// by playwright-core (which never downloads a browser).
//
//   node screenshots.mjs screenshots --base-url URL --operator-token T --viewer-token V --out DIR
//   node screenshots.mjs measure --base-url URL --dist DIR [--runs 7]
//
// `cargo xtask screenshots` and `cargo xtask measure-web` build the app and the release server,
// start `reconcile serve` on a free loopback port with a scratch database, and run this.
// Elements are found by their accessible role and name, as a screen reader finds them.

import { chromium } from 'playwright-core';
import { brotliCompressSync, constants, gzipSync } from 'node:zlib';
import fs from 'node:fs';
import path from 'node:path';

const CHROMIUM = process.env.CHROMIUM ?? '/usr/bin/chromium';
const LAUNCH = {
  executablePath: CHROMIUM,
  headless: true,
  args: [
    '--no-sandbox',
    '--headless=new',
    '--disable-gpu',
    '--enable-unsafe-swiftshader',
    '--disable-background-networking',
    '--disable-component-update',
    '--no-first-run',
  ],
};
const TABLET = { width: 1280, height: 800 };
const PHONE = { width: 390, height: 844 };
// How long one step may take (a cold wasm start on a busy 2-core machine is a few seconds).
const PATIENCE_MS = 60_000;

function parseArgs(argv) {
  const options = { mode: argv[0], runs: 7 };
  for (let i = 1; i < argv.length; i += 2) {
    const key = argv[i].replace(/^--/, '').replace(/-([a-z])/g, (_, c) => c.toUpperCase());
    options[key] = argv[i + 1];
  }
  options.runs = Number(options.runs);
  if (!['screenshots', 'measure'].includes(options.mode) || !options.baseUrl) {
    console.error('usage: node screenshots.mjs screenshots|measure --base-url URL [--operator-token T --viewer-token V --out DIR] [--dist DIR --runs N]');
    process.exit(2);
  }
  return options;
}

// A page whose uncaught errors (a Rust panic included) fail the run, and whose console errors
// are shown.
async function openPage(browser, viewport, extra = {}) {
  const context = await browser.newContext({ viewport, ...extra });
  const page = await context.newPage();
  page.setDefaultTimeout(PATIENCE_MS);
  page.errors = [];
  page.on('pageerror', (error) => page.errors.push(error));
  page.on('console', (message) => {
    if (message.type() === 'error') console.error(`  [console] ${message.text()}`);
  });
  return page;
}

function checkErrors(page, what) {
  if (page.errors.length > 0) {
    throw new Error(`${what}: the page threw:\n${page.errors.map((e) => e.stack ?? e).join('\n')}`);
  }
}

async function until(condition, what) {
  const started = Date.now();
  while (!(await condition())) {
    if (Date.now() - started > PATIENCE_MS) throw new Error(`timed out waiting for ${what}`);
    await new Promise((resolve) => setTimeout(resolve, 50));
  }
}

const askBox = (page) => page.getByRole('textbox', { name: 'Ask the robot' });
const transcript = (page) => page.getByRole('log', { name: 'Conversation with the robot' });

// Opens the app and waits until a question can be asked, signing in with `token` when the
// server asks for one.
async function openApp(page, baseUrl, token) {
  await page.goto(baseUrl);
  const tokenField = page.getByLabel('Access token');
  const ready = page.locator('body[data-ready="true"]');
  await until(async () => (await ready.count()) > 0 || (await tokenField.count()) > 0, 'the app or its sign-in');
  if ((await tokenField.count()) > 0) {
    if (!token) throw new Error('the server asks for a token and none was given');
    await tokenField.fill(token);
    await page.getByRole('button', { name: 'Sign in', exact: true }).click();
  }
  await ready.waitFor({ state: 'attached' });
  await until(() => askBox(page).isEnabled(), 'the question box to be enabled');
}

// Asks `query` in the question box and waits for the robot's answer to contain `answer`.
async function ask(page, query, answer) {
  await askBox(page).fill(query);
  await page.getByRole('button', { name: 'Send', exact: true }).click();
  await transcript(page).getByText(answer, { exact: false }).last().waitFor();
  await settle(page);
}

// Rebuts the newest answer and waits for the robot's reply to contain `answer`.
async function rebut(page, rebuttal, answer) {
  await page.getByRole('textbox', { name: /not right because/ }).last().fill(rebuttal);
  await page.getByRole('button', { name: 'Tell the robot', exact: true }).last().click();
  await transcript(page).getByText(answer, { exact: false }).last().waitFor();
  await settle(page);
}

// Nothing pending in the transcript, every 3D view has drawn (its canvas counts its frames in
// `data-renders`; a view that failed is hidden and says so in words), and two more frames drawn.
async function settle(page) {
  await until(async () => (await transcript(page).locator('[aria-busy="true"]').count()) === 0, 'pending answers');
  await until(
    () =>
      page.evaluate(() =>
        [...document.querySelectorAll('canvas[data-renders]')].every(
          (canvas) => Number(canvas.dataset.renders) > 0 || canvas.closest('.hidden') !== null,
        ),
      ),
    'the 3D views to draw',
  );
  await page.evaluate(() => new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve))));
}

// How many frames each 3D view has drawn so far, by its kind (twin, robot).
async function renderCounts(page) {
  return page.evaluate(() =>
    Object.fromEntries(
      [...document.querySelectorAll('canvas[data-renders]')].map((canvas) => [
        canvas.dataset.kind,
        Number(canvas.dataset.renders),
      ]),
    ),
  );
}

// Waits until every 3D view that is shown has drawn again since `before`, then settles.
async function redrawn(page, before) {
  await until(
    () =>
      page.evaluate(
        (before) =>
          [...document.querySelectorAll('canvas[data-renders]')].every(
            (canvas) =>
              canvas.closest('.hidden') !== null ||
              Number(canvas.dataset.renders) > (before[canvas.dataset.kind] ?? 0),
          ),
        before,
      ),
    'the 3D views to draw again',
  );
  await settle(page);
}

// A screenshot of the whole window made tall enough for the right column to show its Scene and
// Camera views without scrolling; the window's height is put back afterwards.
async function shootViews(page, out, name) {
  const camera = page.getByRole('region', { name: 'Camera', exact: true });
  const column = page.getByRole('complementary', { name: "The robot's models" });
  // Clicking in the object list scrolled the column; back to its top, where the Scene view is.
  const overflow = await column.evaluate((aside, camera) => {
    aside.scrollTop = 0;
    return Math.max(0, camera.getBoundingClientRect().bottom - aside.getBoundingClientRect().bottom + 8);
  }, await camera.elementHandle());
  const size = page.viewportSize();
  await page.setViewportSize({ width: size.width, height: size.height + Math.ceil(overflow) });
  await settle(page);
  await column.evaluate((aside) => {
    aside.scrollTop = 0;
  });
  await shoot(page, out, name);
  await page.setViewportSize(size);
  await settle(page);
}

async function shoot(page, out, name) {
  const file = path.join(out, name);
  await page.screenshot({ path: file });
  console.log(`wrote ${path.relative(process.cwd(), file)}`);
}

async function screenshots(options) {
  const out = options.out ?? 'docs/screenshots';
  fs.mkdirSync(out, { recursive: true });
  const browser = await chromium.launch(LAUNCH);
  try {
    // The operator on a tablet, mid-conversation: an explanation, a question back, a recovery.
    const tablet = await openPage(browser, TABLET);
    await openApp(tablet, options.baseUrl, options.operatorToken);
    await ask(tablet, "Why can't you pour into the green mug?", 'I could grasp the thermos first');
    await ask(tablet, 'What about the red apple?', 'What would you like me to do with the red apple?');
    await ask(tablet, "Why won't you put the green mug in the microwave?", 'the microwave');
    await rebut(tablet, 'But the microwave is open!', 'I have updated my model');
    checkErrors(tablet, 'tablet');
    // The transcript keeps the newest answer in view; scroll back so the question back and the
    // recovery below it are both on screen.
    await transcript(tablet).evaluate((log) => {
      const turns = log.querySelectorAll(':scope > li');
      log.scrollTop += turns[1].getBoundingClientRect().top - log.getBoundingClientRect().top;
    });
    await shoot(tablet, out, 'tablet-conversation.png');
    // The whole conversation: a window tall enough for the transcript not to scroll.
    const overflow = await transcript(tablet).evaluate((log) => log.scrollHeight - log.clientHeight);
    await tablet.setViewportSize({ width: TABLET.width, height: TABLET.height + overflow });
    await settle(tablet);
    await shoot(tablet, out, 'tablet-transcript.png');

    // A viewer: may ask, may not change the model.
    const viewer = await openPage(browser, TABLET);
    await openApp(viewer, options.baseUrl, options.viewerToken);
    await ask(viewer, 'Why can you not grasp the purple mug?', 'lilac mug');
    checkErrors(viewer, 'viewer');
    await shoot(viewer, out, 'viewer.png');

    // A phone.
    const phone = await openPage(browser, PHONE, { isMobile: true, hasTouch: true });
    await openApp(phone, options.baseUrl, options.operatorToken);
    await ask(phone, "Why can't you grasp the pineapple?", 'pineapple');
    checkErrors(phone, 'phone');
    await shoot(phone, out, 'phone.png');

    // An object the robot failed to see: the twin's truth has a second green mug behind the
    // fridge that the world model lacks. Last, as pointing it out and driving change the model
    // and the robot's pose that the screenshots above show.
    const hidden = await openPage(browser, TABLET);
    await openApp(hidden, options.baseUrl, options.operatorToken);
    await ask(hidden, "Why can't you grasp the green mug?", 'green mug');
    const scene = hidden.getByRole('region', { name: 'Scene', exact: true });
    await scene.getByRole('button', { name: /green mug by the fridge/ }).click();
    let before = await renderCounts(hidden);
    await scene.getByRole('button', { name: 'Yes, tell the robot', exact: true }).click();
    const drive = transcript(hidden).getByRole('button', { name: 'Drive there', exact: true });
    await drive.last().waitFor();
    await redrawn(hidden, before);
    checkErrors(hidden, 'hidden object');
    await shootViews(hidden, out, 'hidden-before.png');
    before = await renderCounts(hidden);
    await drive.last().click();
    await transcript(hidden).getByText('I drove there', { exact: false }).last().waitFor();
    await redrawn(hidden, before);
    checkErrors(hidden, 'hidden object, driven');
    await shootViews(hidden, out, 'hidden-after.png');
  } finally {
    await browser.close();
  }
}

// The release `.wasm` of `dist/`, raw and compressed as a server would send it.
function wasmSizes(dist) {
  const files = fs.readdirSync(dist).filter((f) => f.endsWith('.wasm'));
  if (files.length === 0) throw new Error(`${dist} holds no .wasm file`);
  return files.map((file) => {
    const bytes = fs.readFileSync(path.join(dist, file));
    return {
      file,
      raw: bytes.length,
      gzip: gzipSync(bytes, { level: 9 }).length,
      brotli: brotliCompressSync(bytes, { params: { [constants.BROTLI_PARAM_QUALITY]: 11 } }).length,
    };
  });
}

// Milliseconds from navigation start to the first moment the page is answerable: the app marks
// `body[data-ready=true]` and the question box is enabled. Recorded inside the page by a
// mutation observer, so polling from outside adds nothing.
async function timeToAnswerable(baseUrl) {
  // A fresh browser each time: an empty HTTP cache and no compiled wasm kept from a previous load.
  const browser = await chromium.launch(LAUNCH);
  try {
    const page = await openPage(browser, TABLET);
    await page.addInitScript(() => {
      const answerable = () => {
        const box = document.getElementById('ask-input');
        return document.body?.dataset.ready === 'true' && box !== null && !box.disabled;
      };
      const observer = new MutationObserver(() => {
        if (window.__answerableAt === undefined && answerable()) {
          window.__answerableAt = performance.now();
          observer.disconnect();
        }
      });
      observer.observe(document, { subtree: true, childList: true, attributes: true });
    });
    await page.goto(baseUrl);
    await page.waitForFunction(() => window.__answerableAt !== undefined, null, { timeout: PATIENCE_MS });
    // The mark must agree with what a person sees: the box found by its role and name.
    await until(() => askBox(page).isEnabled(), 'the question box');
    checkErrors(page, 'measured load');
    return await page.evaluate(() => ({
      answerable: window.__answerableAt,
      lexicon: Number(document.body.dataset.lexiconMs ?? NaN),
    }));
  } finally {
    await browser.close();
  }
}

const mb = (bytes) => `${(bytes / 1e6).toFixed(2)} MB`;
const median = (values) => {
  const sorted = [...values].sort((a, b) => a - b);
  const mid = Math.floor(sorted.length / 2);
  return sorted.length % 2 ? sorted[mid] : (sorted[mid - 1] + sorted[mid]) / 2;
};

async function measure(options) {
  const dist = options.dist ?? 'dist';
  for (const { file, raw, gzip, brotli } of wasmSizes(dist)) {
    console.log(`${file}: ${mb(raw)} raw, ${mb(gzip)} gzip -9, ${mb(brotli)} brotli -11`);
  }
  const times = [];
  const lexicon = [];
  for (let run = 0; run < options.runs; run += 1) {
    const { answerable: ms, lexicon: lexiconMs } = await timeToAnswerable(options.baseUrl);
    times.push(ms);
    lexicon.push(lexiconMs);
    console.log(`  load ${run + 1}: ${ms.toFixed(0)} ms (the lexicon's parse ${lexiconMs.toFixed(0)} ms of it)`);
  }
  console.log(
    `time from navigation to the first answerable page: median ${median(times).toFixed(0)} ms of ${times.length} cold loads ` +
      `(min ${Math.min(...times).toFixed(0)}, max ${Math.max(...times).toFixed(0)}) in headless Chromium (${CHROMIUM}), served from loopback`,
  );
  console.log(
    `parsing the embedded lexicon in the page (body[data-lexicon-ms]): median ${median(lexicon).toFixed(0)} ms ` +
      `(min ${Math.min(...lexicon).toFixed(0)}, max ${Math.max(...lexicon).toFixed(0)})`,
  );
}

const options = parseArgs(process.argv.slice(2));
try {
  if (options.mode === 'screenshots') await screenshots(options);
  else await measure(options);
} catch (error) {
  console.error(error.stack ?? error);
  process.exit(1);
}
