/** Tiny DOM helpers shared by views: create elements with attributes and children. */
import { choiceName } from './choices';

type Child = Node | string | null | undefined | false;

export function el<K extends keyof HTMLElementTagNameMap>(
  tag: K,
  attrs: Record<string, string | number | boolean | undefined> = {},
  ...children: Child[]
): HTMLElementTagNameMap[K] {
  const node = document.createElement(tag);
  for (const [name, value] of Object.entries(attrs)) {
    if (value === undefined || value === false) continue;
    if (name === 'class') node.className = String(value);
    else if (name === 'text') node.textContent = String(value);
    else node.setAttribute(name, value === true ? '' : String(value));
  }
  for (const child of children) {
    if (child === null || child === undefined || child === false) continue;
    node.append(child);
  }
  return node;
}

/** A number in binary, padded to `bits` digits. */
export function binary(value: number, bits: number): string {
  return value.toString(2).padStart(bits, '0');
}

/** A labelled drop-down (the widgets' scene, build and mesh pickers): calls `onChange` with the chosen value; it shows each value's name (base/choices.ts). */
export function selectField(label: string, values: readonly string[], current: string, onChange: (value: string) => void, testId?: string): HTMLElement {
  const select = el('select', { 'aria-label': label, 'data-testid': testId }, ...values.map((x) => el('option', { value: x, selected: x === current }, choiceName(x))));
  select.addEventListener('change', () => onChange(select.value));
  return el('label', { class: 'operand' }, el('span', {}, label), select);
}
