/**
 * The layers of docs/architecture.md as one ESLint rule, `layers/imports`,
 * which resolves each relative import against the importing file and refuses:
 * - src/core importing src/views, src/app or src/scenes (which pulls in three.js);
 * - src/views importing src/app (imports run only downwards);
 * - one structure's views importing another structure's folder
 *   (src/views/grid may use src/views/base and src/views/panels, never src/views/kdtree).
 * tests/core/layers.test.ts proves that each refusal fires on a sample file.
 */
import path from 'node:path';

/** The folders of src/views that every structure may share. */
const SHARED_VIEWS = new Set(['base', 'panels', 'kit']);

function where(file) {
  const rel = path.relative(process.cwd(), file).split(path.sep).join('/');
  const parts = rel.split('/');
  if (parts[0] !== 'src') return null;
  return { layer: parts[1], room: parts.length > 3 ? parts[2] : null };
}

export function refusal(fromFile, source) {
  if (!source.startsWith('.')) return null;
  const from = where(fromFile);
  const to = where(path.resolve(path.dirname(fromFile), source));
  if (!from || !to) return null;
  if (from.layer === 'core' && ['views', 'app', 'scenes'].includes(to.layer)) {
    return `src/core imports nothing from src/${to.layer}: the core runs in Node and workers without the DOM or three.js (docs/architecture.md)`;
  }
  if (from.layer === 'views' && to.layer === 'app') {
    return 'src/views never imports src/app: imports run only downwards (app -> views -> core)';
  }
  if (from.layer === 'views' && to.layer === 'views' && from.room && to.room && from.room !== to.room
    && !SHARED_VIEWS.has(from.room) && !SHARED_VIEWS.has(to.room)) {
    return `src/views/${from.room} imports src/views/${to.room}: a structure's views use the shared kit (src/views/base, src/views/panels), never another structure's folder`;
  }
  return null;
}

const importsRule = {
  meta: { type: 'problem', docs: { description: 'imports run only downwards; structure views are siblings' }, schema: [] },
  create(context) {
    const check = (node) => {
      if (!node.source || typeof node.source.value !== 'string') return;
      const message = refusal(context.filename, node.source.value);
      if (message) context.report({ node: node.source, message });
    };
    return { ImportDeclaration: check, ExportNamedDeclaration: check, ExportAllDeclaration: check, ImportExpression: check };
  },
};

export default { rules: { imports: importsRule } };
