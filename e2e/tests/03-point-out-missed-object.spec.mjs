// Flow 3: an object the robot failed to see (D_SO), pointed out by a tap on it in the camera
// view. The breakfast scene's twin holds a water bottle whose centre is hidden behind the bread
// bin (so perception, which looks at centres, missed it) while its top shows above the bin. The
// tap is on the canvas itself, at the pixel where a plain pinhole camera with the scene's camera
// model (heading along the base, `hfov_deg`, square pixels) puts a point of the bottle's visible
// top: the page's picking must find the bottle there. Then the movement suggestion appears as
// steps and in the scene, and the bottle enters the world model panel.

import { ask, expect, frames, redrawn, region, test, transcript } from '../support/app.mjs';

test.use({ serverOptions: { scene: 'breakfast' } });

const QUERY = "Why can't you grasp the water bottle?";
// A point on the front of the bottle, above the bread bin (metres; the robot at the origin
// facing +x, its camera 1.1 m above the floor with a 70 degree horizontal field of view).
const POINT = { forward: 1.265, left: -0.52, up: 0.95 };
const CAMERA = { height: 1.1, hfovDeg: 70 };

/** Where a pinhole camera looking along +x draws `point` on a canvas of `box` (CSS pixels). */
function pixelOf(point, box) {
  const focal = box.width / 2 / Math.tan(((CAMERA.hfovDeg / 2) * Math.PI) / 180);
  return {
    x: box.x + box.width / 2 - (point.left / point.forward) * focal,
    y: box.y + box.height / 2 - ((point.up - CAMERA.height) / point.forward) * focal,
  };
}

test('a tap on a missed object in the camera view adds it, with a verified movement shown as steps and in the scene', async ({ app }) => {
  const page = await app.open('operator');
  const camera = region(page, 'Camera');
  const scene = region(page, 'Scene');
  const world = region(page, 'World model');
  const bottleInWorld = world.getByRole('listitem').filter({ hasText: /^The water bottle/ });

  const asked = await test.step('ask about the water bottle: the robot has not seen one', async () => {
    const asked = await ask(page, QUERY);
    await expect(asked.getByText("I haven't seen it", { exact: true })).toBeVisible();
    await expect(bottleInWorld).toHaveCount(0);
    // Perception missed it: the camera's list of what it sees does not have it.
    await expect(camera.getByRole('button', { name: /water bottle/i })).toHaveCount(0);
    return asked;
  });

  await test.step('tap the top of the bottle, above the bread bin, in the camera view', async () => {
    const canvas = camera.getByRole('img', { name: /What the robot's camera sees/ });
    await canvas.scrollIntoViewIfNeeded();
    await expect.poll(async () => (await frames(page)).robot ?? 0).toBeGreaterThan(0);
    const box = await canvas.boundingBox();
    const at = pixelOf(POINT, box);
    await page.mouse.click(at.x, at.y);
    await expect(camera.getByRole('status')).toContainText('You missed this: the water bottle.');
  });

  const before = await frames(page);
  await test.step('confirm: the robot is told, and answers with a movement it checked in its twin', async () => {
    await camera.getByRole('button', { name: 'Yes, tell the robot', exact: true }).click();
    await expect(asked.getByText('this is the water bottle', { exact: true })).toBeVisible();
    await expect(transcript(page).locator('[aria-busy="true"]')).toHaveCount(0);
    await expect(asked.getByText("I've updated my model", { exact: true })).toBeVisible();
    await expect(asked).toContainText('I checked this in my digital twin');
  });

  await test.step('the movement appears as steps and in the scene', async () => {
    await expect(asked.getByRole('heading', { name: 'How to move so that I can see it' })).toBeVisible();
    const steps = asked.getByRole('list').filter({ has: page.getByRole('listitem').filter({ hasText: /drive|turn/i }) });
    await expect(steps.getByRole('listitem').first()).toContainText(/drive|turn/i);
    await expect(asked.getByRole('button', { name: 'Drive there', exact: true })).toBeVisible();
    await expect(scene).toContainText(/Dashed in the scene: the suggested movement \(drive .*\)/);
    await redrawn(page, 'twin', before);
  });

  await test.step('the bottle is in the world model panel', async () => {
    await expect(bottleInWorld).toHaveCount(1);
    await expect(bottleInWorld).toContainText('on the table');
  });
});
