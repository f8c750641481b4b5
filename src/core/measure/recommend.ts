/**
 * The answer: a recommendation for each question users ask, computed from the
 * measured rows and stated with the numbers behind it. Plain rules, so a
 * student can check them against the table:
 * - static scene (built once, many frames): the shortest frame, primary + shadow rays;
 * - rebuilt every frame (as the BART table): the shortest build + frame
 *   (for a tree built on demand: the part the frame builds);
 * - shadow rays only: the most shadow rays a second;
 * - least memory within 2x of the fastest: the fewest bytes among those whose
 *   frame takes at most twice the shortest frame;
 * - exact answers required: the shortest frame among the configurations with
 *   no wrong answer at all.
 * Any pick with wrong answers says how many.
 */
import type { LabRow, LabScene } from './measure';
import { checkedRays, wrongAnswers } from './measure';

export type QuestionId = 'static' | 'rebuild' | 'shadow' | 'memory' | 'exact';

export interface Recommendation {
  question: QuestionId;
  title: { en: string; ru: string };
  /** The chosen row, or null when no row qualifies. */
  pick: string | null;
  text: { en: string; ru: string };
}

export const QUESTIONS: Record<QuestionId, { en: string; ru: string }> = {
  static: { en: 'One static scene, many frames', ru: 'Статичная сцена, много кадров' },
  rebuild: { en: 'The scene is rebuilt every frame', ru: 'Сцена перестраивается каждый кадр' },
  shadow: { en: 'Shadow rays only', ru: 'Только теневые лучи' },
  memory: { en: 'The least memory within 2x of the fastest', ru: 'Меньше всего памяти, не более чем в 2 раза медленнее лучшего' },
  exact: { en: 'Exact answers required', ru: 'Нужны точные ответы' },
};

/** A number with three significant digits, in the language's style. */
export function fmt(x: number, lang: 'en' | 'ru' = 'en'): string {
  if (!Number.isFinite(x)) return '—';
  const locale = lang === 'ru' ? 'ru-RU' : 'en-US';
  if (Math.abs(x) >= 1000) return Math.round(x).toLocaleString(locale);
  if (x === 0) return '0';
  return Number(x.toPrecision(3)).toLocaleString(locale, { maximumSignificantDigits: 3 });
}

/** What a frame of the measured scene is: the image, its primary rays and the shadow rays from their hits. */
export interface FrameShape {
  width: number;
  height: number;
  primaryRays: number;
  shadowRays: number;
}

export function frameShape(scene: LabScene): FrameShape {
  return { width: scene.width, height: scene.height, primaryRays: scene.primary.count, shadowRays: scene.shadow.count };
}

/** The time of one frame: every primary ray and every shadow ray of the scene at the measured rates (ms). */
export function frameMs(row: LabRow, shape: FrameShape): number {
  if (!row.primary || !row.shadow) return NaN;
  const p = row.primary.mrays.median, s = row.shadow.mrays.median;
  return shape.primaryRays / (p * 1000) + (shape.shadowRays > 0 ? shape.shadowRays / (s * 1000) : 0);
}

/** What a rebuild costs a frame: the build (for a tree built on demand, the part this view builds). */
export function rebuildMs(row: LabRow): number {
  if (!row.build) return NaN;
  return row.lazy ? row.lazy.viewBuildMs : row.build.median;
}

function best<T>(items: T[], key: (x: T) => number, lowest = true): T | null {
  let pick: T | null = null, value = lowest ? Infinity : -Infinity;
  for (const x of items) {
    const v = key(x);
    if (!Number.isFinite(v)) continue;
    if (lowest ? v < value : v > value) { pick = x; value = v; }
  }
  return pick;
}

function wrongNote(row: LabRow): { en: string; ru: string } {
  const wrong = wrongAnswers(row);
  if (!(wrong > 0)) return { en: '', ru: '' };
  const of = checkedRays(row);
  return { en: ` It got ${fmt(wrong)} of ${fmt(of)} answers wrong.`, ru: ` Неверных ответов: ${fmt(wrong, 'ru')} из ${fmt(of, 'ru')}.` };
}

function runnerUp(rows: LabRow[], pick: LabRow, key: (r: LabRow) => number, lowest = true): LabRow | null {
  return best(rows.filter((r) => r !== pick), key, lowest);
}

export function recommend(rows: readonly LabRow[], scene: FrameShape): Recommendation[] {
  const ok = rows.filter((r) => r.error === null && r.primary && r.shadow);
  const frame = (r: LabRow) => frameMs(r, scene);
  const none = (q: QuestionId): Recommendation => ({
    question: q, title: QUESTIONS[q], pick: null,
    text: { en: 'No configuration has been measured yet.', ru: 'Ещё ни одна конфигурация не измерена.' },
  });
  const out: Recommendation[] = [];
  const frameWords = {
    en: `a frame of ${scene.width}×${scene.height} primary and ${fmt(scene.shadowRays)} shadow rays`,
    ru: `кадр из ${scene.width}×${scene.height} первичных и ${fmt(scene.shadowRays, 'ru')} теневых лучей`,
  };

  // 1. Static: the build is paid once; the frame decides.
  const fastest = best(ok, frame);
  if (!fastest) out.push(none('static'));
  else {
    const next = runnerUp(ok, fastest, frame);
    const w = wrongNote(fastest);
    out.push({
      question: 'static', title: QUESTIONS.static, pick: fastest.id,
      text: {
        en: `${fastest.label}: ${frameWords.en} takes ${fmt(frame(fastest))} ms (${fmt(fastest.primary!.mrays.median)} Mrays/s primary, ${fmt(fastest.shadow!.mrays.median)} shadow)`
          + (next ? `; next is ${next.label} at ${fmt(frame(next))} ms.` : '.') + ` Its build, ${fmt(fastest.build!.median)} ms, is paid once.` + w.en,
        ru: `${fastest.label}: ${frameWords.ru} занимает ${fmt(frame(fastest), 'ru')} мс (${fmt(fastest.primary!.mrays.median, 'ru')} Млуч/с первичных, ${fmt(fastest.shadow!.mrays.median, 'ru')} теневых)`
          + (next ? `; следующая — ${next.label}, ${fmt(frame(next), 'ru')} мс.` : '.') + ` Построение, ${fmt(fastest.build!.median, 'ru')} мс, оплачивается один раз.` + w.ru,
      },
    });
  }

  // 2. Rebuilt every frame: build + frame.
  const total = (r: LabRow) => rebuildMs(r) + frame(r);
  const rebuild = best(ok, total);
  if (!rebuild) out.push(none('rebuild'));
  else {
    const next = runnerUp(ok, rebuild, total);
    const w = wrongNote(rebuild);
    const lazyEn = rebuild.lazy ? ` (built on demand: the frame builds ${fmt(rebuild.lazy.viewNodes)} of ${fmt(rebuild.lazy.fullNodes)} nodes)` : '';
    const lazyRu = rebuild.lazy ? ` (строится по требованию: кадр строит ${fmt(rebuild.lazy.viewNodes, 'ru')} из ${fmt(rebuild.lazy.fullNodes, 'ru')} узлов)` : '';
    out.push({
      question: 'rebuild', title: QUESTIONS.rebuild, pick: rebuild.id,
      text: {
        en: `${rebuild.label}: build ${fmt(rebuildMs(rebuild))} ms + frame ${fmt(frame(rebuild))} ms = ${fmt(total(rebuild))} ms${lazyEn}`
          + (next ? `; next is ${next.label} at ${fmt(rebuildMs(next))} + ${fmt(frame(next))} = ${fmt(total(next))} ms.` : '.') + w.en,
        ru: `${rebuild.label}: построение ${fmt(rebuildMs(rebuild), 'ru')} мс + кадр ${fmt(frame(rebuild), 'ru')} мс = ${fmt(total(rebuild), 'ru')} мс${lazyRu}`
          + (next ? `; следующая — ${next.label}: ${fmt(rebuildMs(next), 'ru')} + ${fmt(frame(next), 'ru')} = ${fmt(total(next), 'ru')} мс.` : '.') + w.ru,
      },
    });
  }

  // 3. Shadow rays only.
  const shadowRate = (r: LabRow) => r.shadow!.mrays.median;
  const shadow = best(ok, shadowRate, false);
  if (!shadow) out.push(none('shadow'));
  else {
    const next = runnerUp(ok, shadow, shadowRate, false);
    const w = wrongNote(shadow);
    out.push({
      question: 'shadow', title: QUESTIONS.shadow, pick: shadow.id,
      text: {
        en: `${shadow.label}: ${fmt(shadowRate(shadow))} million shadow rays a second (any hit ends a ray)` + (next ? `; next is ${next.label} at ${fmt(shadowRate(next))}.` : '.')
          + ` Occlusion answers that differ from the reference: ${fmt(shadow.accuracy!.occlusionMismatches)} of ${fmt(shadow.accuracy!.shadowRays)}.` + w.en,
        ru: `${shadow.label}: ${fmt(shadowRate(shadow), 'ru')} млн теневых лучей в секунду (луч кончается на любом попадании)` + (next ? `; следующая — ${next.label}, ${fmt(shadowRate(next), 'ru')}.` : '.')
          + ` Ответов о заслонении, расходящихся с эталоном: ${fmt(shadow.accuracy!.occlusionMismatches, 'ru')} из ${fmt(shadow.accuracy!.shadowRays, 'ru')}.` + w.ru,
      },
    });
  }

  // 4. The least memory whose frame is within 2x of the shortest.
  if (!fastest) out.push(none('memory'));
  else {
    const limit = 2 * frame(fastest);
    const within = ok.filter((r) => frame(r) <= limit && Number.isFinite(r.bytes));
    const small = best(within, (r) => r.bytes)!;
    const w = wrongNote(small);
    out.push({
      question: 'memory', title: QUESTIONS.memory, pick: small.id,
      text: {
        en: `${small.label}: ${fmt(small.bytes / 1024)} KiB (${fmt(small.bytesPerTriangle)} bytes a triangle, ${fmt(small.memoryRatio)}× the scene) with a frame of ${fmt(frame(small))} ms, within 2× of the fastest (${fastest.label}, ${fmt(frame(fastest))} ms, ${fmt(fastest.bytes / 1024)} KiB). ${within.length} of ${ok.length} configurations were within 2×.` + w.en,
        ru: `${small.label}: ${fmt(small.bytes / 1024, 'ru')} КиБ (${fmt(small.bytesPerTriangle, 'ru')} байт на треугольник, ${fmt(small.memoryRatio, 'ru')}× сцены), кадр ${fmt(frame(small), 'ru')} мс — не более чем вдвое дольше самого быстрого (${fastest.label}, ${fmt(frame(fastest), 'ru')} мс, ${fmt(fastest.bytes / 1024, 'ru')} КиБ). В пределах 2× — ${within.length} из ${ok.length} конфигураций.` + w.ru,
      },
    });
  }

  // 5. Exact answers: no wrong answer at all.
  const exact = ok.filter((r) => wrongAnswers(r) === 0);
  const exactPick = best(exact, frame);
  if (ok.length === 0) out.push(none('exact'));
  else if (!exactPick) {
    const fewest = best(ok, wrongAnswers)!;
    out.push({
      question: 'exact', title: QUESTIONS.exact, pick: null,
      text: {
        en: `None of the configurations answered every ray as the exact reference did; the fewest wrong answers: ${fewest.label}, ${fmt(wrongAnswers(fewest))} of ${fmt(checkedRays(fewest))}.`,
        ru: `Ни одна конфигурация не ответила на все лучи как точный эталон; меньше всего неверных ответов у ${fewest.label}: ${fmt(wrongAnswers(fewest), 'ru')} из ${fmt(checkedRays(fewest), 'ru')}.`,
      },
    });
  } else {
    const maxT = Math.max(exactPick.accuracy!.primary.maxRelT, exactPick.accuracy!.random.maxRelT);
    out.push({
      question: 'exact', title: QUESTIONS.exact, pick: exactPick.id,
      text: {
        en: `${exactPick.label}: every one of ${fmt(checkedRays(exactPick))} answers matches the exact reference (largest relative error of t: ${maxT.toExponential(1)}), frame ${fmt(frame(exactPick))} ms. ${exact.length} of ${ok.length} configurations were exact.`,
        ru: `${exactPick.label}: все ${fmt(checkedRays(exactPick), 'ru')} ответов совпадают с точным эталоном (наибольшая относительная ошибка t: ${maxT.toExponential(1)}), кадр ${fmt(frame(exactPick), 'ru')} мс. Точных конфигураций: ${exact.length} из ${ok.length}.`,
      },
    });
  }
  return out;
}
