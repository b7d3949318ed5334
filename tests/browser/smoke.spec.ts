import { expect, test, waitForStatus } from './fixture';

test('the default scene renders on first load', async ({ page }) => {
  await page.goto('./');
  await waitForStatus(page);
  await page.screenshot({ path: 'test-results/default.png' });
  await expect(page.getByRole('alert')).toBeHidden();
});
