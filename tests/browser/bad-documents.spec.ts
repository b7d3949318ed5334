// Bad scene documents through a link: the message names the field, and a valid scene stays on screen.
import { expect, payloadOf, readPixels, test, waitForStatus } from './fixture';

const sphere = { type: 'sphere', radius: 1 };
const doc = (root: unknown, extra: Record<string, unknown> = {}) => ({ version: 1, root, ...extra });
let deep: unknown = sphere;
for (let i = 0; i < 40; i++) deep = { type: 'translate', children: [deep] };

const cases: [string, unknown, string][] = [
  [
    'a string where a number belongs',
    doc({ type: 'union', children: [sphere, { type: 'sphere', radius: 'big' }] }),
    'root.children[1].radius: expected a number in 0…1000, got "big"',
  ],
  [
    'a number out of range',
    doc(sphere, { march: { zfar: 1e9 } }),
    'march.zfar: expected a number in 0.01…100000, got 1000000000',
  ],
  [
    'a vector of the wrong size',
    doc({ type: 'box', halfSize: [1, 1] }),
    'root.halfSize: expected 3 numbers [x, y, z], got [1,1]',
  ],
  ['an unknown type', doc({ type: 'blob' }), 'root.type: unknown node type "blob"'],
  [
    'an unknown axis',
    doc({ type: 'mirror', axis: 'q', children: [sphere] }),
    'root.axis: expected one of "x", "y", "z", got "q"',
  ],
  ['an unknown field', doc(sphere, { colour: [1, 0, 0] }), 'colour: unknown field'],
  [
    'too many nodes',
    doc({ type: 'union', children: Array.from({ length: 300 }, () => sphere) }),
    'root.children[255]: too many nodes: a scene has at most 256',
  ],
  ['too deep', doc(deep), 'nested too deep: a scene is at most 32 levels deep'],
  ['a title that is not text', doc(sphere, { title: 42 }), 'title: expected text of at most 120 characters, got 42'],
];

test('links with bad documents are refused with the field’s path, and a valid scene is shown', async ({ page }) => {
  test.setTimeout(120_000);
  await page.goto('./?view=64x64');
  await waitForStatus(page);
  for (const [kind, document, message] of cases) {
    await page.evaluate(
      (hash) => {
        window.location.hash = hash;
      },
      `scene=${payloadOf(document)}`,
    );
    await expect(page.getByRole('alert'), kind).toContainText(message);
    await waitForStatus(page);
    // The default scene is on screen instead: its title, and a picture that is not blank.
    await expect(page.locator('#scene-title')).toHaveText('Hello, ray marching');
    const pixels = await readPixels(page);
    const colours = new Set<string>();
    for (let i = 0; i < pixels.data.length; i += 4)
      colours.add(`${pixels.data[i]},${pixels.data[i + 1]},${pixels.data[i + 2]}`);
    expect(colours.size, kind).toBeGreaterThan(20);
    // Clear the alert for the next case: a good link does.
    await page.evaluate(
      (hash) => {
        window.location.hash = hash;
      },
      `scene=${payloadOf({ version: 1, title: 'good', root: { type: 'sphere' } })}`,
    );
    await expect(page.getByRole('alert')).toBeHidden();
  }
});

test('after a bad link the user’s own autosaved scene is shown, and kept', async ({ page }) => {
  await page.goto('./?view=64x64');
  await waitForStatus(page);
  const field = page.getByRole('textbox', { name: 'MARCHING_ITERATIONS value' });
  await field.fill('77');
  await field.press('Enter');
  await waitForStatus(page);
  const saved = await page.evaluate(() => localStorage.getItem('marchlab.autosave'));
  expect(JSON.parse(saved!).march.iterations).toBe(77);

  await page.goto(`./?view=64x64#scene=${payloadOf(doc({ type: 'sphere', radius: -1 }))}`);
  await waitForStatus(page);
  await expect(page.getByRole('alert')).toContainText('root.radius: expected a number in 0…1000, got -1');
  await expect(page.getByRole('textbox', { name: 'MARCHING_ITERATIONS value' })).toHaveValue('77');
  expect(await page.evaluate(() => localStorage.getItem('marchlab.autosave'))).toBe(saved);
});
