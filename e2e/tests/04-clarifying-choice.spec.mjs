// Flow 4: the robot asks back ("What would you like me to do with the red apple?"), the person
// taps one of the choices, and the same turn ends in the explanation of what was chosen.

import { ask, expect, settled, test } from '../support/app.mjs';

test('a clarifying question answered by tapping a choice ends in the right explanation', async ({ app }) => {
  const page = await app.open('operator');
  const asked = await test.step('ask about the apple without saying what to do with it', async () => {
    const asked = await ask(page, 'What about the red apple?');
    await expect(asked).toContainText('What would you like me to do with the red apple?');
    return asked;
  });

  await test.step('the choices are buttons in words, not symbols', async () => {
    const choices = asked.getByRole('list', { name: 'Choose one' });
    await expect(choices.getByRole('button')).toHaveText(['Grasp the red apple', 'Put the red apple in the drawer']);
  });

  await test.step('tap "Put the red apple in the drawer": the same turn answers it', async () => {
    await asked.getByRole('button', { name: 'Put the red apple in the drawer', exact: true }).click();
    await settled(page);
    await expect(asked.getByText('You chose', { exact: true })).toBeVisible();
    await expect(asked.getByText('I can, after all', { exact: true })).toBeVisible();
    await expect(asked).toContainText('I can put the red apple in the drawer right now');
    // One turn: the choice continued it rather than starting another.
    await expect(page.getByRole('log').getByRole('listitem').filter({ hasText: 'What about the red apple?' })).toHaveCount(1);
    await expect(asked.getByRole('list', { name: 'Choose one' })).toHaveCount(0);
  });
});
