/**
 * Adding a configuration: a structure of the lab, then one field per option
 * of its schema (an enum is a drop-down, a number a number field with its
 * range, a boolean a drop-down of true and false), each with the schema's own
 * words as its tooltip (`doc`, or `docRu` when the page speaks Russian). Nothing is typed per structure here: a new option in
 * a schema is a new field.
 */
import { el } from '../base/dom';
import { lang, t } from '../base/i18n';
import { LAB_STRUCTURES, LAB_STRUCTURE_NAMES, normalizeConfig, optionSpecs, type LabConfig } from '../../core/measure/configs';
import type { OptionSpec } from '../../core/options';

/** An option's meaning in the page's language: the schema's `docRu` in Russian, its `doc` where no Russian is written. */
export function optionDoc(spec: OptionSpec): string {
  return lang() === 'ru' && spec.docRu ? spec.docRu : spec.doc;
}

export class ConfigEditor {
  readonly element: HTMLElement;
  private readonly fields: HTMLElement;
  private readonly error: HTMLElement;
  private readonly note: HTMLElement;
  private readonly structure: HTMLSelectElement;
  private inputs: { name: string; spec: OptionSpec; input: HTMLInputElement | HTMLSelectElement }[] = [];

  constructor(private readonly onAdd: (config: LabConfig) => void) {
    this.structure = el('select', { 'aria-label': t('structure', 'структура'), 'data-testid': 'lab-structure' },
      ...LAB_STRUCTURE_NAMES.map((name) => el('option', { value: name }, `${name} — ${LAB_STRUCTURES[name].title[lang()]}`)));
    this.structure.value = LAB_STRUCTURE_NAMES.includes('bvh') ? 'bvh' : LAB_STRUCTURE_NAMES[0];
    this.structure.addEventListener('change', () => this.renderFields());
    this.fields = el('div', { class: 'lab-fields', 'data-testid': 'lab-option-fields' });
    this.error = el('p', { class: 'field-error', role: 'alert', 'data-testid': 'lab-config-error' });
    this.note = el('p', { class: 'muted lab-note', 'data-testid': 'lab-triangle-test-note' });
    const add = el('button', { type: 'button', class: 'button', 'data-testid': 'lab-add' }, t('Add this configuration', 'Добавить конфигурацию'));
    add.addEventListener('click', () => this.add());
    this.element = el('div', { class: 'lab-editor' },
      el('label', { class: 'operand' }, el('span', {}, t('Structure', 'Структура')), this.structure),
      this.fields, add, this.note, this.error);
    this.renderFields();
  }

  private renderFields(): void {
    const name = this.structure.value;
    this.inputs = [];
    const fields = optionSpecs(name).map(([option, spec]) => {
      let input: HTMLInputElement | HTMLSelectElement;
      const testId = `lab-option-${option}`;
      // A choice among a few values (an enum, a flag, or an integer such as the BVH's width: 2 or 4) is a list, not a box.
      if (spec.type === 'enum' || spec.type === 'boolean' || (spec.type === 'integer' && spec.values)) {
        const values = spec.type === 'enum' ? spec.values.map(String) : spec.type === 'integer' ? spec.values!.map(String) : ['false', 'true'];
        input = el('select', { 'aria-label': option, 'data-testid': testId },
          ...values.map((v) => el('option', { value: v, selected: v === String(spec.default) }, v === String(spec.default) ? `${v} ${t('(default)', '(по умолчанию)')}` : v)));
      } else {
        const defaultText = lang() === 'ru' ? (spec.defaultTextRu ?? spec.defaultText) : spec.defaultText;
        const placeholder = spec.default === undefined ? (defaultText ?? t('from the scene', 'по сцене')) : String(spec.default);
        input = el('input', {
          type: 'number', 'aria-label': option, 'data-testid': testId, placeholder,
          min: spec.min === -Infinity ? undefined : spec.min, max: spec.max === Infinity ? undefined : spec.max,
          step: spec.type === 'integer' ? 1 : 'any',
        });
      }
      this.inputs.push({ name: option, spec, input });
      const range = spec.type === 'integer' && spec.values ? ` [${spec.values.join(' | ')}]` : spec.type === 'integer' || spec.type === 'number' ? ` [${spec.min} .. ${spec.max === Infinity ? '∞' : spec.max}]` : '';
      // The schema says what each option means in both languages (one table for code, docs and UI); the field names are the API's own.
      return el('label', { class: 'operand lab-field', title: optionDoc(spec) + range, 'data-option': option }, el('span', {}, el('code', {}, option)), input);
    });
    this.fields.replaceChildren(...fields);
    const hasTest = optionSpecs(name).some(([option]) => option === 'triangleTest');
    this.note.textContent = hasTest
      ? t('triangleTest: choose watertight or fast (Möller–Trumbore) here.', 'triangleTest: здесь выбирается водонепроницаемый или быстрый (Мёллер–Трумбор) тест.')
      : t(`${name} has no triangleTest option yet: it always runs the watertight test.`, `У ${name} пока нет параметра triangleTest: всегда работает водонепроницаемый тест.`);
    this.error.textContent = '';
  }

  private add(): void {
    const options: Record<string, string | number | boolean> = {};
    for (const { name, spec, input } of this.inputs) {
      const raw = input.value.trim();
      if (raw === '') continue;
      if (spec.type === 'boolean') options[name] = raw === 'true';
      else if (spec.type === 'enum') options[name] = raw;
      else options[name] = Number(raw);
    }
    try {
      const config = normalizeConfig({ structure: this.structure.value, options });
      this.error.textContent = '';
      this.onAdd(config);
    } catch (error) {
      this.error.textContent = (error as Error).message;
    }
  }
}
