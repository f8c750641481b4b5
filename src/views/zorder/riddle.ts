/**
 * The riddle widget: "2 op 3 == 13, op == ?". The operands in binary, each bit
 * moving into its place in the code (the bit loop of morton.ts), then the same
 * result by the slide's four MortonTable256 lookups. In 3D the same loop
 * interleaves three operands in triples. The real source runs, its current
 * `// @step` line lit.
 */
import mortonText from '../../core/zorder/morton.ts?raw';
import {
  mortonDecode2, mortonEncode2Loop, mortonEncode2Table, mortonEncode3Loop, mortonSource,
  type MortonBitEvent, type MortonBit3Event, type MortonTableEvent,
} from '../../core/zorder';
import { record } from '../../core/trace';
import { Cursor } from '../base/cursor';
import { Canvas2D } from '../base/canvas2d';
import { lazy3d, type Lazy3d } from '../base/lazy-3d';
import { el, binary } from '../base/dom';
import { t } from '../base/i18n';
import { EXERCISE_PARAMS, Exercise, type ExerciseValues, type Question } from '../kit/exercise';
import { CodePanel } from '../panels/code-panel';
import { StatePanel } from '../panels/state-panel';
import { Stepper } from '../panels/stepper';
import { defineWidget, type Widget, type WidgetContext } from '../widget';
import { COLORS, drawCurve, drawGrid, fillCell, outlineCell } from './draw';
import { mortonPath } from './curves';
import type { RiddleCube } from './riddle3d';

type RiddleEvent = MortonBitEvent | MortonTableEvent | MortonBit3Event;

export const riddleWidget = defineWidget({
  name: 'zorder-riddle',
  title: { en: 'The riddle: 2 op 3 == 13', ru: 'Загадка: 2 op 3 == 13' },
  has3d: true,
  schema: {
    a: { kind: 'int', default: 2, min: 0, max: 0xffff },
    b: { kind: 'int', default: 3, min: 0, max: 0xffff },
    c: { kind: 'int', default: 1, min: 0, max: 1023 },
    ...EXERCISE_PARAMS,
    step: { kind: 'int', default: 0, min: 0, max: 100000 },
  },
  create(values, ctx) {
    return new RiddleWidget(values, ctx);
  },
});

/** Number of bits to show: enough for the operands, at least 3 as on the slide. */
function bitsFor(...values: number[]): number {
  return Math.max(3, ...values.map((v) => (v === 0 ? 1 : Math.floor(Math.log2(v)) + 1)));
}

class RiddleWidget implements Widget {
  readonly element: HTMLElement;
  private readonly cursor = new Cursor();
  private readonly stepper: Stepper;
  private readonly code = new CodePanel(mortonText, mortonSource);
  private readonly state = new StatePanel(t('State', 'Состояние'));
  private readonly bitsBox = el('div', { class: 'bits', 'data-testid': 'riddle-bits' });
  private readonly picture2d: Canvas2D | null = null;
  /** In 3D: the cube, once three.js has loaded (until then "Loading 3D…" holds its place). */
  private readonly loading3d: Lazy3d | null = null;
  private cube: RiddleCube | null = null;
  private events: RiddleEvent[] = [];
  private a: number;
  private b: number;
  private c: number;
  private bits = 3;

  /** With exercise=1: before each bit is placed, where it goes and whether it is 0 or 1. */
  private readonly exercise: Exercise | null = null;

  constructor(values: { a: number; b: number; c: number; step: number } & ExerciseValues, private readonly ctx: WidgetContext) {
    this.a = values.a;
    this.b = values.b;
    this.c = values.c;
    const three = ctx.view === '3d';
    const fields = three
      ? [this.field('x', 'b', 1023), this.field('y', 'a', 1023), this.field('z', 'c', 1023)]
      : [this.field(t('first operand (y)', 'первый операнд (y)'), 'a', 0xffff), this.field(t('second operand (x)', 'второй операнд (x)'), 'b', 0xffff)];
    const heading = three
      ? t('Interleave three coordinates: bit i of x goes to 3i, of y to 3i + 1, of z to 3i + 2.',
        'Чередуем три координаты: бит i числа x встаёт на место 3i, y — на 3i + 1, z — на 3i + 2.')
      : t('a op b: the bits of a take the odd (upper) place of each pair, the bits of b the even one.',
        'a op b: биты a занимают нечётное (старшее) место каждой пары, биты b — чётное.');
    let picture: HTMLElement;
    if (three) {
      const label = t('The cube of cells and the Z-curve up to the code', 'Куб ячеек и Z-кривая до кода');
      this.loading3d = lazy3d(360, () => import('./riddle3d'), ({ RiddleCube: Cube }) => this.open3d(new Cube(label, 360)));
      picture = this.loading3d.place;
    } else {
      this.picture2d = new Canvas2D({ world: { minX: 0, minY: 0, maxX: 8, maxY: 8 }, label: t('The grid of cells and the Z-curve up to the code', 'Сетка ячеек и Z-кривая до кода'), height: 360 });
      this.picture2d.draw = (g, view) => this.draw2d(g, view);
      this.picture2d.hover = (x, y) => this.hover2d(x, y);
      picture = this.picture2d.element;
    }
    this.stepper = new Stepper(this.cursor, { keyboard: ctx.keyboard });
    this.element = el('div', { class: 'widget riddle', 'data-widget': 'zorder-riddle' },
      el('p', { class: 'widget-lead' }, heading),
      el('div', { class: 'operand-row' }, ...fields),
      el('div', { class: 'riddle-body' }, this.bitsBox, picture),
      this.stepper.element,
      el('div', { class: 'panels' }, this.code.element, this.state.element));
    if (ctx.keyboard === 'focus') this.element.tabIndex = 0;
    if (values.exercise) {
      this.exercise = new Exercise('zorder-riddle', this.cursor, {
        ask: (index) => this.question(index), explain: (index) => this.caption(this.events[index] ?? null),
      }, values.class);
      this.stepper.element.after(this.exercise.element);
    }
    this.cursor.onChange(() => this.show());
    this.rerecord(values.step);
    if (this.exercise && values.step === 0) this.exercise.toFirstQuestion();
    this.exercise?.show();
  }

  /** The exercise's question before event `index`: a bit about to be placed, its place and its value. */
  private question(index: number): Question | null {
    const e = this.events[index];
    if (!e || !(e.step === 'take-x-bit' || e.step === 'take-y-bit' || e.step === 'take-bit-3d')) return null;
    const three = e.step === 'take-bit-3d';
    const axis = three ? e.axis : e.step === 'take-x-bit' ? 0 : 1;
    const operand = [this.b, this.a, this.c][axis];
    const places = three ? [3 * e.bit, 3 * e.bit + 1, 3 * e.bit + 2] : [2 * e.bit, 2 * e.bit + 1];
    const choices = places.flatMap((p) => [0, 1].map((v) => ({
      id: `${v}@${p}`, label: t(`${v} at position ${p}`, `${v} на место ${p}`),
    })));
    return {
      prompt: t(`Next, bit ${e.bit} of ${'xyz'[axis]} = ${operand} goes into the code. Which value is it, and at which position?`,
        `Дальше в код идёт бит ${e.bit} числа ${'xyz'[axis]} = ${operand}. Каково его значение и на какое место он встаёт?`),
      choices, answer: `${e.value}@${e.position}`,
    };
  }

  dispose(): void {
    this.cursor.dispose();
    this.stepper.dispose();
    this.exercise?.dispose();
    this.picture2d?.dispose();
    this.loading3d?.cancel();
    this.cube?.dispose();
  }

  /** An operand field that refuses bad values with a message beside it and keeps the last good state. */
  private field(label: string, key: 'a' | 'b' | 'c', max: number): HTMLElement {
    const input = el('input', { type: 'number', min: 0, max, step: 1, value: this[key], 'data-testid': `operand-${key}`, 'aria-label': label });
    const error = el('span', { class: 'field-error', role: 'alert', 'data-testid': `operand-${key}-error` });
    input.addEventListener('input', () => {
      const text = input.value.trim();
      const value = Number(text);
      if (text === '' || !Number.isInteger(value) || value < 0 || value > max) {
        error.textContent = t(`Enter a whole number from 0 to ${max}; keeping ${this[key]}.`, `Введите целое число от 0 до ${max}; оставляем ${this[key]}.`);
        input.setAttribute('aria-invalid', 'true');
        return;
      }
      error.textContent = '';
      input.removeAttribute('aria-invalid');
      this[key] = value;
      this.rerecord(Number.MAX_SAFE_INTEGER);
    });
    return el('label', { class: 'operand' }, el('span', {}, label), input, error);
  }

  private rerecord(step: number): void {
    const three = this.ctx.view === '3d';
    if (three) {
      this.bits = bitsFor(this.a, this.b, this.c);
      this.events = record<MortonBit3Event, number>((trace) => mortonEncode3Loop(this.b, this.a, this.c, trace, this.bits)).events;
      this.cube?.build(this.bits);
    } else {
      this.bits = bitsFor(this.a, this.b);
      const loop = record<MortonBitEvent, number>((trace) => mortonEncode2Loop(this.b, this.a, trace, this.bits)).events;
      const table = record<MortonTableEvent, number>((trace) => mortonEncode2Table(this.b, this.a, trace)).events;
      this.events = [...loop, ...table];
      const side = 2 ** Math.min(this.bits, 6);
      this.picture2d?.setWorld({ minX: 0, minY: 0, maxX: side, maxY: side });
    }
    this.cursor.reset(this.events.length, step);
    this.show();
  }

  private current(): RiddleEvent | null {
    return this.cursor.index === 0 ? null : this.events[this.cursor.index - 1];
  }

  /** The code after the current step (0 before the first). */
  private codeNow(): number {
    return this.current()?.code ?? 0;
  }

  private show(): void {
    const event = this.current();
    this.code.show(event?.step ?? null);
    this.stepper.caption(this.caption(event));
    this.renderBits(event);
    const code = this.codeNow();
    const width = (this.ctx.view === '3d' ? 3 : 2) * this.bits;
    this.state.show([
      [t('step', 'шаг'), event?.step ?? t('(start)', '(начало)')],
      ...(event && 'bit' in event ? [[t('bit i', 'бит i'), event.bit] as [string, number], [t('goes to position', 'встаёт на место'), event.position] as [string, number]] : []),
      [t('code (binary)', 'код (двоичный)'), binary(code, width)],
      [t('code (decimal)', 'код (десятичный)'), code],
    ]);
    this.picture2d?.requestDraw();
    this.cube?.update(this.bits, this.codeNow(), this.a, this.b, this.c);
    this.ctx.onState?.({ a: this.a, b: this.b, c: this.c, step: this.cursor.index });
  }

  private caption(e: RiddleEvent | null): string {
    if (!e) return t('Press → to move the first bit into its place.', 'Нажмите →, чтобы поставить первый бит на место.');
    switch (e.step) {
      case 'take-x-bit': return t(`Bit ${e.bit} of x = ${this.b} is ${e.value}: it goes to position ${e.position} (even places belong to x).`, `Бит ${e.bit} числа x = ${this.b} равен ${e.value}: он встаёт на место ${e.position} (чётные места — у x).`);
      case 'take-y-bit': return t(`Bit ${e.bit} of y = ${this.a} is ${e.value}: it goes to position ${e.position} (odd places belong to y).`, `Бит ${e.bit} числа y = ${this.a} равен ${e.value}: он встаёт на место ${e.position} (нечётные места — у y).`);
      case 'done': return t(`All bits are in place: ${this.a} op ${this.b} = ${binary(e.code, 2 * this.bits).split('').join(' ')} = ${e.code}. Now the same code by table lookups.`, `Все биты на месте: ${this.a} op ${this.b} = ${binary(e.code, 2 * this.bits).split('').join(' ')} = ${e.code}. Теперь тот же код через таблицу.`);
      case 'lookup-y-high': return t(`MortonTable256[y >> 8] = MortonTable256[${e.byte}] = ${e.entry}, shifted left by 17: the high byte of y on the odd bits 17..31.`, `MortonTable256[y >> 8] = MortonTable256[${e.byte}] = ${e.entry}, сдвиг влево на 17: старший байт y — на нечётные биты 17..31.`);
      case 'lookup-x-high': return t(`MortonTable256[x >> 8] = MortonTable256[${e.byte}] = ${e.entry}, shifted left by 16: the high byte of x on the even bits 16..30.`, `MortonTable256[x >> 8] = MortonTable256[${e.byte}] = ${e.entry}, сдвиг на 16: старший байт x — на чётные биты 16..30.`);
      case 'lookup-y-low': return t(`MortonTable256[y & 0xFF] = MortonTable256[${e.byte}] = ${e.entry}, shifted left by 1: the low byte of y on the odd bits.`, `MortonTable256[y & 0xFF] = MortonTable256[${e.byte}] = ${e.entry}, сдвиг на 1: младший байт y — на нечётные биты.`);
      case 'lookup-x-low': return t(`MortonTable256[x & 0xFF] = MortonTable256[${e.byte}] = ${e.entry}: the low byte of x on the even bits, no shift.`, `MortonTable256[x & 0xFF] = MortonTable256[${e.byte}] = ${e.entry}: младший байт x — на чётные биты, без сдвига.`);
      case 'combine': return t(`Or-ed together and read as unsigned (>>> 0): ${e.code}, the same as the bit loop.`, `После «или» и чтения без знака (>>> 0): ${e.code} — то же, что дал цикл по битам.`);
      case 'take-bit-3d': return t(`Bit ${e.bit} of ${'xyz'[e.axis]} is ${e.value}: it goes to position ${e.position} = 3·${e.bit} + ${e.axis}.`, `Бит ${e.bit} координаты ${'xyz'[e.axis]} равен ${e.value}: он встаёт на место ${e.position} = 3·${e.bit} + ${e.axis}.`);
      case 'done-3d': return t(`All bits are in place: the 3D code is ${e.code}.`, `Все биты на месте: трёхмерный код равен ${e.code}.`);
    }
  }

  /** The operands' bits as rows of boxes and the code's places below; placed bits are lit in their operand's colour. */
  private renderBits(e: RiddleEvent | null): void {
    const three = this.ctx.view === '3d';
    const dims = three ? 3 : 2;
    const width = dims * this.bits;
    const index = this.cursor.index;
    const loopLength = three ? this.events.length - 1 : dims * this.bits;
    const placed = Math.min(index, loopLength);
    const operands = three
      ? [{ name: 'x', value: this.b, axis: 0 }, { name: 'y', value: this.a, axis: 1 }, { name: 'z', value: this.c, axis: 2 }]
      : [{ name: `y = ${this.a}`, value: this.a, axis: 1 }, { name: `x = ${this.b}`, value: this.b, axis: 0 }];
    const colour = (axis: number) => [COLORS.x, COLORS.y, COLORS.z][axis];
    const rows: HTMLElement[] = [];
    for (const op of operands) {
      const boxes: HTMLElement[] = [];
      for (let i = this.bits - 1; i >= 0; i--) {
        const order = i * dims + op.axis; // the step at which this bit is placed (0-based)
        const active = e !== null && 'bit' in e && e.step !== 'done' && e.step !== 'done-3d' && order === placed - 1;
        boxes.push(el('span', {
          class: `bit${order < placed ? ' used' : ''}${active ? ' active' : ''}`,
          style: `--c: ${colour(op.axis)}`,
          title: t(`bit ${i}`, `бит ${i}`),
        }, String((op.value >>> i) & 1)));
      }
      rows.push(el('div', { class: 'bit-row' }, el('span', { class: 'bit-label', style: `color: ${colour(op.axis)}` }, op.name), ...boxes));
    }
    const code = this.codeNow();
    const codeBoxes: HTMLElement[] = [];
    for (let p = width - 1; p >= 0; p--) {
      const axis = p % dims;
      const filled = p < placed || (!three && index > loopLength);
      codeBoxes.push(el('span', {
        class: `bit code${filled ? ' used' : ' empty'}${p % dims === dims - 1 ? ' pair-start' : ''}`,
        style: `--c: ${colour(axis)}`,
        title: t(`position ${p}`, `место ${p}`),
      }, filled ? String(Math.floor(code / 2 ** p) % 2) : '·'));
    }
    rows.push(el('div', { class: 'bit-row' }, el('span', { class: 'bit-label' }, t('code', 'код')), ...codeBoxes,
      el('span', { class: 'bit-result', 'data-testid': 'riddle-result' }, `= ${code}`)));
    this.bitsBox.replaceChildren(...rows);
  }

  private draw2d(g: CanvasRenderingContext2D, view: Canvas2D): void {
    const order = Math.min(this.bits, 6);
    const n = 2 ** order;
    const path = mortonPath(order);
    const code = this.codeNow();
    drawGrid(g, view, n);
    drawCurve(g, view, path, n * n - 1, COLORS.faint, 1.5);
    if (this.b < n && this.a < n) {
      fillCell(g, view, this.b, this.a, COLORS.cell);
      if (code < n * n) {
        drawCurve(g, view, path, code, COLORS.curve, 2.5);
        const [cx, cy] = mortonDecode2(code);
        outlineCell(g, view, cx, cy, COLORS.curve, true);
      }
    }
  }

  private hover2d(x: number, y: number): string | null {
    const n = 2 ** Math.min(this.bits, 6);
    const cx = Math.floor(x), cy = Math.floor(y);
    if (cx < 0 || cy < 0 || cx >= n || cy >= n) return null;
    const code = mortonPath(Math.min(this.bits, 6)).findIndex(([px, py]) => px === cx && py === cy);
    return `x = ${cx}, y = ${cy}: z = ${code}`;
  }

  /** The 3D picture loaded (zorder/riddle3d.ts): the cube for the operands' bits, at the cursor's step. */
  private open3d(cube: RiddleCube): HTMLElement {
    this.cube = cube;
    cube.build(this.bits);
    this.show();
    return cube.view.element;
  }
}
