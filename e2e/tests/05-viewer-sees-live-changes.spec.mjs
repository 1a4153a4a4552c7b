// Flow 5: a remote researcher with a viewer token asks and sees, live, the change an operator
// makes in another browser; the viewer's page has no control that changes the model, and a
// request forged from it is refused with 403.

import { TOKENS, ask, expect, rebut, region, test } from '../support/app.mjs';

test.use({ serverOptions: { tokens: TOKENS } });

test('a viewer asks, sees an operator\'s change live, has no control that changes the model, and a forged change gets 403', async ({ app, server }) => {
  const viewer = await app.open('viewer', { token: TOKENS.viewer });
  const operator = await app.open('operator', { token: TOKENS.operator });

  await test.step('the viewer is signed in as a viewer and can ask', async () => {
    await expect(viewer.getByRole('banner')).toContainText('Viewer: you can ask, not change');
    const asked = await ask(viewer, "Why won't you put the green mug in the microwave?");
    await expect(asked.getByText('something is in the way', { exact: true })).toBeVisible();
  });

  await test.step('the viewer has no control that changes the model', async () => {
    await expect(viewer.getByRole('textbox', { name: /not right because/ })).toHaveCount(0);
    await expect(viewer.getByRole('button', { name: 'Tell the robot' })).toHaveCount(0);
    await expect(viewer.getByRole('button', { name: /^Undo/ })).toHaveCount(0);
    await expect(viewer.getByRole('button', { name: 'Drive there' })).toHaveCount(0);
    await expect(viewer.getByRole('button', { name: 'Yes, tell the robot' })).toHaveCount(0);
  });

  await test.step('the operator, in another browser, corrects the model', async () => {
    await expect(operator.getByRole('banner')).toContainText('Operator');
    const asked = await ask(operator, "Why won't you put the green mug in the microwave?");
    await rebut(operator, asked, 'But the microwave is open!');
    await expect(asked.getByText("I've updated my model", { exact: true })).toBeVisible();
  });

  await test.step('the viewer sees the change live, without reloading', async () => {
    const history = region(viewer, 'Changes');
    await expect(history.getByText('Corrected, change 1')).toBeVisible();
    await expect(history).toContainText('The microwave is open');
    await expect(region(viewer, 'World model').getByRole('listitem').filter({ hasText: /^The microwave/ })).toContainText('open');
    const available = region(viewer, 'Action graph').getByRole('list', { name: /^I can do now/ });
    await expect(available.getByRole('listitem').filter({ hasText: 'Put the green mug in the microwave' })).toHaveCount(1);
    await expect(history.getByRole('button', { name: /^Undo/ })).toHaveCount(0);
  });

  await test.step('a change forged from the viewer\'s page is refused with 403, and the model is unchanged', async () => {
    const forged = await viewer.evaluate(async (token) => {
      const post = (path, body) =>
        fetch(path, {
          method: 'POST',
          headers: { 'content-type': 'application/json', authorization: `Bearer ${token}` },
          body: JSON.stringify(body),
        }).then(async (r) => ({ status: r.status, body: await r.text() }));
      return {
        recover: await post('/api/recover', { query: "Why can't you grasp the apple?", rebuttal: 'the apple is in the drawer' }),
        undo: await post('/api/undo', {}),
      };
    }, TOKENS.viewer);
    expect(forged.recover.status).toBe(403);
    expect(forged.undo.status).toBe(403);
    const history = await (await fetch(`${server.url}/api/history`, { headers: { authorization: `Bearer ${TOKENS.operator}` } })).json();
    expect(history.changes).toHaveLength(1);
  });
});
