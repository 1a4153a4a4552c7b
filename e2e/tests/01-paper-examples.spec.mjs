// Flow 1: the paper's five kitchen examples, typed. Each answer appears in words with the badge
// of its divergence, and the object it is about is marked in the Scene panel and its 3D view.

import { ask, expect, frames, redrawn, region, test } from '../support/app.mjs';

const EXAMPLES = [
  {
    query: "Why can't you grasp the pineapple?",
    badge: "I don't know this object",
    words: "I don't know what a pineapple is",
    about: null,
  },
  {
    query: 'Why can you not grasp the purple mug?',
    badge: "I haven't seen it",
    words: "I know what a lilac mug is, but I don't see one",
    about: null,
  },
  {
    query: "Why can't you cut the apple?",
    badge: "I wasn't trained for this",
    words: 'I have not been trained to do it with the red apple',
    about: 'red apple',
  },
  {
    query: "Why can't you pour into the green mug?",
    badge: 'something is in the way',
    words: 'I believe the thermos is not grasped yet',
    // The twin also holds a green mug the robot missed, so this one is told apart.
    about: 'green mug on the table',
  },
  {
    query: 'Why can you not grasp the apple?',
    badge: 'I can, after all',
    words: 'I can grasp the red apple right now',
    about: 'red apple',
  },
];

test('the five kitchen examples are answered in words, with badges and the object marked', async ({ app }) => {
  const page = await app.open('operator');
  const scene = region(page, 'Scene');
  for (const example of EXAMPLES) {
    await test.step(`ask "${example.query}"`, async () => {
      const before = await frames(page);
      const turn = await ask(page, example.query);
      await expect(turn.getByText(example.badge, { exact: true })).toBeVisible();
      await expect(turn).toContainText(example.words);
      // Never a raw symbol in what the person reads.
      await expect(turn).not.toContainText(/\w+\$\d+/);
      const current = scene.locator('li[aria-current="true"]');
      if (example.about) {
        await expect(current).toHaveCount(1);
        await expect(current.getByRole('button')).toHaveText(new RegExp(`^the ${example.about}$`, 'i'));
        await expect(current).toContainText('asked about');
        // The 3D view draws it highlighted, with its label saying so.
        await redrawn(page, 'twin', before);
        await expect(scene.getByText(`${example.about} (asked about)`, { exact: true })).toBeVisible();
      } else {
        await expect(current).toHaveCount(0);
      }
    });
  }
});
