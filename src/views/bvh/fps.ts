/**
 * The lecture's figure, measured here: "Virtual Ray" traced 1024x768 primary
 * rays at 20 fps on a single-core Pentium 4 (2.4 GHz). This widget traces a
 * real image with our BVH in this browser, in tiles across Web Workers (the
 * kit's tile pool: one worker a core, the mesh and the tree in shared memory
 * where the page is cross-origin isolated), with ONE worker and with all of
 * them, and reports both: frames per second, million rays a second, and the
 * speed-up all cores give over one.
 *
 * The clock runs only around the tracing (first hits, one ray a pixel): from
 * the first band of rows sent to the last one back, the median of a few
 * frames after a warm-up frame of each. The one-worker and all-worker frames
 * alternate, the lone worker each of the pool's in turn: a computer's cores
 * change speed from second to second (turbo, heat, other programs, a cloud
 * machine's neighbours), and two frames a moment apart meet the same. Shading the picture is timed apart and shown
 * apart; building the tree is timed in the worker that builds it.
 */
import { meshBounds } from '../../core/geometry/mesh';
import { defaultCamera, zoomCamera, type Camera } from '../../core/measure/rays';
import { shadeHits } from '../../core/measure/frame';
import { mraysOf, spread, timeOnce, timingOf, type Timing } from '../../core/measure/stats';
import type { LabConfig } from '../../core/measure/configs';
import { torusKnot } from '../../scenes/meshes';
import { el } from '../base/dom';
import { formatNumber as num, t } from '../base/i18n';
import { TilePool, reportedCores, type HitFrame } from '../kit/tile-pool';
import { defineWidget, type Widget, type WidgetContext } from '../widget';

export const bvhFpsWidget = defineWidget({
  name: 'bvh-fps',
  title: { en: 'Frames per second, measured in this browser', ru: 'Кадров в секунду, измерено в этом браузере' },
  has3d: false,
  schema: {
    width: { kind: 'int', default: 512, min: 16, max: 2048 },
    height: { kind: 'int', default: 384, min: 16, max: 2048 },
    triangles: { kind: 'int', default: 100_000, min: 1000, max: 1_000_000 },
    frames: { kind: 'int', default: 3, min: 1, max: 30 },
  },
  create(values, ctx) {
    return new BvhFpsWidget(values, ctx);
  },
});

interface Values { width: number; height: number; triangles: number; frames: number }

/** The default BVH (binned SAH), the tree the lessons step through. */
const CONFIG: LabConfig = { structure: 'bvh', options: {} };
/** The camera moves closer until at least this share of the rays hit (an honest ray set: not mostly background). */
const HIT_SHARE = 1 / 3;

class BvhFpsWidget implements Widget {
  readonly element: HTMLElement;
  private readonly canvas: HTMLCanvasElement;
  private readonly result = el('div', { class: 'fps-result', 'data-testid': 'bvh-fps-result', 'aria-live': 'polite' });
  private readonly memory = el('p', { class: 'muted', 'data-testid': 'bvh-fps-memory' });
  private readonly button: HTMLButtonElement;
  private readonly pool = new TilePool();
  private readonly rows: { one: HTMLTableRowElement; all: HTMLTableRowElement };
  private disposed = false;
  private running = false;

  constructor(private readonly v: Values, ctx: WidgetContext) {
    this.canvas = el('canvas', { width: v.width, height: v.height, class: 'fps-canvas', 'aria-label': t('The traced image', 'Оттрассированное изображение') });
    this.button = el('button', { type: 'button', class: 'button primary', 'data-testid': 'bvh-fps-run' }, t('Trace', 'Трассировать'));
    this.button.addEventListener('click', () => { void this.run(); });
    const cores = reportedCores(), workers = this.pool.size;
    this.result.textContent = t(
      `Press Trace: builds a BVH over a ${num(v.triangles)}-triangle torus knot, then traces ${v.frames} frame(s) of ${v.width}x${v.height} primary rays with one worker, and as many with ${workers} workers, the two in turn (this browser reports ${cores} cores).`,
      `Нажмите «Трассировать»: строится BVH над узлом-тором из ${num(v.triangles)} треугольников, затем трассируется кадров: ${v.frames}, по ${v.width}x${v.height} первичных лучей одним потоком-исполнителем и столько же — ${workers}, по очереди (браузер сообщает ядер: ${cores}).`);
    this.memory.textContent = this.pool.shared
      ? t('Shared memory: the page is cross-origin isolated, so every worker reads the same mesh and the same tree (SharedArrayBuffer), built once.',
        'Общая память: страница изолирована (cross-origin isolated), поэтому все потоки читают одну и ту же сетку и одно дерево (SharedArrayBuffer), построенное один раз.')
      : t('No shared memory here: this page is not cross-origin isolated (its server does not send the COOP and COEP headers), so each worker gets its own copy of the mesh and of the tree. The answers are the same; the start is slower.',
        'Общей памяти нет: страница не изолирована (сервер не присылает заголовки COOP и COEP), поэтому каждый поток получает свою копию сетки и дерева. Ответы те же, старт медленнее.');
    this.memory.dataset.shared = String(this.pool.shared);
    const row = (testId: string, label: string) => el('tr', { 'data-testid': testId }, el('th', {}, label), el('td', {}, `${v.width}x${v.height}`), el('td', {}, '—'), el('td', {}, '—'), el('td', {}, '—'));
    this.rows = {
      one: row('bvh-fps-one', t('our BVH, this browser, one worker', 'наш BVH, этот браузер, один поток')),
      all: row('bvh-fps-ours', t(`our BVH, this browser, ${workers} workers`, `наш BVH, этот браузер, потоков: ${workers}`)),
    };
    const lecture = el('table', { class: 'data-table fps-table' },
      el('thead', {}, el('tr', {}, el('th', {}, ''), el('th', {}, t('resolution', 'разрешение')), el('th', {}, 'fps'), el('th', {}, t('M rays/s', 'млн лучей/с')), el('th', {}, t('speed-up', 'ускорение')))),
      el('tbody', {},
        el('tr', {}, el('th', {}, t('"Virtual Ray", Pentium 4 2.4 GHz, one core (the lecture)', '«Virtual Ray», Pentium 4 2,4 ГГц, одно ядро (лекция)')), el('td', {}, '1024x768'), el('td', {}, '20'), el('td', {}, num(1024 * 768 * 20 / 1e6, 1)), el('td', {}, '')),
        this.rows.one, this.rows.all));
    this.element = el('div', { class: 'widget bvh-fps', 'data-widget': 'bvh-fps' },
      el('div', { class: 'operand-row' }, this.button), this.result, this.memory, lecture, this.canvas);
    void ctx;
  }

  dispose(): void {
    this.disposed = true;
    this.pool.dispose();
  }

  private async run(): Promise<void> {
    if (this.running) return;
    this.running = true;
    this.button.disabled = true;
    delete this.element.dataset.done;
    try {
      await this.measure();
    } catch (error) {
      if (!this.disposed && (error as Error).message !== 'cancelled') this.result.textContent = t(`The tracing failed: ${(error as Error).message}`, `Трассировка не удалась: ${(error as Error).message}`);
    } finally {
      this.running = false;
      if (!this.disposed) this.button.disabled = false;
    }
  }

  private async measure(): Promise<void> {
    const { width, height, frames } = this.v;
    this.result.textContent = t('Making the mesh…', 'Создаю сетку…');
    await nextFrame();
    const mesh = torusKnot(this.v.triangles);
    const triangles = mesh.indices.length / 3;
    this.pool.useScene(`torus-knot-${this.v.triangles}`, mesh);
    this.result.textContent = t('Building the BVH in a worker…', 'Строю BVH в потоке-исполнителе…');
    const { buildMs, sharedTree } = await this.pool.prepare(CONFIG);
    if (this.disposed) return;
    const camera = await this.fitCamera(meshBounds(mesh));
    const rays = width * height;
    // One worker and all, alternating frame by frame after a warm-up frame each (the JIT compiles
    // the traversal in every worker); the lone worker is each of the pool's in turn.
    const size = this.pool.size;
    const trace = async (workers: number, firstWorker: number): Promise<HitFrame> => {
      const frame = await this.pool.traceHits(CONFIG, camera, width, height, { workers, firstWorker });
      if (!frame || this.disposed) throw new Error('cancelled');
      return frame;
    };
    for (let w = 0; w < size; w++) await trace(1, w);
    let last = await trace(size, 0);
    this.result.textContent = t('Warm-up frames traced…', 'Разогревочные кадры оттрассированы…');
    const oneMs: number[] = [], allMs: number[] = [];
    for (let k = 0; k < frames; k++) {
      oneMs.push((await trace(1, k % size)).wallMs);
      last = await trace(size, 0);
      allMs.push(last.wallMs);
      this.result.textContent = t(`Frame ${k + 1} of ${frames} traced with one worker and with ${size}…`,
        `Оттрассирован кадр ${k + 1} из ${frames}: одним потоком и ${size} потоками…`);
    }
    // Shading: the face normal's grey a pixel, on the page, timed apart from the tracing.
    const g = this.canvas.getContext('2d')!;
    const image = g.createImageData(width, height);
    const shading = timeOnce(() => shadeHits(mesh, last.triangle, image.data));
    g.putImageData(image, 0, 0);
    this.report(timingOf(oneMs), timingOf(allMs), rays, triangles, buildMs, sharedTree, last.hits / rays, shading.ms);
    this.element.dataset.done = 'true';
  }

  /** Closer until a third of a small probe image hits (at most ten steps), as the lab fits its camera. */
  private async fitCamera(bounds: Parameters<typeof defaultCamera>[0]): Promise<Camera> {
    let camera = defaultCamera(bounds);
    for (let step = 0; step < 10; step++) {
      const probe = await this.pool.traceHits(CONFIG, camera, 48, 36);
      if (!probe || this.disposed) throw new Error('cancelled');
      if (probe.hits / (48 * 36) >= HIT_SHARE) break;
      camera = zoomCamera(camera, 0.7);
    }
    return camera;
  }

  private report(one: Timing, all: Timing, rays: number, triangles: number, buildMs: number, sharedTree: boolean, hitShare: number, shadeMs: number): void {
    const speedUp = one.median / all.median;
    const fill = (row: HTMLTableRowElement, cells: string[]) => cells.forEach((text, i) => { row.children[2 + i].textContent = text; });
    fill(this.rows.one, fpsCells(rays, one, 1));
    fill(this.rows.all, fpsCells(rays, all, speedUp));
    this.rows.all.dataset.speedUp = speedUp.toFixed(3);
    const sharing = !sharedTree ? 'none' : this.pool.shared ? 'shared' : 'copied';
    this.result.textContent = fpsSummary({ one, all, rays, triangles, buildMs, sharing, hitShare, shadeMs, workers: this.pool.size, cores: reportedCores(), started: this.pool.started });
  }
}

/** A row of the table: fps, M rays/s and the speed-up, as a reader of the interface language writes numbers (RU: 12,5). */
export function fpsCells(rays: number, timing: Timing, speedUp: number): string[] {
  return [num(1000 / timing.median, 1), num(mraysOf(rays, timing).median, 2), `${num(speedUp, 2)}×`];
}

export interface FpsRun {
  one: Timing; all: Timing; rays: number; triangles: number; buildMs: number;
  /** How the tree reached the workers: built once and shared, built once and copied, or built by each. */
  sharing: 'shared' | 'copied' | 'none';
  hitShare: number; shadeMs: number; workers: number; cores: number; started: number;
}

/** What the widget says after a run, in the interface language (numbers with its decimal mark). */
export function fpsSummary(r: FpsRun): string {
  const { one, all, rays, triangles, buildMs, sharing, hitShare, shadeMs, workers, cores, started } = r;
  const speedUp = one.median / all.median;
  const allMrays = mraysOf(rays, all).median;
  const at1024 = (allMrays * 1e6) / (1024 * 768);
  return t(
    `BVH built once in ${num(buildMs)} ms (in a worker) over ${num(triangles)} triangles${sharing === 'none' ? '' : sharing === 'shared' ? ', shared by every worker' : ', copied to every worker'}; ${num(100 * hitShare)}% of the rays hit. `
      + `Tracing only (first hits), median of ${all.runs} frame(s): one worker ${num(one.median)} ms a frame (spread ${num(100 * spread(one))}%), `
      + `${workers} workers ${num(all.median)} ms (spread ${num(100 * spread(all))}%): ${num(1000 / all.median, 1)} fps, ${num(allMrays, 2)} M rays/s, ${num(speedUp, 2)}× one worker. `
      + `Cores reported by the browser: ${cores}; workers started: ${started}. Shading the picture on the page took ${num(shadeMs, 1)} ms more, not counted above. At 1024x768 this rate would give ${num(at1024, 1)} fps.`,
    `BVH построен один раз за ${num(buildMs)} мс (в потоке-исполнителе) над ${num(triangles)} треугольниками${sharing === 'none' ? '' : sharing === 'shared' ? ', общий для всех потоков' : ', скопирован в каждый поток'}; попадает ${num(100 * hitShare)}% лучей. `
      + `Только трассировка (первые попадания), медиана по кадрам (${all.runs}): один поток — ${num(one.median)} мс на кадр (разброс ${num(100 * spread(one))}%), `
      + `потоков ${workers} — ${num(all.median)} мс (разброс ${num(100 * spread(all))}%): ${num(1000 / all.median, 1)} fps, ${num(allMrays, 2)} M rays/s (млн лучей/с); ускорение относительно одного потока: ${num(speedUp, 2)}×. `
      + `Ядер по данным браузера: ${cores}; запущено потоков: ${started}. Закраска изображения на странице заняла ещё ${num(shadeMs, 1)} мс, выше она не учтена. При 1024x768 такая скорость дала бы ${num(at1024, 1)} кадров/с.`);
}

function nextFrame(): Promise<void> {
  return new Promise((resolve) => requestAnimationFrame(() => resolve()));
}
