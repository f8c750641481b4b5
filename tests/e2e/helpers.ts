/** Opening pages of the built app in Debian's Chromium, collecting console errors. */
import { inject } from 'vitest';
import type { Browser, Page } from 'playwright-core';
import { launchChromium } from '../tools/browser';

export interface OpenPage {
  page: Page;
  errors: string[];
}

let browser: Browser | null = null;

export async function getBrowser(): Promise<Browser> {
  browser ??= await launchChromium();
  return browser;
}

export async function closeBrowser(): Promise<void> {
  await browser?.close();
  browser = null;
}

export function url(hash: string): string {
  return inject('baseUrl') + hash;
}

export async function open(hash: string, viewport = { width: 1280, height: 900 }): Promise<OpenPage> {
  const b = await getBrowser();
  const page = await b.newPage({ viewport });
  const errors: string[] = [];
  page.on('console', (message) => {
    // Chromium's GPU stall notes under SwiftShader are performance hints, not errors of the app.
    if (message.type() === 'error' || (message.type() === 'warning' && !/GPU stall|GL Driver Message/.test(message.text()))) {
      errors.push(`${message.type()}: ${message.text()}`);
    }
  });
  page.on('pageerror', (error) => errors.push(`pageerror: ${error.message}`));
  await page.goto(url(hash));
  // A page loads its chunk first: wait for the page itself, not the "Loading…" line (src/app/main.ts).
  await page.waitForSelector('#app > :not(.page-loading)');
  return { page, errors };
}

/**
 * Waits until every widget on the page (under `scope`, a selector) shows what it was last asked to:
 * its root's data-ready is true once it has recorded and every picture in it has drawn
 * (src/views/base/ready.ts). Call it after a load, a key, a drag or a changed field instead
 * of sleeping; a page without widgets is ready at once.
 */
export async function ready(page: Page, scope = ''): Promise<void> {
  await page.waitForFunction((within) => !document.querySelector('#app > .page-loading')
    && [...document.querySelectorAll(`${within} .widget[data-widget]`)].every((root) => root.getAttribute('data-ready') === 'true'), scope);
}

/** Counts pixels of a canvas that differ from its most common colour: 0 means blank. */
export async function litPixels(page: Page, selector: string): Promise<number> {
  return page.evaluate((sel) => {
    const source = document.querySelector(sel) as HTMLCanvasElement | null;
    if (!source) return -1;
    const copy = document.createElement('canvas');
    copy.width = source.width;
    copy.height = source.height;
    const g = copy.getContext('2d')!;
    g.drawImage(source, 0, 0);
    const data = g.getImageData(0, 0, copy.width, copy.height).data;
    const counts = new Map<number, number>();
    for (let i = 0; i < data.length; i += 4) {
      const key = (data[i] << 16) | (data[i + 1] << 8) | data[i + 2];
      counts.set(key, (counts.get(key) ?? 0) + 1);
    }
    const background = Math.max(...counts.values());
    return data.length / 4 - background;
  }, selector);
}

export async function canvasSignature(page: Page, selector: string): Promise<string> {
  return page.evaluate((sel) => (document.querySelector(sel) as HTMLCanvasElement).toDataURL(), selector);
}

/**
 * Where the ray's origin handle is drawn on a 2D canvas, in CSS pixels from its
 * top left, or null: the handle is a filled red disc (#ff6b6b), found as the first
 * 7 x 7 block of that red (the ray line itself is only 2 px wide).
 */
export async function rayOriginHandle(page: Page, selector = 'canvas.view2d'): Promise<[number, number] | null> {
  return page.evaluate((sel) => {
    const c = document.querySelector(sel) as HTMLCanvasElement;
    const d = c.getContext('2d')!.getImageData(0, 0, c.width, c.height).data;
    const red = (x: number, y: number) => { const i = 4 * (y * c.width + x); return d[i] === 255 && d[i + 1] === 107 && d[i + 2] === 107; };
    const r = Math.round(3 * devicePixelRatio);
    for (let y = r; y < c.height - r; y++) for (let x = r; x < c.width - r; x++) {
      let all = true;
      for (let dy = -r; dy <= r && all; dy++) for (let dx = -r; dx <= r && all; dx++) all = red(x + dx, y + dy);
      if (all) return [x / devicePixelRatio, y / devicePixelRatio] as [number, number];
    }
    return null;
  }, selector);
}
