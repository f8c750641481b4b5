/**
 * The state panel: the current step's variables as a two-column table
 * (tNear, tSplit, the stack, the code so far…).
 *
 * A step changes a few values and seldom the rows, so the table is written in
 * place: each row keeps its elements and only a text that differs is replaced.
 * Making the rows again every step made the browser style and lay out the whole
 * table again, on every step, in a slow browser a few milliseconds each.
 */
import { el } from '../base/dom';

export type StateRow = [label: string, value: string | number];

/** One row of the table and the text nodes a step rewrites. */
interface RowCells { row: HTMLTableRowElement; label: Text; value: Text }

export class StatePanel {
  readonly element: HTMLElement;
  private readonly table: HTMLTableElement;
  private readonly rows: RowCells[] = [];

  constructor(title: string) {
    this.table = el('table', { class: 'state-table' });
    this.element = el('section', { class: 'state-panel', 'data-testid': 'state-panel' },
      el('header', { class: 'panel-title' }, title), this.table);
  }

  show(rows: StateRow[]): void {
    // Rows the table lacks are made once; rows it has beyond `rows` go.
    while (this.rows.length < rows.length) this.rows.push(this.makeRow());
    while (this.rows.length > rows.length) this.rows.pop()!.row.remove();
    rows.forEach(([label, value], i) => {
      const cells = this.rows[i];
      setText(cells.label, label);
      setText(cells.value, String(value));
    });
  }

  private makeRow(): RowCells {
    const label = document.createTextNode(''), value = document.createTextNode('');
    const row = el('tr', {}, el('th', { scope: 'row' }, label), el('td', {}, el('code', {}, value)));
    this.table.append(row);
    return { row, label, value };
  }
}

/** Writes a text node only when its text changes (an equal write still costs the browser a layout). */
function setText(node: Text, text: string): void {
  if (node.data !== text) node.data = text;
}
