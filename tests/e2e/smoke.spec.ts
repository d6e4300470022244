import { test } from '@playwright/test';
test('shot', async ({ page }) => {
  page.on('console', (m) => console.log('console:', m.type(), m.text()));
  page.on('pageerror', (e) => console.log('pageerror:', e.message));
  await page.goto('./');
  await page.waitForFunction(() => window.normalMapLab?.firstFrameAt != null);
  await page.screenshot({ path: '/tmp/shot.png' });
  console.log(await page.locator('#status').innerText());
});
