/**
 * The page is closed to injected code: it runs under a Content-Security-Policy
 * with no inline or eval'd script (sent as a header and as a meta tag), no page
 * violates it, and every string a user brings in through a link (a page name,
 * a parameter, a lesson or slide name) reaches the page as text, never as HTML.
 */
import { afterAll, describe, expect, it } from 'vitest';
import { closeBrowser, getBrowser, url } from './helpers';
import { STRUCTURES } from '../../src/app/pages/structures';

afterAll(closeBrowser);

const PAGES = ['#/', '#/lessons', '#/lessons/en/03-kdtree/4', ...STRUCTURES.filter((s) => s.load).map((s) => `#/${s.id}`)];

/** Opens a page with a recorder of CSP violations and of anything an injected script would set. */
async function openWatched(hash: string) {
  const browser = await getBrowser();
  const page = await browser.newPage({ viewport: { width: 1280, height: 800 } });
  await page.addInitScript(() => {
    const w = window as unknown as { __violations: string[] };
    w.__violations = [];
    document.addEventListener('securitypolicyviolation', (e) => w.__violations.push(`${e.violatedDirective}: ${e.blockedURI}`));
  });
  const errors: string[] = [];
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  page.on('pageerror', (e) => errors.push(e.message));
  const response = await page.goto(url(hash));
  await page.waitForSelector('#app > *');
  return { page, errors, response };
}

describe('Content-Security-Policy', () => {
  it('is sent as a header and as a meta tag, with no inline or eval\'d script', async () => {
    const { page, response } = await openWatched('#/');
    const header = (await response!.allHeaders())['content-security-policy'];
    const meta = await page.locator('meta[http-equiv="Content-Security-Policy"]').getAttribute('content');
    for (const policy of [header, meta]) {
      expect(policy).toMatch(/script-src 'self'(;|$)/);
      expect(policy).toMatch(/worker-src 'self'/);
      expect(policy).not.toMatch(/unsafe-eval/);
      expect(policy).not.toMatch(/script-src[^;]*unsafe-inline/);
    }
    await page.close();
  });

  for (const hash of PAGES) {
    it(`${hash} runs with no violation reported`, async () => {
      const { page, errors } = await openWatched(hash);
      await page.waitForTimeout(400);
      expect(await page.evaluate(() => (window as unknown as { __violations: string[] }).__violations)).toEqual([]);
      expect(errors.filter((e) => /Content Security Policy|Refused to/i.test(e))).toEqual([]);
      await page.close();
    });
  }
});

describe('strings from a link reach the page as text', () => {
  const payloads = ['<img src=x onerror="window.__pwned=1">', '<script>window.__pwned=1</script>'];
  const places = (p: string) => [
    `#/${encodeURIComponent(p)}`,
    `#/zorder?part=${encodeURIComponent(p)}`,
    `#/kdtree?strategy=${encodeURIComponent(p)}&count=${encodeURIComponent(p)}`,
    `#/lessons/en/${encodeURIComponent(p)}`,
    `#/lessons/en/03-kdtree/${encodeURIComponent(p)}`,
  ];
  for (const payload of payloads) {
    for (const hash of places(payload)) {
      it(`${hash.slice(0, 60)}…: no element made, no script run, the text shown as written`, async () => {
        const { page } = await openWatched(hash);
        await page.waitForTimeout(300);
        expect(await page.evaluate(() => (window as unknown as { __pwned?: number }).__pwned)).toBeUndefined();
        expect(await page.locator('img[src="x"]').count()).toBe(0);
        expect(await page.locator('#app script, #notices script').count()).toBe(0);
        const notices = await page.locator('[data-testid="notice"]').allInnerTexts();
        const text = notices.join('\n') + (await page.locator('main').innerText());
        // Wherever the page mentions the bad value, it mentions it literally.
        if (text.includes('onerror') || text.includes('<script')) expect(text).toContain(payload.slice(0, 12));
        await page.close();
      });
    }
  }
});
