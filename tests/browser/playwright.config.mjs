// Playwright for the viewer's browser tests (tests/browser/README.md): Debian's chromium,
// never Playwright's own browser download. ctest runs it (label "browser").
import { defineConfig } from "@playwright/test";

export default defineConfig({
  testDir: ".",
  testMatch: "*.spec.mjs",
  timeout: 300_000,
  workers: 1,
  reporter: "list",
  outputDir: process.env.RAYSTER_BROWSER_OUT || "test-results",
  use: {
    launchOptions: { executablePath: process.env.RAYSTER_CHROMIUM || "/usr/bin/chromium" },
    viewport: { width: 1920, height: 1100 },
  },
});
