// Issue 11: the interface in the paper's language. A switch changes every word at once and
// keeps the scene and its undo history; the choice is remembered, `?lang=` forces it, and the
// pseudo-locale finds no visible text that bypasses the catalogue.
import type { Page } from '@playwright/test';
import { expect, LIGHT_SPHERE, payloadOf, test, waitForStatus } from './fixture';

const scene = {
  ...LIGHT_SPHERE,
  title: 'A sphere to translate',
  root: { type: 'union', children: [{ ...LIGHT_SPHERE.root, label: 'ball' }] },
};
const url = (query = '') => `./?view=96x96${query}#scene=${payloadOf(scene)}`;

const sceneDocument = (page: Page) =>
  page.evaluate(() => (window as unknown as { marchlab: { document(): unknown } }).marchlab.document());

test('switching to Russian translates the page at once and keeps the scene and its undo history', async ({ page }) => {
  await page.goto(url('&lang=en'));
  await waitForStatus(page);
  await page.getByRole('combobox', { name: 'Gallery' }).selectOption({ label: 'Lesson 3 — ZFAR too short' });
  await waitForStatus(page);
  await page.getByRole('button', { name: 'Classroom' }).click();
  await expect(page.locator('#lesson-text')).toContainText('ZFAR too short: rays give up at ZFAR');
  await page.getByLabel('MARCHING_ITERATIONS value').fill('50');
  await page.getByLabel('MARCHING_ITERATIONS value').press('Enter');
  await waitForStatus(page);
  const edited = await sceneDocument(page);

  await page.getByRole('combobox', { name: 'Language' }).selectOption('ru');
  await expect(page.locator('html')).toHaveAttribute('lang', 'ru');
  await expect(page.locator('#classroom-toggle')).toHaveText('Класс');
  await expect(page.getByRole('heading', { name: 'Инспектор луча' })).toBeVisible();
  await expect(page.locator('#lesson-text')).toContainText('Слишком короткий ZFAR: на дальности прорисовки ZFAR');
  await expect(page.locator('#scene-title')).toHaveText('Урок 3 — слишком короткий ZFAR');
  await expect(page.getByRole('button', { name: 'Отменить' })).toBeEnabled();
  expect(await sceneDocument(page)).toEqual(edited);

  // The history is the one made in English: Undo takes the edit back.
  await page.getByRole('button', { name: 'Отменить' }).click();
  await waitForStatus(page);
  expect((await sceneDocument(page)) as { march: { iterations: number } }).toMatchObject({
    march: { iterations: 200 },
  });

  // A parser error in Russian, the path of the bad field as it is.
  await page.getByText('Экспорт и импорт').click();
  await page.getByLabel('Вставьте документ сцены').fill('{"version": 1, "root": {"type": "sphere", "radius": "big"}}');
  await page.getByRole('button', { name: 'Открыть вставленный JSON' }).click();
  await expect(page.getByRole('alert')).toContainText(
    'Сцену нельзя открыть: root.radius: ожидалось число в 0…1000, получено "big"',
  );
  // And back: the alert follows the language too.
  await page.getByRole('combobox', { name: 'Язык' }).selectOption('en');
  await expect(page.getByRole('alert')).toContainText('root.radius: expected a number in 0…1000, got "big"');
});

test('?lang=ru opens in Russian, a reload keeps it, and the page remembers the choice without the query', async ({
  page,
}) => {
  await page.goto(url('&lang=ru'));
  await waitForStatus(page);
  await expect(page.locator('#new-scene')).toHaveText('Новая сцена');
  await expect(page.getByRole('combobox', { name: 'Язык' })).toHaveValue('ru');
  await page.reload();
  await waitForStatus(page);
  await expect(page.locator('#new-scene')).toHaveText('Новая сцена');
  await page.goto(url());
  await waitForStatus(page);
  await expect(page.locator('#new-scene')).toHaveText('Новая сцена');
});

test('the browser’s language picks the first language', async ({ browser }) => {
  const context = await browser.newContext({ locale: 'ru-RU' });
  const page = await context.newPage();
  await page.goto(url());
  await waitForStatus(page);
  await expect(page.locator('#new-scene')).toHaveText('Новая сцена');
  await context.close();
});

/**
 * Visible text (and the attributes a user reads or hears) that the pseudo-locale did not
 * mark: everything between ⟦ and ⟧ is removed, and whatever still holds a letter came from
 * outside the catalogue. Elements marked translate="no" (code, paths, the user's own labels,
 * the paper's symbols, the names of the languages) are not text to translate.
 */
function unmarkedText(): string[] {
  const unmarked = (text: string): string => {
    let depth = 0;
    let rest = '';
    for (const c of text) {
      if (c === '⟦') depth++;
      else if (c === '⟧') depth = Math.max(0, depth - 1);
      else if (depth === 0) rest += c;
    }
    // Numbers are the same in both languages, an exponent's e included (6.51e-4).
    const words = rest.replace(/\d(?:\.\d+)?e[+-]?\d+/gi, '');
    return /\p{L}/u.test(words) ? rest.trim() : '';
  };
  const exempt = (element: Element) => element.closest('[translate="no"], noscript, script, style') !== null;
  const found: string[] = [];
  const walker = document.createTreeWalker(document.body, NodeFilter.SHOW_TEXT);
  for (let node = walker.nextNode(); node; node = walker.nextNode()) {
    const parent = node.parentElement!;
    const shown = parent instanceof HTMLOptionElement || parent.checkVisibility({ visibilityProperty: true });
    if (!shown || exempt(parent)) continue;
    const text = unmarked(node.textContent ?? '');
    if (text) found.push(`${parent.tagName.toLowerCase()}: ${text}`);
  }
  for (const element of document.querySelectorAll('*')) {
    if (exempt(element)) continue;
    for (const name of ['aria-label', 'title', 'placeholder', 'alt', 'label']) {
      const text = unmarked(element.getAttribute(name) ?? '');
      if (text) found.push(`${element.tagName.toLowerCase()}[${name}]: ${text}`);
    }
  }
  const title = unmarked(document.title);
  if (title) found.push(`title: ${title}`);
  return found;
}

test('the pseudo-locale leaves no visible text unmarked, with every panel and the classroom open', async ({ page }) => {
  await page.goto(url('&lang=pseudo'));
  await waitForStatus(page);
  for (const fold of await page.locator('details').all())
    await fold.evaluate((d: HTMLDetailsElement) => {
      d.open = true;
    });
  await page.locator('#classroom-toggle').click();
  await waitForStatus(page);
  const box = (await page.locator('#view').boundingBox())!;
  await page.mouse.click(box.x + box.width / 2, box.y + box.height / 2);
  await waitForStatus(page);
  await page.locator('#mode').selectOption('steps');
  await waitForStatus(page);
  await page.locator('[role="treeitem"][data-path="root.children[0]"]').click();
  await page.locator('.toolbar button').first().click();
  await expect(page.locator('.picker')).toBeVisible();
  expect(await page.evaluate(unmarkedText)).toEqual([]);
});

test('the export panels say their problems and name their fields again in the new language', async ({ page }) => {
  await page.goto(url('&lang=en'));
  await waitForStatus(page);
  await page.locator('summary', { hasText: 'Export and import' }).click();
  await page.locator('#mesh-size').fill('-1');
  await page.locator('#mesh-export').click();
  await expect(page.locator('#mesh-status')).toHaveText(
    'The size must be a number of millimetres above 0 (at most 100 000).',
  );
  await page.locator('#video-width').fill('7');
  await page.locator('#video-export').click();
  await expect(page.locator('#video-status')).toHaveText(/^Width and height must be even numbers from \d+ to \d+\.$/);

  await page.getByRole('combobox', { name: 'Language' }).selectOption('ru');
  await expect(page.locator('#mesh-status')).toHaveText('Размер — число миллиметров больше 0 (не больше 100 000).');
  await expect(page.locator('#video-status')).toHaveText(/^Ширина и высота — чётные числа от \d+ до \d+\.$/);
  await expect(page.locator('#mesh-size')).toHaveAttribute('aria-label', 'Размер самой длинной стороны в миллиметрах');
  await expect(page.locator('#mesh-box-min-x')).toHaveAttribute('aria-label', 'Минимум параллелепипеда по x');
  await expect(page.locator('#mesh-format')).toHaveAttribute('aria-label', 'Формат сетки');
});
