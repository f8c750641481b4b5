/**
 * Finds English left in Russian text: the Latin words of a text that are not
 * identifiers. Used by tests/app/ru-strings.test.ts (the label tables) and
 * tests/e2e/classroom.test.ts (the visible text of every page in RU mode).
 *
 * Kept, because the lecture and the code name them so in Russian too: the
 * structures' abbreviations, variables, names of people, files and keys, and
 * the stack's push and pop. Everything else in Latin letters is English that
 * needs a Russian form.
 */
export const ALLOWED = new Set([
  // structures, algorithms and formats
  'BSP', 'BVH', 'SAH', 'kd', 'BIH', 'DDA', 'AABB', 'OBB', 'LBVH', 'VVH', 'kNN', 'BIGMIN', 'LITMAX', 'UB', 'GPU', 'CPU', 'SIMD',
  'BART', 'Hi', 'Z', 'Morton', 'Hilbert', 'float', 'float32', 'float64', 'int', 'fps', 'vEB', 'skip', 'push', 'pop', 'op', 'End',
  'left', 'right', 'mailbox', 'BigInt', 'JavaScript', 'TypeScript', 'WebGL', 'three', 'js', 'GB', 'MB', 'KB', 'ms', 'px', 'Math', 'fround',
  // (left and right: the layout formula "right = left + 1")
  // people, papers and scenes named in the lecture
  'Amanatides', 'Woo', 'Revelles', 'Havran', 'Wald', 'Fuchs', 'Naylor', 'Kedem', 'Bentley', 'Museum', 'Virtual', 'Ray', 'Pentium',
  'Bayer', 'Markl', 'Tropf', 'Herzog', 'Stanford', 'Utah',
  // keys
  'Home', 'Esc', 'Shift', 'Space', 'Enter', 'Tab', 'PgUp', 'PgDn', 'Page', 'Up', 'Down', 'Ctrl', 'Alt',
]);

/** Identifiers: camelCase (tNear, clipL), with digits or underscores (t_split, x0), or one to three letters of a formula (ox, txm). */
function identifier(word: string): boolean {
  return /[a-z][A-Z]/.test(word) || /[\d_]/.test(word) || /^[a-z]{1,3}$/i.test(word) && !/^(the|and|of|to|in|is|it|on|at|by|or|an|as|be|for|not|are|was|has|its|one|two|all|off|per|see|yes|no|new|old)$/i.test(word);
}

/** The English words of `text`: Latin words that are neither allowed nor identifiers (dotted names and paths removed first). */
export function englishWords(text: string): string[] {
  const cleaned = text
    .replace(/\S*[/\\]\S*/g, ' ') // paths and URLs: src/core/kdtree/traverse.ts
    .replace(/\b[\w$]+(\.[\w$]+)+\b/g, ' ') // dotted names: tMax.x, Math.fround
    .replace(/\b[\w$]+\(\)/g, ' '); // calls: stats()
  const words = cleaned.match(/[A-Za-z][A-Za-z0-9_]*/g) ?? [];
  return words.filter((w) => !ALLOWED.has(w) && !identifier(w) && !/^[A-Z]+$/.test(w) && /[a-z]/.test(w));
}
