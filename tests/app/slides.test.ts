import { describe, expect, it } from 'vitest';
import { readdirSync, readFileSync } from 'node:fs';
import { parseLesson, splitSlides, splitDeckWords, widgetParams } from '../../src/app/lessons/slides';
import { segmentScene } from '../../src/core/bsp';

describe('slide parsing', () => {
  it('splits on --- outside code fences and separates the notes', () => {
    const text = '# T\n\nintro\n\n---\n\n## S\n\n```c\na\n---\nb\n```\n\nNote: ask "why?"\nmore note\n';
    expect(splitSlides(text)).toHaveLength(2);
    const lesson = parseLesson('en', 'x', text);
    expect(lesson.title).toBe('T');
    expect(lesson.slides[1].body).toContain('---');
    expect(lesson.slides[1].notes).toBe('ask "why?"\nmore note');
    expect(lesson.slides[1].body).not.toContain('Note:');
  });

  it('reads widget blocks and their parameters', () => {
    const lesson = parseLesson('en', 'x', '## W\n\n```widget\nzorder-riddle a=2 b=3\n```\n');
    expect(lesson.slides[0].widgets).toEqual([{ name: 'zorder-riddle', params: 'a=2 b=3' }]);
    expect(Object.fromEntries(widgetParams('a=2 b=3'))).toEqual({ a: '2', b: '3' });
  });

  it('takes the deck\'s words (spoiler, side) off a widget\'s parameters', () => {
    expect(splitDeckWords('a=2 b=3 spoiler')).toEqual({ params: 'a=2 b=3', spoiler: true, side: false });
    expect(splitDeckWords('a=2  b=3')).toEqual({ params: 'a=2 b=3', spoiler: false, side: false });
    expect(splitDeckWords('side resolution=8 exercise=1')).toEqual({ params: 'resolution=8 exercise=1', spoiler: false, side: true });
  });
});

describe('the lesson files', () => {
  const ids = readdirSync('lessons/en').filter((f) => f.endsWith('.md'));
  it('exist in both languages with the same slides and widgets in the same order', () => {
    expect(readdirSync('lessons/ru').filter((f) => f.endsWith('.md')).sort()).toEqual([...ids].sort());
    for (const file of ids) {
      const en = parseLesson('en', file, readFileSync(`lessons/en/${file}`, 'utf8'));
      const ru = parseLesson('ru', file, readFileSync(`lessons/ru/${file}`, 'utf8'));
      expect(ru.slides.length, file).toBe(en.slides.length);
      expect(ru.slides.map((s) => s.widgets), file).toEqual(en.slides.map((s) => s.widgets));
    }
  });
});

/** Whether segments pq and rs cross or touch (orientation signs, exact for these doubles' purposes). */
function meet(p: number[], q: number[], r: number[], s: number[]): boolean {
  const side = (a: number[], b: number[], c: number[]) => Math.sign((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]));
  return side(p, q, r) * side(p, q, s) <= 0 && side(r, s, p) * side(r, s, q) <= 0;
}

describe('what the slides claim', () => {
  it('the O(n log n) BSP slide shows disjoint segments, as the bound needs', () => {
    for (const lang of ['en', 'ru']) {
      const lesson = parseLesson(lang, '02-bsp', readFileSync(`lessons/${lang}/02-bsp.md`, 'utf8'));
      const slide = lesson.slides.find((s) => s.body.includes('O(n \\log n)'))!;
      const scenes = slide.widgets.map((w) => Object.fromEntries(widgetParams(w.params)));
      expect(scenes.length, lang).toBe(2);
      for (const p of scenes) {
        expect(p.scene, lang).toBe('random');
        const polygons = segmentScene(Number(p.count), Number(p.seed)).polygons;
        for (let i = 0; i < polygons.length; i++) for (let j = i + 1; j < polygons.length; j++) {
          expect(meet(polygons[i][0], polygons[i][1], polygons[j][0], polygons[j][1]), `${lang}: segments ${i} and ${j}`).toBe(false);
        }
      }
    }
  });

  it('every exercise answered on a picture stands beside it (side), so the picture keeps the slide\'s height', () => {
    for (const lang of ['en', 'ru']) {
      for (const file of readdirSync(`lessons/${lang}`).filter((f) => f.endsWith('.md'))) {
        for (const slide of parseLesson(lang, file, readFileSync(`lessons/${lang}/${file}`, 'utf8')).slides) {
          // The riddle's "picture" is its rows of bits, in large type; the memory widget's is the tree and the strip
          // of cache lines, which need the slide's whole width: neither stands beside its exercise.
          for (const w of slide.widgets.filter((w) => /\bexercise=1\b/.test(w.params) && w.name !== 'zorder-riddle' && w.name !== 'layout-memory')) {
            expect(splitDeckWords(w.params).side, `${lang}/${file}: ${slide.title}`).toBe(true);
          }
        }
      }
    }
  });

  it('the riddle is a spoiler in both languages, and no notes say "t_split < 0 → near only" any more', () => {
    for (const lang of ['en', 'ru']) {
      const zorder = parseLesson(lang, '08-zorder', readFileSync(`lessons/${lang}/08-zorder.md`, 'utf8'));
      expect(splitDeckWords(zorder.slides[1].widgets[0].params).spoiler, lang).toBe(true);
      const kd = readFileSync(`lessons/${lang}/03-kdtree.md`, 'utf8');
      expect(kd, lang).not.toMatch(/t_\{split\} < 0\$\)/);
    }
  });
});
