/**
 * Which JavaScript chunks a page of the built app requests, and whether one of them is
 * three.js: each hash opens in a fresh Chromium context (nothing cached), the script waits
 * for every widget's ready flag, and prints each chunk with its size in bytes as served.
 * A chunk "holds three.js" when its text has three's `__THREE__` mark (so a worker bundle
 * that includes three counts too).
 *
 *   npx vite build --outDir /tmp/shot-x && npx vite preview --outDir /tmp/shot-x --port 4185 &
 *   BASE_URL=http://127.0.0.1:4185/ npx tsx tests/tools/page-chunks.ts             every part of every page in 2D, every slide (EN)
 *   BASE_URL=http://127.0.0.1:4185/ npx tsx tests/tools/page-chunks.ts '#/kdtree' '#/kdtree?view=3d'
 *   ... page-chunks.ts --list '#/kdtree'                                              also list the chunks by name
 */
import { readdirSync, readFileSync } from 'node:fs';
import { splitSlides } from '../../src/app/lessons/slides';
import { launchChromium } from './browser';

const base = process.env.BASE_URL ?? 'http://127.0.0.1:4173/';
const args = process.argv.slice(2);
const list = args.includes('--list');
const asked = args.filter((a) => a !== '--list');

/** Every part of every structure page (2D, the default view), read from src/app/pages, and every slide of the English deck. */
function everyPage(): string[] {
  const hashes: string[] = [];
  for (const file of readdirSync('src/app/pages')) {
    const text = readFileSync(`src/app/pages/${file}`, 'utf8');
    const id = /structurePage\(\{\s*id: '([\w-]+)'/.exec(text)?.[1];
    if (!id) continue;
    for (const [, part] of text.matchAll(/\{ id: '([\w-]+)', widget: '/g)) hashes.push(`#/${id}?part=${part}`);
  }
  for (const file of readdirSync('lessons/en').filter((f) => f.endsWith('.md')).sort()) {
    const count = splitSlides(readFileSync(`lessons/en/${file}`, 'utf8')).length;
    for (let n = 1; n <= count; n++) hashes.push(`#/lessons/en/${file.replace(/\.md$/, '')}/${n}`);
  }
  return hashes;
}

async function main(): Promise<void> {
  const browser = await launchChromium();
  let withThree = 0;
  for (const hash of asked.length ? asked : everyPage()) {
    const context = await browser.newContext({ viewport: { width: 1280, height: 720 } });
    const page = await context.newPage();
    const chunks = new Map<string, { bytes: number; three: boolean }>();
    const reading: Promise<void>[] = [];
    page.on('response', (response) => {
      const url = response.url();
      if (!url.endsWith('.js')) return;
      reading.push(response.body().then((body) => {
        chunks.set(url.replace(/^.*\/assets\//, ''), { bytes: body.length, three: body.includes('__THREE__') });
      }, () => undefined));
    });
    await page.goto(base + hash);
    await page.waitForFunction(() => !document.querySelector('#app > .page-loading')
      && [...document.querySelectorAll('.widget[data-widget]')].every((root) => root.getAttribute('data-ready') === 'true'), undefined, { timeout: 60_000 });
    await Promise.all(reading);
    const all = [...chunks.entries()];
    const three = all.filter(([, c]) => c.three).map(([name]) => name);
    const bytes = all.reduce((sum, [, c]) => sum + c.bytes, 0);
    if (three.length) withThree++;
    console.log(`${hash.padEnd(44)} ${String(all.length).padStart(3)} chunks ${String(bytes).padStart(9)} bytes  three.js: ${three.length ? three.join(', ') : 'no'}`);
    if (list) for (const [name, c] of all.sort((a, b) => b[1].bytes - a[1].bytes)) console.log(`    ${String(c.bytes).padStart(9)}  ${name}${c.three ? '  (three.js)' : ''}`);
    await context.close();
  }
  console.log(`${withThree} of the pages loaded three.js`);
  await browser.close();
}

void main();
