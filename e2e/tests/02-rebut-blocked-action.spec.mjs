// Flow 2: a blocked action (D_SA) rebutted by typing. The preview (computed in the browser,
// nothing changed yet) shows the change; the server accepts the recovery; the action graph
// shows the action available and the history shows the change; Undo brings the old model back.

import { ask, expect, rebut, region, test } from '../support/app.mjs';

const QUERY = "Why won't you put the green mug in the microwave?";
const ACTION = 'Put the green mug in the microwave';

test('a typed rebuttal of a blocked action is previewed, accepted, shown in the panels, and undone', async ({ app }) => {
  const page = await app.open('operator');
  const actions = region(page, 'Action graph');
  const available = actions.getByRole('list', { name: /^I can do now/ });
  const world = region(page, 'World model');
  const history = region(page, 'Changes');
  const microwave = world.getByRole('listitem').filter({ hasText: /^The microwave/ });

  const asked = await test.step('ask why the green mug does not go in the microwave', async () => {
    const asked = await ask(page, QUERY);
    await expect(asked.getByText('something is in the way', { exact: true })).toBeVisible();
    await expect(asked).toContainText('I believe the microwave is closed');
    await expect(available.getByRole('listitem').filter({ hasText: ACTION })).toHaveCount(0);
    await expect(microwave).toContainText('closed');
    await expect(history).toContainText('Nobody has changed the robot\'s model yet.');
    return asked;
  });

  await test.step('type the rebuttal: the preview shows the change before anything is sent', async () => {
    await asked.getByRole('textbox', { name: /not right because/ }).fill('But the microwave is open!');
    await expect(asked.getByText('If you send this (checked on this tablet, nothing is changed yet):')).toBeVisible();
    await expect(asked).toContainText('I would believe that the microwave is open');
    await expect(asked).toContainText(/Then I could .*put the green mug in the microwave/);
    // Only a preview: the panels still show the old model.
    await expect(microwave).toContainText('closed');
  });

  await test.step('tell the robot: the recovery is accepted', async () => {
    await rebut(page, asked, 'But the microwave is open!');
    await expect(asked.getByText("I've updated my model", { exact: true })).toBeVisible();
    await expect(asked.getByRole('heading', { name: 'What changed in my model' })).toBeVisible();
  });

  await test.step('the panels show the new model: the action is available, the change is in the history', async () => {
    await expect(available.getByRole('listitem').filter({ hasText: ACTION })).toHaveCount(1);
    await expect(microwave).toContainText('open');
    await expect(microwave).not.toContainText('closed');
    await expect(history.getByText('Corrected, change 1')).toBeVisible();
    await expect(history).toContainText('The microwave is open');
    await app.shoot(page, 'accepted');
  });

  await test.step('Undo brings the old model back', async () => {
    await history.getByRole('button', { name: /^Undo: / }).click();
    await expect(history.getByText('Undone, change 2')).toBeVisible();
    await expect(history).toContainText('(undone by change 2)');
    await expect(microwave).toContainText('closed');
    await expect(available.getByRole('listitem').filter({ hasText: ACTION })).toHaveCount(0);
  });
});
