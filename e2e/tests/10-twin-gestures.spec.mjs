// Flow 10: the twin view moved by touch on a touch screen, as a person does on the tablet: two
// fingers apart zoom in, one finger drags to turn it, two fingers together move it, the wheel and
// the keys do the same with a mouse and a keyboard, and "Reset view" brings it back. What moves is
// read off the labels the view places over its canvas (where the view projects each object).
// Touches are sent through the Chrome DevTools Protocol, as a touch screen sends them.

import { expect, frames, redrawn, region, test } from '../support/app.mjs';

/** The centre of each label of the Scene's view, by its words. */
async function labels(scene) {
  const found = {};
  for (const name of ['drawer', 'microwave', 'red apple']) {
    const label = scene.getByText(name, { exact: true });
    const box = (await label.count()) === 1 ? await label.boundingBox() : null;
    if (box) found[name] = { x: box.x + box.width / 2, y: box.y + box.height / 2 };
  }
  return found;
}

const spread = (at) =>
  at.drawer && at.microwave ? Math.hypot(at.drawer.x - at.microwave.x, at.drawer.y - at.microwave.y) : Number.NaN;

/** How far the labels found in both moved, in all (CSS pixels). */
function moved(from, to) {
  return Object.keys(from)
    .filter((name) => to[name])
    .reduce((sum, name) => sum + Math.hypot(to[name].x - from[name].x, to[name].y - from[name].y), 0);
}

/** No tap was taken: no offer in the Scene panel and nothing put in the question box. */
async function nothingPicked(page, scene) {
  await expect(scene.getByText(/^(I put|You missed this|That is the)/)).toHaveCount(0);
  await expect(page.getByRole('textbox', { name: 'Ask the robot' })).toHaveValue('');
}

/** Touch points moved from `from` to `to` (arrays of [x, y]) in `steps` moves. */
async function touch(cdp, from, to, steps = 8) {
  const points = (k) =>
    from.map(([x, y], i) => ({ x: x + ((to[i][0] - x) * k) / steps, y: y + ((to[i][1] - y) * k) / steps, id: i }));
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: points(0) });
  for (let k = 1; k <= steps; k += 1) {
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: points(k) });
  }
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
}

test('the twin view zooms, turns and moves by touch, wheel and keys, and Reset view brings it back', async ({ app }) => {
  const page = await app.open('tablet', { touch: true });
  const scene = region(page, 'Scene');
  const canvas = scene.getByRole('img', { name: /The robot's model in 3D/ });
  const cdp = await page.context().newCDPSession(page);
  await expect.poll(async () => (await frames(page)).twin ?? 0).toBeGreaterThan(0);
  const box = await canvas.boundingBox();
  const mid = { x: box.x + box.width / 2, y: box.y + box.height / 2 };
  const home = await labels(scene);
  expect(Object.keys(home)).toEqual(['drawer', 'microwave', 'red apple']);

  await test.step('nothing is drawn while nothing changes', async () => {
    const idle = await frames(page);
    await page.waitForTimeout(1500);
    expect(await frames(page)).toEqual(idle);
  });

  await test.step('two fingers moving apart zoom in', async () => {
    const before = await frames(page);
    await touch(cdp, [[mid.x - 40, mid.y], [mid.x + 40, mid.y]], [[mid.x - 70, mid.y], [mid.x + 70, mid.y]]);
    await redrawn(page, 'twin', before);
    await expect.poll(async () => spread(await labels(scene)) / spread(home)).toBeGreaterThan(1.3);
    // A pinch is not a tap: nothing was picked (a tap on an object fills the question box).
    await nothingPicked(page, scene);
  });

  await test.step('Reset view brings the view back', async () => {
    await scene.getByRole('button', { name: 'Reset view', exact: true }).click();
    await expect.poll(async () => Math.abs(spread(await labels(scene)) - spread(home))).toBeLessThan(2);
  });

  await test.step('one finger dragged sideways turns the scene around', async () => {
    await touch(cdp, [[mid.x - 60, mid.y + 40]], [[mid.x + 60, mid.y + 40]]);
    await expect.poll(async () => moved(home, await labels(scene))).toBeGreaterThan(20);
    await nothingPicked(page, scene);
    await scene.getByRole('button', { name: 'Reset view', exact: true }).click();
  });

  await test.step('two fingers moved together move the scene', async () => {
    await expect.poll(async () => Math.abs((await labels(scene)).drawer.x - home.drawer.x)).toBeLessThan(2);
    await touch(cdp, [[mid.x - 40, mid.y], [mid.x + 40, mid.y]], [[mid.x - 40, mid.y + 50], [mid.x + 40, mid.y + 50]]);
    await expect.poll(async () => (await labels(scene)).drawer.y - home.drawer.y).toBeGreaterThan(20);
    // Moved, not zoomed: the labels keep their distance.
    const moved = await labels(scene);
    expect(spread(moved) / spread(home)).toBeGreaterThan(0.9);
    expect(spread(moved) / spread(home)).toBeLessThan(1.1);
    await scene.getByRole('button', { name: 'Reset view', exact: true }).click();
  });

  await test.step('the mouse wheel zooms and the arrow keys turn it, with the view focused', async () => {
    await expect.poll(async () => Math.abs(spread(await labels(scene)) - spread(home))).toBeLessThan(2);
    await page.mouse.move(mid.x, mid.y);
    await page.mouse.wheel(0, -200);
    await expect.poll(async () => spread(await labels(scene)) / spread(home)).toBeGreaterThan(1.1);
    await scene.getByRole('button', { name: 'Reset view', exact: true }).click();
    await canvas.focus();
    for (let i = 0; i < 3; i += 1) await page.keyboard.press('ArrowLeft');
    await expect.poll(async () => moved(home, await labels(scene))).toBeGreaterThan(20);
  });

  await test.step('the top-down view looks straight down, and is undone by Reset view', async () => {
    const topDown = scene.getByRole('button', { name: 'Top-down view', exact: true });
    await topDown.click();
    await expect(topDown).toHaveAttribute('aria-pressed', 'true');
    await scene.getByRole('button', { name: 'Reset view', exact: true }).click();
    await expect(topDown).toHaveAttribute('aria-pressed', 'false');
    await expect.poll(async () => Math.abs(spread(await labels(scene)) - spread(home))).toBeLessThan(2);
  });
});
