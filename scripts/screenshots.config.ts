// `npm run screenshots`: the README's pictures, made by the app itself in headless Chromium.

import { defineConfig } from '@playwright/test';
import base from '../playwright.config';

export default defineConfig({
  ...base,
  // One script, not the test suite's projects.
  projects: undefined,
  testDir: '.',
  testMatch: 'screenshots.spec.ts',
  workers: 1,
  timeout: 300_000,
  // Full frames of the heavy presets at 320×200 on a busy CPU renderer.
  expect: { timeout: 90_000 },
  // The web server builds and serves the project from its root, not from scripts/.
  webServer: { ...(base.webServer as object), cwd: '..' } as typeof base.webServer,
});
