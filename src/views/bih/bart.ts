/**
 * The BART-style race, measured live in this browser: the animated scene
 * (src/scenes/animated.ts: a teapot on a turntable, a hopping bunny, a tumbling
 * torus knot, a tiled floor) is REBUILT EVERY FRAME with accelerators.kdtree
 * and accelerators.bih, then traced a) with primary rays only and b) with about
 * four rays a pixel (primary; from each hit a shadow ray, three short
 * ambient-occlusion rays and a reflection ray): the same workload functions
 * as the bench's 'bih' suite (src/scenes/animated.ts). Times include the
 * rebuild, as the lecture's table does.
 *
 * The race (bart-race.ts) runs in a Web Worker, so even a rebuild of seconds
 * never freezes the page; where workers are missing it runs here in slices of
 * a few milliseconds with setTimeout in between. Only the work is timed.
 * Nothing runs until Run is pressed.
 */
import { race, RACE_KEYS, type RaceInfo, type RaceMessage, type RaceRun, type RaceSettings } from './bart-race';
import { timingOf, spread } from '../../core/measure/stats';
import { el } from '../base/dom';
import { formatNumber, t } from '../base/i18n';
import { defineWidget, type Widget, type WidgetContext } from '../widget';

export const bihBartWidget = defineWidget({
  name: 'bih-bart',
  title: { en: 'Rebuilt every frame: kd-tree vs BIH, measured here', ru: 'Перестройка каждый кадр: kd-дерево против BIH, замер здесь' },
  has3d: false,
  schema: {
    frames: { kind: 'int', default: 4, min: 1, max: 60 },
    width: { kind: 'int', default: 64, min: 8, max: 320 },
    triangles: { kind: 'int', default: 12000, min: 8000, max: 200000 },
  },
  create(values, ctx) {
    return new BihBartWidget(values, ctx);
  },
});

interface Values { frames: number; width: number; triangles: number }

/** The lecture's table (Wächter & Keller 2006, BART Museum). */
const LECTURE = {
  triangles: 75_884,
  primaryFps: { kd: 0.39, bih: 2.04 }, primaryMs: { kd: 776_568, bih: 147_002 },
  raysPerPixel: 4.024,
  fullFps: { kd: 0.28, bih: 0.49 }, fullMs: { kd: 1_057_259, bih: 614_503 },
};

type Key = (typeof RACE_KEYS)[number];
type Run = RaceRun;

const pause = () => new Promise<void>((resolve) => setTimeout(resolve, 0));

class BihBartWidget implements Widget {
  readonly element: HTMLElement;
  private readonly button: HTMLButtonElement;
  private readonly progress: HTMLProgressElement;
  private readonly status = el('p', { class: 'bsp-stats', 'data-testid': 'bart-status', 'aria-live': 'polite' });
  private readonly error = el('p', { class: 'field-error', role: 'alert', 'data-testid': 'bart-error' });
  private readonly body = el('tbody', {});
  private readonly notes = el('div', { class: 'bart-notes', 'data-testid': 'bart-notes' });
  private running = false;
  private cancelled = false;
  private disposed = false;

  constructor(private readonly v: Values, private readonly ctx: WidgetContext) {
    const field = (key: keyof Values, label: string, min: number, max: number) => {
      const input = el('input', { type: 'number', min, max, value: this.v[key], 'aria-label': label, 'data-testid': `bart-${key}`, style: 'width: 6em' });
      input.addEventListener('change', () => {
        const x = Number(input.value);
        if (!Number.isInteger(x) || x < min || x > max) { this.error.textContent = t(`${label}: a whole number from ${min} to ${max}`, `${label}: целое число от ${min} до ${max}`); return; }
        this.error.textContent = '';
        this.v[key] = x;
        this.ctx.onState?.({ ...this.v });
      });
      return el('label', { class: 'operand' }, el('span', {}, label), input);
    };
    this.button = el('button', { type: 'button', class: 'button primary', 'data-testid': 'bart-run' }, t('Run', 'Запуск'));
    this.button.addEventListener('click', () => (this.running ? this.stop() : void this.run()));
    this.progress = el('progress', { max: 1, value: 0, 'data-testid': 'bart-progress', class: 'bart-progress' });
    const head = el('thead', {}, el('tr', {},
      el('th', { scope: 'col' }, ''),
      el('th', { scope: 'col' }, t('lecture: kd', 'лекция: kd')), el('th', { scope: 'col' }, t('lecture: BIH', 'лекция: BIH')),
      el('th', { scope: 'col' }, t('here: kd', 'здесь: kd')), el('th', { scope: 'col' }, t('here: BIH', 'здесь: BIH'))));
    this.element = el('div', { class: 'widget bih-bart', 'data-widget': 'bih-bart' },
      el('p', { class: 'widget-lead' }, t(
        'An animated scene whose parts move independently, so the structure is rebuilt for every frame; the times include the rebuild. Press Run to measure both structures in this browser. Compare the ratios with the lecture, not the absolute numbers (C++ on 2006 hardware, 75,884 triangles).',
        'Анимированная сцена, части которой движутся независимо, поэтому структура перестраивается каждый кадр; время включает перестройку. Нажмите «Запуск», чтобы измерить обе структуры в этом браузере. Сравнивайте отношения, а не абсолютные числа (в лекции C++ на железе 2006 года, 75 884 треугольника).')),
      el('div', { class: 'operand-row' },
        field('frames', t('frames', 'кадров'), 1, 60), field('width', t('width, px', 'ширина, пикс.'), 8, 320), field('triangles', t('triangles', 'треугольников'), 8000, 200000),
        this.button, this.progress, this.error),
      this.status,
      el('table', { class: 'data-table bart-table', 'data-testid': 'bart-table' }, head, this.body),
      this.notes);
    if (ctx.keyboard === 'focus') this.element.tabIndex = 0;
    this.fill(null, null);
    this.status.textContent = t('Not measured yet: press Run.', 'Ещё не измерено: нажмите «Запуск».');
  }

  dispose(): void {
    this.disposed = true;
    this.cancelled = true;
    this.stopWorker?.();
  }

  private stop(): void {
    this.cancelled = true;
    this.stopWorker?.();
  }

  private worker: Worker | null = null;

  private async run(): Promise<void> {
    this.running = true;
    this.cancelled = false;
    delete this.element.dataset.done;
    this.button.textContent = t('Stop', 'Стоп');
    this.error.textContent = '';
    this.progress.value = 0;
    this.fill(null, null);
    const settings: RaceSettings = { frames: this.v.frames, width: this.v.width, triangles: this.v.triangles };
    try {
      if (typeof Worker !== 'undefined') await this.inWorker(settings);
      else await race(settings, (m) => this.receive(m), () => this.cancelled, pause);
      if (this.cancelled && !this.disposed) this.status.textContent = t('Stopped. The table shows the frames finished so far.', 'Остановлено. В таблице — законченные кадры.');
    } catch (error) {
      if (!this.disposed) this.error.textContent = (error as Error).message;
    } finally {
      this.running = false;
      if (!this.disposed) this.button.textContent = t('Run again', 'Ещё раз');
    }
  }

  private inWorker(settings: RaceSettings): Promise<void> {
    return new Promise((resolve, reject) => {
      const worker = new Worker(new URL('./bart-worker.ts', import.meta.url), { type: 'module' });
      this.worker = worker;
      const finish = () => { worker.terminate(); if (this.worker === worker) this.worker = null; };
      this.stopWorker = () => { finish(); resolve(); };
      worker.onmessage = (event: MessageEvent<RaceMessage>) => {
        const m = event.data;
        if (m.type === 'error') { finish(); reject(new Error(m.message)); return; }
        this.receive(m);
        if (m.type === 'done') { finish(); resolve(); }
      };
      worker.onerror = (event) => { event.preventDefault(); finish(); reject(new Error(event.message || 'the measuring worker failed')); };
      worker.postMessage({ start: settings });
    });
  }

  private stopWorker: (() => void) | null = null;

  private receive(m: RaceMessage): void {
    if (this.disposed) return;
    switch (m.type) {
      case 'phase': {
        const name = m.key === 'kdtree' ? t('kd-tree', 'kd-дерево') : 'BIH';
        this.status.textContent = m.phase === 'scene'
          ? t('Making the animated scene…', 'Создаю анимированную сцену…')
          : m.phase === 'build'
            ? t(`Frame ${m.frame + 1} of ${m.frames}: rebuilding the ${name} over ${m.triangles.toLocaleString('en-US')} triangles…`, `Кадр ${m.frame + 1} из ${m.frames}: перестраиваю ${name} (${m.triangles.toLocaleString('ru-RU')} треугольников)…`)
            : t(`Frame ${m.frame + 1} of ${m.frames}: tracing with the ${name}…`, `Кадр ${m.frame + 1} из ${m.frames}: трассирую с ${name}…`);
        break;
      }
      case 'progress': this.tick(m.fraction); break;
      case 'frame': this.fill(m.runs, m.info); break;
      case 'done':
        this.tick(1);
        this.status.textContent = t(`Done: ${m.info.frames} frame(s) at ${m.info.width}×${m.info.height}, ${m.info.triangles.toLocaleString('en-US')} triangles, each structure rebuilt every frame.`,
          `Готово: кадров ${m.info.frames} при ${m.info.width}×${m.info.height}, ${m.info.triangles.toLocaleString('ru-RU')} треугольников, каждая структура перестраивалась каждый кадр.`);
        this.element.dataset.done = 'true';
        break;
      case 'error': this.error.textContent = m.message; break;
    }
  }

  private tick(fraction: number): void {
    this.progress.value = Math.min(1, fraction);
  }

  private fill(runs: Record<Key, Run> | null, info: RaceInfo | null): void {
    const fmt = (x: number, digits = 2) => (Number.isFinite(x) ? formatNumber(x, digits) : '—');
    const ms = (x: number) => (Number.isFinite(x) ? formatNumber(x, 0) : '—');
    const frames = info?.frames ?? 0;
    const fps = (totalMs: number) => (frames > 0 ? frames / (totalMs / 1000) : NaN);
    const ours = (key: Key, value: (r: Run) => string) => (runs ? value(runs[key]) : '—');
    const rpp = runs && info ? runs.kdtree.rays / (info.width * info.height * frames) : NaN;
    const row = (id: string, label: string, cells: string[]) => el('tr', { 'data-testid': `bart-row-${id}` },
      el('th', { scope: 'row' }, label), ...cells.map((c, i) => el('td', { 'data-testid': i >= 2 ? `bart-${id}-${i === 2 ? 'kd' : 'bih'}` : undefined }, c)));
    const sceneHere = info ? t(`animated, ${info.triangles.toLocaleString('en-US')} triangles, ${frames} frame(s) at ${info.width}×${info.height}`, `анимация, ${info.triangles.toLocaleString('ru-RU')} треуг., кадров ${frames} при ${info.width}×${info.height}`) : '—';
    const lectureScene = t('BART Museum, 75,884 triangles', 'BART Museum, 75 884 треугольника');
    this.body.replaceChildren(
      row('scene', t('scene', 'сцена'), [lectureScene, lectureScene, sceneHere, sceneHere]),
      row('primary-fps', t('a) primary rays: average fps', 'а) первичные лучи: средний fps'), [fmt(LECTURE.primaryFps.kd), fmt(LECTURE.primaryFps.bih), ours('kdtree', (r) => fmt(fps(r.primaryMs))), ours('bih', (r) => fmt(fps(r.primaryMs)))]),
      row('primary-ms', t('a) total time, ms', 'а) общее время, мс'), [ms(LECTURE.primaryMs.kd), ms(LECTURE.primaryMs.bih), ours('kdtree', (r) => ms(r.primaryMs)), ours('bih', (r) => ms(r.primaryMs))]),
      row('full-fps', t(`b) ${LECTURE.raysPerPixel} (lecture) / ${fmt(rpp, 3)} (here) rays a pixel: average fps`, `б) ${LECTURE.raysPerPixel} (лекция) / ${fmt(rpp, 3)} (здесь) лучей на пиксель: средний fps`), [fmt(LECTURE.fullFps.kd), fmt(LECTURE.fullFps.bih), ours('kdtree', (r) => fmt(fps(r.fullMs))), ours('bih', (r) => fmt(fps(r.fullMs)))]),
      row('full-ms', t('b) total time, ms', 'б) общее время, мс'), [ms(LECTURE.fullMs.kd), ms(LECTURE.fullMs.bih), ours('kdtree', (r) => ms(r.fullMs)), ours('bih', (r) => ms(r.fullMs))]),
      row('build-ms', t('of which rebuilding, ms (all frames)', 'из них перестройка, мс (все кадры)'), ['', '', ours('kdtree', (r) => ms(r.buildMs)), ours('bih', (r) => ms(r.buildMs))]));
    const ratio = (a: number, b: number) => (Number.isFinite(a / b) ? `${formatNumber(a / b, 2)}×` : '—');
    const lines = [t(
      `Lecture: the BIH is ${ratio(LECTURE.primaryFps.bih, LECTURE.primaryFps.kd)} as fast with primary rays and ${ratio(LECTURE.fullFps.bih, LECTURE.fullFps.kd)} with ~4 rays a pixel: the cheaper the tracing, the more the rebuild decides.`,
      `Лекция: BIH быстрее в ${ratio(LECTURE.primaryFps.bih, LECTURE.primaryFps.kd)} на первичных лучах и в ${ratio(LECTURE.fullFps.bih, LECTURE.fullFps.kd)} при ~4 лучах на пиксель: чем дешевле трассировка, тем больше решает перестройка.`)];
    if (runs && frames > 0) {
      const k = timingOf(runs.kdtree.frameMs), b = timingOf(runs.bih.frameMs);
      lines.push(t(
        `A frame (rebuild + ~4 rays a pixel), median of ${frames}: kd ${ms(k.median)} ms (spread ${(100 * spread(k)).toFixed(0)}%), BIH ${ms(b.median)} ms (spread ${(100 * spread(b)).toFixed(0)}%).`,
        `Кадр (перестройка + ~4 луча на пиксель), медиана по кадрам (${frames}): kd ${ms(k.median)} мс (разброс ${(100 * spread(k)).toFixed(0)}%), BIH ${ms(b.median)} мс (разброс ${(100 * spread(b)).toFixed(0)}%).`));
      lines.push(t(
        `Here: BIH/kd fps ratio a) ${ratio(fps(runs.bih.primaryMs), fps(runs.kdtree.primaryMs))}, b) ${ratio(fps(runs.bih.fullMs), fps(runs.kdtree.fullMs))}; a rebuild takes ${ms(runs.kdtree.buildMs / frames)} ms (kd) vs ${ms(runs.bih.buildMs / frames)} ms (BIH). Same primary hits: ${runs.kdtree.hits === runs.bih.hits ? 'yes' : `NO (${runs.kdtree.hits} vs ${runs.bih.hits})`}.`,
        `Здесь: отношение fps BIH/kd а) ${ratio(fps(runs.bih.primaryMs), fps(runs.kdtree.primaryMs))}, б) ${ratio(fps(runs.bih.fullMs), fps(runs.kdtree.fullMs))}; перестройка занимает ${ms(runs.kdtree.buildMs / frames)} мс (kd) против ${ms(runs.bih.buildMs / frames)} мс (BIH). Первичные попадания совпали: ${runs.kdtree.hits === runs.bih.hits ? 'да' : `НЕТ (${runs.kdtree.hits} и ${runs.bih.hits})`}.`));
    }
    this.notes.replaceChildren(...lines.map((line) => el('p', { class: 'muted' }, line)));
  }
}
