/**
 * `npx tsx tests/tools/screenshot.ts <url-hash> [out.png] [width] [height]`: a PNG of
 * a page of the built app (served by `vite preview` on port 4173), to look at
 * what we build (UI_LANG=ru for the Russian interface). Example: npx tsx tests/tools/screenshot.ts '#/zorder?part=curves' shot.png
 */
import { launchChromium } from './browser';

const [hash = '#/', out = 'screenshot.png', width = '1400', height = '1000'] = process.argv.slice(2);
const base = process.env.BASE_URL ?? 'http://127.0.0.1:4173/';
const browser = await launchChromium();
const page = await browser.newPage({ viewport: { width: Number(width), height: Number(height) } });
const problems: string[] = [];
page.on('console', (m) => { if (m.type() === 'error' || m.type() === 'warning') problems.push(`${m.type()}: ${m.text()}`); });
page.on('pageerror', (e) => problems.push(`pageerror: ${e.message}`));
if (process.env.UI_LANG === 'ru') await page.addInitScript(() => localStorage.setItem('spl.lang', 'ru'));
await page.goto(base + hash);
await page.waitForTimeout(Number(process.env.WAIT ?? 800));
for (const key of (process.env.KEYS ?? '').split(',').filter(Boolean)) {
  await page.keyboard.press(key);
  await page.waitForTimeout(60);
}
await page.waitForTimeout(300);
await page.screenshot({ path: out, fullPage: process.env.FULL === '1' });
console.log(problems.length ? problems.join('\n') : 'no console errors');
await browser.close();
