// ESLint flat config: typescript-eslint's recommended rules over src, tests, bench.
// The architecture is enforced here: src/core never imports the DOM, three.js, the
// views, the app or src/scenes, so it keeps running in Node and in workers; views
// never import the app; one structure's views never import another's (the
// layers/imports rule, tests/tools/eslint-layers.js). src/core is also compiled
// without the DOM library (src/core/tsconfig.json).
import js from '@eslint/js';
import tseslint from 'typescript-eslint';
import layers from './tests/tools/eslint-layers.js';

export default tseslint.config(
  { ignores: ['dist/', 'node_modules/', 'coverage/', 'test-results/'] },
  js.configs.recommended,
  ...tseslint.configs.recommended,
  {
    languageOptions: {
      globals: {
        window: 'readonly', document: 'readonly', console: 'readonly', performance: 'readonly',
        process: 'readonly', URL: 'readonly', HTMLElement: 'readonly', localStorage: 'readonly',
        requestAnimationFrame: 'readonly', cancelAnimationFrame: 'readonly', setTimeout: 'readonly',
        clearTimeout: 'readonly', setInterval: 'readonly', clearInterval: 'readonly',
      },
    },
    plugins: { layers },
    rules: {
      'layers/imports': 'error',
      '@typescript-eslint/no-unused-vars': ['error', { argsIgnorePattern: '^_', varsIgnorePattern: '^_' }],
      'no-constant-condition': ['error', { checkLoops: false }],
    },
  },
  {
    files: ['src/core/**/*.ts'],
    rules: {
      'no-restricted-imports': ['error', {
        patterns: [
          { group: ['three', 'three/*'], message: 'src/core stays free of three.js (see docs/architecture.md).' },
        ],
      }],
      'no-restricted-globals': ['error', 'window', 'document', 'localStorage', 'HTMLElement', 'requestAnimationFrame',
        'cancelAnimationFrame', 'navigator', 'location', 'Worker', 'HTMLCanvasElement', 'CanvasRenderingContext2D'],
    },
  },
);
