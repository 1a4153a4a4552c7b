// The fixtures and the person's moves shared by the flows: a real server per test, pages that
// keep their browser console and are photographed at the end, and asking, rebutting and tapping
// as a person does, with elements found by their accessible role and name.

import { test as base, expect } from '@playwright/test';
import fs from 'node:fs';
import path from 'node:path';
import { OUT, Server } from './server.mjs';

export { expect };

export const TABLET = { width: 1280, height: 800 };
export const TOKENS = { operator: 'e2e-operator-token', viewer: 'e2e-viewer-token' };

/** The file's name without `.spec.mjs`: the name of the test's screenshots and logs. */
function slugOf(testInfo) {
  return path.basename(testInfo.file).replace(/\.spec\.m?js$/, '');
}

export const test = base.extend({
  /** How the test's server is started (see `Server.start`); `test.use({ serverOptions })`. */
  serverOptions: [{}, { option: true }],

  /** The real `reconcile serve` for this test, stopped and its folder removed afterwards. */
  server: async ({ serverOptions }, use, testInfo) => {
    fs.mkdirSync(OUT, { recursive: true });
    const log = path.join(OUT, `${slugOf(testInfo)}.server.log`);
    fs.writeFileSync(log, '');
    const server = await Server.start({ ...serverOptions, log });
    await use(server);
    await server.stop();
    if (testInfo.status === testInfo.expectedStatus) fs.rmSync(log, { force: true });
  },

  /**
   * `open(name, { token, viewport, touch })` opens the app in a fresh browser context (its own storage, as another
   * browser would be) and waits until a question can be asked. At the end every page opened is
   * photographed into `target/e2e/<flow>[-<name>].png` and its console kept next to it, and a page
   * that threw (a Rust panic included) fails the test.
   */
  app: async ({ browser, server }, use, testInfo) => {
    const pages = [];
    const open = async (name, { token = null, viewport = TABLET, touch = false } = {}) => {
      const context = await browser.newContext({ viewport, hasTouch: touch });
      const page = await context.newPage();
      const record = { name, page, context, console: [], thrown: [] };
      page.on('console', (message) => record.console.push(`[${message.type()}] ${message.text()}`));
      page.on('pageerror', (error) => {
        record.thrown.push(error);
        record.console.push(`[uncaught] ${error.stack ?? error}`);
      });
      pages.push(record);
      await openApp(page, server.url, token);
      return page;
    };
    const slug = slugOf(testInfo);
    /** A screenshot in the middle of a flow: `target/e2e/<flow>-<label>.png`. */
    const shoot = async (page, label) => {
      const shot = path.join(OUT, `${slug}-${label}.png`);
      const size = page.viewportSize();
      await showWholeColumn(page);
      await page.screenshot({ path: shot });
      await page.setViewportSize(size);
      await testInfo.attach(`${label}.png`, { path: shot, contentType: 'image/png' });
    };
    await use({ open, shoot });
    for (const { name, page, context, console: lines } of pages) {
      const base = pages.length > 1 ? `${slug}-${name}` : slug;
      const shot = path.join(OUT, `${base}.png`);
      try {
        await showWholeColumn(page);
        await page.screenshot({ path: shot });
        await testInfo.attach(`${name}.png`, { path: shot, contentType: 'image/png' });
      } catch (error) {
        lines.push(`[e2e] no end-state screenshot: ${error.message}`);
      }
      const log = path.join(OUT, `${base}.console.txt`);
      fs.writeFileSync(log, `${lines.join('\n')}\n`);
      await testInfo.attach(`${name}.console.txt`, { path: log, contentType: 'text/plain' });
      await context.close();
    }
    const thrown = pages.flatMap((p) => p.thrown.map((e) => `${p.name}: ${e.stack ?? e}`));
    if (thrown.length > 0) throw new Error(`the page threw:\n${thrown.join('\n')}`);
  },
});

/**
 * Makes the window tall enough for the panels' 3D views (Scene, Camera) and the World model to
 * show without scrolling the column, scrolled to its top, so an end-state screenshot shows them
 * beside the conversation.
 */
async function showWholeColumn(page) {
  const column = page.getByRole('complementary', { name: "The robot's models" });
  if ((await column.count()) === 0) return;
  await column.evaluate((aside) => {
    aside.scrollTop = 0;
  });
  const overflow = await column.evaluate((aside) => {
    const bottoms = ['scene-title', 'camera-title', 'world-title']
      .map((id) => document.getElementById(id)?.closest('section')?.getBoundingClientRect().bottom ?? 0);
    return Math.max(0, Math.max(...bottoms) - aside.getBoundingClientRect().bottom + 8);
  });
  const size = page.viewportSize();
  if (overflow > 0) await page.setViewportSize({ width: size.width, height: Math.ceil(size.height + overflow) });
  await column.evaluate((aside) => {
    aside.scrollTop = 0;
  });
  await page.evaluate(() => new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve))));
}

export const askBox = (page) => page.getByRole('textbox', { name: 'Ask the robot' });
export const transcript = (page) => page.getByRole('log', { name: 'Conversation with the robot' });
export const region = (page, name) => page.getByRole('region', { name, exact: true });
export const topStatus = (page) => page.getByRole('banner').getByRole('status');

/** Opens the app, signs in with `token` when the server asks for one, and waits until a question can be asked. */
export async function openApp(page, url, token) {
  await page.goto(url);
  const tokenField = page.getByLabel('Access token');
  const box = askBox(page);
  const ready = page.locator('body[data-ready="true"]');
  await expect(tokenField.or(ready).first()).toBeAttached();
  if (await tokenField.isVisible()) {
    if (!token) throw new Error('the server asks for a token and the test gave none');
    await tokenField.fill(token);
    await page.getByRole('button', { name: 'Sign in', exact: true }).click();
  }
  await expect(page.locator('body')).toHaveAttribute('data-ready', 'true');
  await expect(box).toBeEnabled();
}

/** The turn of the transcript that asked `query` (the newest such turn). */
export function turn(page, query) {
  return transcript(page).getByRole('listitem').filter({ hasText: query }).last();
}

/** Types `query` into the question box, sends it, and waits for the robot's answer; returns its turn. */
export async function ask(page, query) {
  await askBox(page).fill(query);
  await page.getByRole('button', { name: 'Send', exact: true }).click();
  const asked = turn(page, query);
  await expect(asked).toBeVisible();
  await settled(page);
  return asked;
}

/** Types `rebuttal` under the turn's answer and tells the robot; waits for its reply. */
export async function rebut(page, asked, rebuttal) {
  await asked.getByRole('textbox', { name: /not right because/ }).fill(rebuttal);
  await asked.getByRole('button', { name: 'Tell the robot', exact: true }).click();
  await expect(asked.getByText(rebuttal, { exact: true })).toBeVisible();
  await settled(page);
}

/** Nothing pending in the transcript ("is thinking", "is checking"). */
export async function settled(page) {
  await expect(transcript(page).locator('[aria-busy="true"]')).toHaveCount(0);
}

/** How many frames each 3D view has drawn (`twin`, `robot`), as its canvas counts them. */
export async function frames(page) {
  return page.evaluate(() =>
    Object.fromEntries(
      [...document.querySelectorAll('canvas[data-renders]')].map((c) => [c.dataset.kind, Number(c.dataset.renders)]),
    ),
  );
}

/** Waits until the view of `kind` has drawn a frame since `before` (from `frames`). */
export async function redrawn(page, kind, before) {
  await expect.poll(async () => (await frames(page))[kind] ?? 0).toBeGreaterThan(before[kind] ?? 0);
}
