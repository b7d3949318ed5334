// Driving the mesh export panel from a test: its settings, its download, and its report.

import { readFileSync } from 'node:fs';
import type { Page } from '@playwright/test';
import { expect } from './fixture';

export interface Exported {
  name: string;
  bytes: Buffer;
  triangles: number;
  seconds: number;
  watertight: boolean;
  components: number;
}

export async function openMeshPanel(page: Page): Promise<void> {
  await page.locator('summary', { hasText: 'Export and import' }).click();
  await expect(page.locator('#mesh-export')).toBeVisible();
}

/** Exports with the panel's settings as they are, and returns the downloaded file and the report. */
export async function exportMesh(
  page: Page,
  format: 'stl' | 'obj' | 'glb',
  cells: number,
  timeout = 60_000,
): Promise<Exported> {
  await page.locator('#mesh-format').selectOption(format);
  await page.locator('#mesh-cells').fill(String(cells));
  const download = page.waitForEvent('download', { timeout });
  await page.locator('#mesh-export').click();
  const status = page.locator('#mesh-status');
  const failed = status
    .filter({ hasText: 'No mesh was made' })
    .waitFor({ timeout })
    .then(async () => {
      throw new Error((await status.textContent()) ?? '');
    });
  const file = await Promise.race([download, failed]);
  await expect(status).toHaveAttribute('data-triangles', /\d+/);
  const data = await status.evaluate((element) => ({ ...(element as HTMLElement).dataset }));
  return {
    name: file.suggestedFilename(),
    bytes: readFileSync((await file.path())!),
    triangles: Number(data.triangles),
    seconds: Number(data.seconds),
    watertight: data.watertight === 'true',
    components: Number(data.components),
  };
}
