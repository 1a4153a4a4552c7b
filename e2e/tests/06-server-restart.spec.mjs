// Flow 6: the robot's server dies (SIGKILL, no clean stop) and comes back on the same database.
// Meanwhile the page says it is offline and answers from the core in the browser; then it
// reconnects by itself and shows every change made before the restart.

import { ask, expect, rebut, region, test, topStatus } from '../support/app.mjs';

test('the page answers offline while the server is down, reconnects by itself, and keeps every change', async ({ app, server, browser }) => {
  const page = await app.open('operator');
  const history = region(page, 'Changes');
  const microwave = region(page, 'World model').getByRole('listitem').filter({ hasText: /^The microwave/ });

  await test.step('change the model twice before the crash', async () => {
    const microwaveTurn = await ask(page, "Why won't you put the green mug in the microwave?");
    await rebut(page, microwaveTurn, 'But the microwave is open!');
    await expect(microwaveTurn.getByText("I've updated my model", { exact: true })).toBeVisible();
    const cabinetTurn = await ask(page, "Why can't you put the green mug in the kitchen cabinet?");
    await rebut(page, cabinetTurn, 'But the kitchen cabinet is open!');
    await expect(cabinetTurn.getByText("I've updated my model", { exact: true })).toBeVisible();
    await expect(history.getByText('Corrected, change 2')).toBeVisible();
    await expect(topStatus(page)).toContainText('Connected');
  });

  await test.step('kill the server: the page says it is offline', async () => {
    await server.kill();
    await expect(topStatus(page)).toContainText('Server offline');
    await expect(page.getByText("The robot's server can't be reached.")).toBeVisible();
    await expect(page.getByText('I try to reconnect by myself')).toBeVisible();
  });

  await test.step('ask while offline: the tablet answers from its copy of the model, and says so', async () => {
    const asked = await ask(page, "Why can't you pour into the green mug?");
    await expect(asked.getByText("Answered on this tablet; the robot's server is offline.")).toBeVisible();
    await expect(asked.getByText('something is in the way', { exact: true })).toBeVisible();
    await expect(asked).toContainText('I believe the thermos is not grasped yet');
  });

  await test.step('restart the server on the same database: the page reconnects by itself', async () => {
    await server.restart();
    // The reconnection backs off from 1 s doubling; within a few of its steps it is back.
    await expect(topStatus(page)).toContainText('Connected', { timeout: 45_000 });
    await expect(page.getByText("The robot's server can't be reached.")).toHaveCount(0);
  });

  await test.step('every change made before the restart is there, on this page and on a new one', async () => {
    await expect(history.getByText('Corrected, change 1')).toBeVisible();
    await expect(history.getByText('Corrected, change 2')).toBeVisible();
    await expect(microwave).toContainText('open');
    const fresh = await app.open('after-restart');
    const freshHistory = region(fresh, 'Changes');
    await expect(freshHistory.getByText('Corrected, change 1')).toBeVisible();
    await expect(freshHistory.getByText('Corrected, change 2')).toBeVisible();
    await expect(region(fresh, 'World model').getByRole('listitem').filter({ hasText: /^The microwave/ })).toContainText('open');
  });

  await test.step('the server answers again: Undo on the first page reaches it', async () => {
    await history.getByRole('button', { name: /^Undo: / }).click();
    await expect(history.getByText('Undone, change 3')).toBeVisible();
  });
});
