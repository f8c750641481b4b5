/**
 * The three pictures of one configuration, side by side: the shaded image
 * (a face-normal Lambert with a shadow ray to the light), the cost heatmap
 * (nodes visited or triangles tested a primary ray, with its legend) and the
 * error map (pixels where the configuration's answer differs from the exact
 * reference, coloured by kind, with counts). Tiles arrive from the workers in
 * any order and are painted where they belong.
 */
import { el } from '../base/dom';
import { formatNumber, t } from '../base/i18n';
import type { Tile } from '../../core/measure/frame';
import { PIXEL_EXTRA, PIXEL_MISSED, PIXEL_SAME, PIXEL_SHADOW, PIXEL_T, PIXEL_WRONG } from '../../core/measure/frame';

/** Colours of the error classes, and their names. */
export const ERROR_CLASSES: { id: number; colour: [number, number, number]; en: string; ru: string }[] = [
  { id: PIXEL_MISSED, colour: [255, 70, 70], en: 'missed', ru: 'пропущено' },
  { id: PIXEL_EXTRA, colour: [235, 90, 255], en: 'extra hit', ru: 'лишнее попадание' },
  { id: PIXEL_WRONG, colour: [255, 160, 40], en: 'wrong triangle', ru: 'не тот треугольник' },
  { id: PIXEL_T, colour: [255, 235, 60], en: 't off by > 1e-9', ru: 't отличается > 1e-9' },
  { id: PIXEL_SHADOW, colour: [60, 220, 255], en: 'shadow differs', ru: 'тень отличается' },
];

/** A perceptual ramp from dark blue through teal and green to yellow (viridis-like), value in [0, 1]. */
const RAMP: [number, number, number][] = [[48, 18, 84], [59, 82, 139], [33, 145, 140], [94, 201, 98], [253, 231, 37]];
export function ramp(v: number): [number, number, number] {
  const x = Math.max(0, Math.min(1, v)) * (RAMP.length - 1);
  const i = Math.min(RAMP.length - 2, Math.floor(x)), f = x - i;
  return [0, 1, 2].map((k) => Math.round(RAMP[i][k] * (1 - f) + RAMP[i + 1][k] * f)) as [number, number, number];
}

export type CostKind = 'nodes' | 'triangles';

export class Pictures {
  readonly element: HTMLElement;
  readonly shaded: HTMLCanvasElement;
  readonly cost: HTMLCanvasElement;
  readonly errors: HTMLCanvasElement;
  private readonly costLegend: HTMLElement;
  private readonly errorLegend: HTMLElement;
  private readonly title: HTMLElement;
  private width = 0;
  private height = 0;
  private shade = new Uint8ClampedArray(0);
  private nodes = new Uint32Array(0);
  private tris = new Uint32Array(0);
  private errorClass = new Uint8Array(0);
  private filled = new Uint8Array(0);
  private kind: CostKind = 'triangles';
  readonly controls: HTMLElement;

  constructor(controls: HTMLElement, private readonly onKind?: (kind: CostKind) => void) {
    const canvas = (testId: string, label: string) => el('canvas', { 'data-testid': testId, 'aria-label': label, class: 'lab-canvas' });
    this.shaded = canvas('lab-shaded', t('the shaded picture', 'освещённое изображение'));
    this.cost = canvas('lab-cost', t('the cost heatmap', 'тепловая карта стоимости'));
    this.errors = canvas('lab-errors', t('the error map', 'карта ошибок'));
    this.costLegend = el('div', { class: 'lab-legend', 'data-testid': 'lab-cost-legend' });
    this.errorLegend = el('div', { class: 'lab-legend', 'data-testid': 'lab-error-legend' });
    this.title = el('h3', { class: 'lab-pictures-title', 'data-testid': 'lab-pictures-title' });
    this.controls = controls;
    const kindSelect = el('select', { 'aria-label': t('cost shown', 'какая стоимость'), 'data-testid': 'lab-cost-kind' },
      el('option', { value: 'triangles', selected: true }, t('triangles tested', 'проверено треугольников')),
      el('option', { value: 'nodes' }, t('nodes visited', 'посещено узлов')));
    kindSelect.addEventListener('change', () => { this.kind = kindSelect.value as CostKind; this.paintCost(); this.onKind?.(this.kind); });
    const figure = (c: HTMLCanvasElement, caption: string, ...extra: HTMLElement[]) => el('figure', { class: 'lab-figure' }, el('div', { class: 'lab-canvas-wrap' }, c), el('figcaption', {}, caption), ...extra);
    this.element = el('div', { class: 'lab-pictures' },
      this.title,
      controls,
      el('div', { class: 'lab-figures' },
        figure(this.shaded, t('Shaded (drag to turn the camera, wheel to zoom)', 'Освещение (тяните мышью, чтобы повернуть камеру; колесо — масштаб)')),
        figure(this.cost, t('Cost a primary ray: ', 'Стоимость первичного луча: '), kindSelect, this.costLegend),
        figure(this.errors, t('Where it differs from the exact reference', 'Где ответ отличается от точного эталона'), this.errorLegend)));
  }

  /** Starts a new frame of width x height for the configuration `label` (the old one stays until tiles replace it). */
  begin(label: string, width: number, height: number): void {
    this.title.textContent = label;
    this.element.dataset.config = label;
    delete this.element.dataset.done;
    if (width !== this.width || height !== this.height) {
      this.width = width; this.height = height;
      for (const c of [this.shaded, this.cost, this.errors]) { c.width = width; c.height = height; }
      this.shade = new Uint8ClampedArray(4 * width * height);
      this.nodes = new Uint32Array(width * height);
      this.tris = new Uint32Array(width * height);
      this.errorClass = new Uint8Array(width * height);
    }
    this.filled = new Uint8Array(height);
  }

  addTile(tile: Tile): void {
    const w = this.width, offset = tile.y0 * w;
    this.shade.set(tile.shade, 4 * offset);
    this.nodes.set(tile.nodes, offset);
    this.tris.set(tile.triangles, offset);
    this.errorClass.set(tile.errors, offset);
    this.filled.fill(1, tile.y0, tile.y1);
    const image = new ImageData(tile.shade.slice(), w, tile.y1 - tile.y0);
    this.shaded.getContext('2d')!.putImageData(image, 0, tile.y0);
  }

  /** All tiles are in: the heatmap's scale and the error counts are known now. */
  finish(): void {
    this.paintCost();
    this.paintErrors();
    this.element.dataset.done = 'true';
  }

  private paintCost(): void {
    if (this.width === 0) return;
    const values = this.kind === 'nodes' ? this.nodes : this.tris;
    // The scale's top: the 99th percentile, so a few expensive pixels do not wash out the rest.
    const sorted = Uint32Array.from(values).sort();
    const top = Math.max(1, sorted[Math.floor(0.99 * (sorted.length - 1))] ?? 1);
    const image = new ImageData(this.width, this.height);
    let sum = 0;
    for (let i = 0; i < values.length; i++) {
      const [r, g, b] = ramp(values[i] / top);
      image.data.set([r, g, b, 255], 4 * i);
      sum += values[i];
    }
    this.cost.getContext('2d')!.putImageData(image, 0, 0);
    const bar = el('span', { class: 'lab-ramp' });
    const mean = values.length ? sum / values.length : 0;
    const what = this.kind === 'nodes' ? t('nodes', 'узлов') : t('triangles', 'треугольников');
    this.costLegend.replaceChildren(
      el('span', {}, '0'), bar, el('span', {}, `≥ ${top}`),
      el('span', { class: 'muted' }, t(` ${what} a ray; mean ${formatNumber(mean, 1)}, largest ${sorted[sorted.length - 1] ?? 0}`, ` ${what} на луч; в среднем ${formatNumber(mean, 1)}, максимум ${sorted[sorted.length - 1] ?? 0}`)));
    this.cost.dataset.mean = String(mean);
  }

  private paintErrors(): void {
    const image = new ImageData(this.width, this.height);
    const counts = new Map<number, number>();
    for (let i = 0; i < this.errorClass.length; i++) {
      const c = this.errorClass[i];
      let rgb: [number, number, number];
      if (c === PIXEL_SAME) {
        // The shaded picture, dimmed and grey: where the answer is right.
        const grey = (this.shade[4 * i] + this.shade[4 * i + 1] + this.shade[4 * i + 2]) / 3 * 0.35;
        rgb = [grey, grey, grey];
      } else {
        rgb = ERROR_CLASSES.find((e) => e.id === c)!.colour;
        counts.set(c, (counts.get(c) ?? 0) + 1);
      }
      image.data.set([rgb[0], rgb[1], rgb[2], 255], 4 * i);
    }
    this.errors.getContext('2d')!.putImageData(image, 0, 0);
    const wrong = [...counts.values()].reduce((a, b) => a + b, 0);
    this.errors.dataset.wrong = String(wrong);
    this.errorLegend.replaceChildren(
      ...ERROR_CLASSES.map((e) => el('span', { class: 'lab-swatch-item' },
        el('span', { class: 'lab-swatch', style: `background: rgb(${e.colour.join(',')})` }), `${t(e.en, e.ru)}: ${counts.get(e.id) ?? 0}`)),
      el('span', { class: 'muted' }, wrong === 0
        ? t('every pixel agrees with the reference', 'все пиксели совпадают с эталоном')
        : t(`${wrong} of ${this.errorClass.length} pixels differ`, `отличаются ${wrong} из ${this.errorClass.length} пикселей`)));
  }
}
