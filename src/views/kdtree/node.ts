/**
 * The 8-byte node, decoded: pick a node of a built tree and read its two
 * words as the lecture's struct KdTreeNode does: flagDimAndOffset (bit 31 the
 * leaf flag, bits 2..30 the offset, bits 0..1 the axis) and the float32 split
 * (sign, exponent, mantissa), with the bytes as they lie in the ArrayBuffer.
 */
import { KdScene2, isLeaf, leftChild, leafPrimitives, splitAxis } from '../../core/kdtree';
import { el } from '../base/dom';
import { t } from '../base/i18n';
import { defineWidget, type Widget, type WidgetContext } from '../widget';
import { decodeKdTree } from './model';
import { scene2 } from './scenes';

export const kdNodeWidget = defineWidget({
  name: 'kd-node',
  title: { en: 'The 8-byte node, bit by bit', ru: '8-байтовый узел побитно' },
  has3d: false,
  schema: { node: { kind: 'int', default: 0, min: 0, max: 100000 } },
  create(values, ctx) {
    return new KdNodeWidget(values.node, ctx);
  },
});

class KdNodeWidget implements Widget {
  readonly element: HTMLElement;
  private readonly out = el('div', { class: 'node-bits', 'data-testid': 'kd-node-bits' });
  private readonly kd: KdScene2;

  constructor(node: number, private readonly ctx: WidgetContext) {
    const ex = scene2('lecture', 0, 0, 'median');
    this.kd = new KdScene2({ boxes: ex.boxes! }, ex.options);
    const nodes = decodeKdTree(this.kd.tree);
    const select = el('select', { 'aria-label': t('node', 'узел'), 'data-testid': 'kd-node-select' },
      ...nodes.map((n) => el('option', { value: n.index, selected: n.index === Math.min(node, nodes.length - 1) }, `#${n.index} ${n.path || t('root', 'корень')}${n.leaf ? t(' (leaf)', ' (лист)') : ''}`)));
    select.addEventListener('change', () => this.show(Number(select.value)));
    this.element = el('div', { class: 'widget kd-node', 'data-widget': 'kd-node' },
      el('p', { class: 'widget-lead' }, t('The tree of the lecture\'s worked example, as it lies in memory. Pick a node:', 'Дерево из примера лекции, как оно лежит в памяти. Выберите узел:')),
      el('label', { class: 'operand' }, el('span', {}, t('node', 'узел')), select),
      this.out);
    this.show(Math.min(node, nodes.length - 1));
  }

  dispose(): void {}

  private show(node: number): void {
    const tree = this.kd.tree;
    const bytes = new Uint8Array(tree.buffer, node * 8, 8);
    const word = tree.flags[node * tree.wordsPerNode];
    const view = new DataView(tree.buffer, node * 8 + 4, 4);
    const splitBits = view.getUint32(0, true);
    const leaf = isLeaf(tree, node);
    const bit = (value: number, i: number) => (value >>> i) & 1;
    const cells = (value: number, from: number, to: number, cls: string) => {
      const out: HTMLElement[] = [];
      for (let i = from; i >= to; i--) out.push(el('span', { class: `bit ${cls}`, title: `bit ${i}` }, String(bit(value, i))));
      return out;
    };
    const meaning = leaf
      ? t(`leaf: bits 2..30 = ${(word >>> 2) & 0x1fffffff}, its index in the leaf table; primitives ${JSON.stringify(leafPrimitives(tree, node))}`,
        `лист: биты 2..30 = ${(word >>> 2) & 0x1fffffff}, номер в таблице листьев; примитивы ${JSON.stringify(leafPrimitives(tree, node))}`)
      : t(`inner node: split on ${'xyz'[splitAxis(tree, node)]}, left child #${leftChild(tree, node)}, right child #${leftChild(tree, node) + 1} (right = left + 1, no second pointer)`,
        `внутренний узел: разбиение по ${'xyz'[splitAxis(tree, node)]}, левый потомок #${leftChild(tree, node)}, правый #${leftChild(tree, node) + 1} (right = left + 1, второй указатель не нужен)`);
    const sign = splitBits >>> 31, exponent = (splitBits >>> 23) & 0xff, mantissa = splitBits & 0x7fffff;
    this.out.replaceChildren(
      el('div', { class: 'bit-row' }, el('span', { class: 'bit-label' }, t('bytes', 'байты')),
        ...Array.from(bytes, (b, i) => el('code', { class: `byte${i < 4 ? ' w0' : ' w1'}` }, b.toString(16).padStart(2, '0')))),
      el('h4', {}, 'flagDimAndOffset'),
      el('div', { class: 'bit-row wrap' },
        ...cells(word, 31, 31, 'flag'), ...cells(word, 30, 2, 'offset'), ...cells(word, 1, 0, 'axis')),
      el('p', { class: 'legend' },
        el('span', { class: 'flag' }, t(`bit 31 leaf flag = ${bit(word, 31)}`, `бит 31 флаг листа = ${bit(word, 31)}`)), ' · ',
        el('span', { class: 'offset' }, t(`bits 2..30 offset = ${(word >>> 2) & 0x1fffffff}`, `биты 2..30 смещение = ${(word >>> 2) & 0x1fffffff}`)), ' · ',
        el('span', { class: 'axis' }, t(`bits 0..1 axis = ${word & 3}`, `биты 0..1 ось = ${word & 3}`))),
      el('p', { 'data-testid': 'kd-node-meaning' }, meaning),
      el('h4', {}, t('splitCoordinates (float32)', 'splitCoordinates (float32)')),
      el('div', { class: 'bit-row wrap' }, ...cells(splitBits, 31, 31, 'flag'), ...cells(splitBits, 30, 23, 'offset'), ...cells(splitBits, 22, 0, 'axis')),
      el('p', { class: 'legend' }, leaf
        ? t('unused in a leaf (0)', 'в листе не используется (0)')
        : t(`sign ${sign}, exponent ${exponent} (2^${exponent - 127}), mantissa ${mantissa}: ${view.getFloat32(0, true)}`,
          `знак ${sign}, порядок ${exponent} (2^${exponent - 127}), мантисса ${mantissa}: ${view.getFloat32(0, true)}`)));
    this.ctx.onState?.({ node });
  }
}
