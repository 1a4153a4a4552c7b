// Flow 9: a robot behind rosbridge (scripted on loopback) sends its world model and camera
// frames. The Camera panel shows the latest picture, at its own size, with the twin's objects
// outlined over it by the camera model; a newer frame replaces it; when the robot's link drops
// the page says so and keeps the last picture.

import { ask, expect, region, test, topStatus } from '../support/app.mjs';
import { scriptedRobot } from '../support/robot.mjs';

const robot = await scriptedRobot();
test.use({ serverOptions: { robotUrl: robot.url } });
test.afterAll(async () => robot.close());

/** A JPEG of `width` x `height` drawn in the page (a stand-in for what the camera recorded). */
async function jpeg(page, width, height) {
  return page.evaluate(
    async ([width, height]) => {
      const canvas = new OffscreenCanvas(width, height);
      const g = canvas.getContext('2d');
      g.fillStyle = '#d8d2c4';
      g.fillRect(0, 0, width, height);
      g.fillStyle = '#8a6a44';
      g.fillRect(0, height * 0.62, width, height * 0.38);
      const bytes = new Uint8Array(await (await canvas.convertToBlob({ type: 'image/jpeg', quality: 0.8 })).arrayBuffer());
      let binary = '';
      for (const byte of bytes) binary += String.fromCharCode(byte);
      return btoa(binary);
    },
    [width, height],
  );
}

test("the robot's camera pictures arrive over rosbridge and are shown with the twin's outlines", async ({ app, server }) => {
  const page = await app.open('operator');
  const camera = region(page, 'Camera');
  const picture = camera.getByRole('img', { name: "The latest picture from the robot's camera" });
  const naturalWidth = () => picture.evaluate((img) => img.naturalWidth);

  await test.step('the server connects to the robot, which sends its world model', async () => {
    await robot.connected();
    await expect.poll(() => robot.received.map((m) => `${m.op} ${m.topic}`).sort()).toEqual([
      'advertise /reconcile/base_move',
      'subscribe /camera/image/compressed',
      'subscribe /reconcile/world_model',
    ]);
    const world = await (await fetch(`${server.url}/api/world`)).json();
    const state = world.state.map((l) => (l === '(closed microwave$5)' ? '(open microwave$5)' : l));
    robot.publishWorld({ instances: world.instances, state, base: [0, 0, 0] });
    await expect(topStatus(page)).toContainText('Connected');
    await expect(region(page, 'Changes').getByText(/^Seen by the robot, change 1/)).toBeVisible();
    await expect(region(page, 'World model').getByRole('listitem').filter({ hasText: /^The microwave/ })).toContainText('open');
    await expect(picture).toHaveCount(0);
  });

  await test.step('a camera frame is shown at its size, outlined with the objects the twin puts in view', async () => {
    robot.publishFrame(await jpeg(page, 320, 240));
    await expect(picture).toBeVisible();
    await expect.poll(naturalWidth).toBe(320);
    // A ROS robot sends pictures, not which objects are in them: the panel says so.
    await expect(camera).toContainText('The robot does not say which objects its camera sees');
    const figure = camera.getByRole('figure');
    await expect(figure).toContainText("The camera's latest picture, with the objects of the twin outlined.");
    for (const object of ['thermos', 'red apple', 'microwave']) {
      await expect(figure.getByText(object, { exact: true })).toBeAttached();
    }
  });

  await test.step('a newer frame replaces it', async () => {
    robot.publishFrame(await jpeg(page, 400, 300));
    await expect.poll(naturalWidth).toBe(400);
  });

  await test.step('the answers follow the robot: the microwave it saw open', async () => {
    const asked = await ask(page, "Why won't you put the green mug in the microwave?");
    await expect(asked.getByText('I can, after all', { exact: true })).toBeVisible();
  });

  await test.step('the link drops: the page says so and keeps the last picture', async () => {
    robot.drop();
    await expect(topStatus(page)).toContainText('Robot not connected');
    await expect(page.getByText('The robot is not connected.', { exact: true })).toBeVisible();
    await expect(picture).toBeVisible();
    await expect.poll(naturalWidth).toBe(400);
  });
});
