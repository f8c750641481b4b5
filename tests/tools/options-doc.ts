/**
 * `npm run docs:options`: writes docs/options.md, every structure's options as
 * its schema declares them (src/core/<structure>/schema.ts). The same tables
 * feed the UI's pickers and the lab; tests/core/options.test.ts fails when this
 * file is out of date.
 */
import { writeFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { acceleratorEntries, acceleratorNames } from '../../src/core/accelerators';
import { schemaRows } from '../../src/core/options';

export function optionsDoc(): string {
  const lines = [
    '# Options of every structure',
    '',
    'Generated from the schemas by `npm run docs:options`; do not edit by hand.',
    'Every factory of `accelerators` (src/core/accelerators.ts) validates its options against these tables:',
    'an unknown key is refused by name (with the nearest name, or the structure it belongs to), `null` or',
    '`undefined` means all defaults, a value of the wrong kind is a TypeError and one out of range a RangeError.',
    '',
  ];
  for (const name of acceleratorNames) {
    const entry = acceleratorEntries[name];
    lines.push(`## ${entry.title.en} (\`accelerators.${name}\`)`, '');
    const rows = schemaRows(entry.schema);
    if (rows.length === 0) { lines.push('No options.', ''); continue; }
    lines.push('| option | type | default | range | meaning |', '|---|---|---|---|---|');
    for (const r of rows) lines.push(`| \`${r.name}\` | ${r.type} | ${r.default} | ${r.range} | ${r.doc.replaceAll('|', '\\|')} |`);
    lines.push('');
  }
  return lines.join('\n');
}

if (process.argv[1] === fileURLToPath(import.meta.url)) {
  writeFileSync('docs/options.md', optionsDoc());
  console.log('Wrote docs/options.md');
}
