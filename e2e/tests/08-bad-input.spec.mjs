// Flow 8: bad input from the page. An empty question and 200 kB pasted into the box get a clear
// message and are not sent; the page keeps working; the server refuses an oversized request
// sent around the page with a clear error and its model is unchanged.

import { ask, expect, region, test, transcript } from '../support/app.mjs';

const PASTED = 'Why can you not grasp the purple mug? '.repeat(5300).slice(0, 200_000);

test('an empty question and 200 kB pasted into the box get a clear message, and nothing breaks', async ({ app, server }) => {
  const page = await app.open('operator');
  const box = page.getByRole('textbox', { name: 'Ask the robot' });
  const send = page.getByRole('button', { name: 'Send', exact: true });
  const turns = transcript(page).getByRole('listitem').filter({ has: page.getByText('You', { exact: true }) });

  await test.step('send an empty question', async () => {
    await box.fill('   ');
    await send.click();
    await expect(page.getByRole('alert')).toHaveText('Please type or say a question first.');
    await expect(box).toHaveAttribute('aria-invalid', 'true');
    await expect(turns).toHaveCount(0);
  });

  await test.step('paste 200 kB and send it', async () => {
    await box.fill(PASTED);
    // Typing again clears the message of the empty question.
    await expect(page.getByRole('alert')).toHaveCount(0);
    await send.click();
    await expect(page.getByRole('alert')).toHaveText(
      'That is 200,000 characters long. A question can be at most 2,000 characters: please shorten it. Nothing was sent.',
    );
    await expect(turns).toHaveCount(0);
    // The words stay in the box to be fixed.
    await expect(box).toHaveValue(PASTED);
  });

  await test.step('a rebuttal that is too long gets the same kind of message', async () => {
    const asked = await ask(page, "Why won't you put the green mug in the microwave?");
    await asked.getByRole('textbox', { name: /not right because/ }).fill(PASTED);
    await asked.getByRole('button', { name: 'Tell the robot', exact: true }).click();
    await expect(asked.getByRole('alert')).toContainText('That is 200,000 characters long. What you tell the robot can be at most 2,000');
    await expect(asked.getByText('You said', { exact: true })).toHaveCount(0);
    // One message, in words: no preview of what cannot be sent.
    await expect(asked.getByText(/If you send this|The query is/)).toHaveCount(0);
  });

  await test.step('a 200 kB request sent around the page is refused by the server with a clear error', async () => {
    const refused = await page.evaluate(async (query) => {
      const response = await fetch('/api/explain', {
        method: 'POST',
        headers: { 'content-type': 'application/json' },
        body: JSON.stringify({ query }),
      });
      return { status: response.status, body: await response.json() };
    }, PASTED);
    expect([400, 413]).toContain(refused.status);
    expect(refused.body.error).toMatch(/characters|too large|at most/i);
  });

  await test.step('the page and the server still work', async () => {
    const asked = await ask(page, 'Why can you not grasp the purple mug?');
    await expect(asked.getByText("I haven't seen it", { exact: true })).toBeVisible();
    await expect(region(page, 'Changes')).toContainText("Nobody has changed the robot's model yet.");
    const health = await fetch(`${server.url}/healthz`);
    expect(health.status).toBe(200);
  });
});
