// The end-to-end suite: the release `reconcile serve` and the built web app, driven in Debian's
// Chromium (never a downloaded browser). `cargo xtask test-e2e` builds both and runs this; one
// flow alone: `cargo xtask test-e2e 03` (a file name filter, passed to `playwright test`).

import { defineConfig } from '@playwright/test';
import path from 'node:path';
import { OUT } from './support/server.mjs';

export default defineConfig({
  testDir: 'tests',
  outputDir: path.join(OUT, 'results'),
  // Each flow has its own server and browser context; two run at once on two cores.
  workers: Number(process.env.E2E_WORKERS ?? 2),
  fullyParallel: true,
  forbidOnly: true,
  retries: 0,
  // A cold wasm start, a SwiftShader frame and a server start on a busy 2-core machine.
  timeout: 120_000,
  expect: { timeout: 20_000 },
  reporter: [['list'], ['json', { outputFile: path.join(OUT, 'report.json') }]],
  use: {
    browserName: 'chromium',
    launchOptions: {
      executablePath: process.env.CHROMIUM ?? '/usr/bin/chromium',
      args: ['--no-sandbox', '--disable-gpu', '--enable-unsafe-swiftshader', '--disable-background-networking', '--disable-component-update', '--no-first-run'],
    },
    headless: true,
    trace: 'retain-on-failure',
    actionTimeout: 20_000,
  },
});
