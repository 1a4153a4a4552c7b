// Flow 7: the server is configured with a language model whose server fails (a scripted
// loopback server answering 500 to every call). The page still answers in words, marked as
// coming from the embedded matcher, never an error page.

import { expect as bare } from '@playwright/test';
import { ask, expect, test } from '../support/app.mjs';
import { failingModelServer } from '../support/server.mjs';

const model = await failingModelServer(500);
test.use({ serverOptions: { llmUrl: model.url } });
test.afterAll(async () => model.close());

test('when the language model fails, answers come from the embedded matcher, in words', async ({ app }) => {
  const page = await app.open('operator');
  for (const [query, badge, words] of [
    ["Why can't you pour into the green mug?", 'something is in the way', 'I believe the thermos is not grasped yet'],
    ["Why can't you grasp the pineapple?", "I don't know this object", "I don't know what a pineapple is"],
  ]) {
    await test.step(`ask "${query}"`, async () => {
      const calls = model.seen.length;
      const asked = await ask(page, query);
      await expect(asked.getByText(badge, { exact: true })).toBeVisible();
      await expect(asked).toContainText(words);
      await expect(asked.getByText('(Answered by my built-in word matcher: the language model did not answer.)')).toBeVisible();
      await expect(asked.getByRole('button', { name: 'Try again' })).toHaveCount(0);
      // The answer went through the language model first: the scripted server was asked.
      bare(model.seen.length).toBeGreaterThan(calls);
      bare(model.seen.at(-1).url).toBe('/v1/chat/completions');
    });
  }
});
