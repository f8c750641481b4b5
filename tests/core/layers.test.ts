/**
 * The layers are enforced by the linter and the compiler, and these tests prove
 * that each rule fires: a sample file that breaks it is refused, and the same
 * import from an allowed place passes.
 */
import { describe, expect, it } from 'vitest';
import { ESLint } from 'eslint';
import ts from 'typescript';
import { mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { join, resolve } from 'node:path';
import { tmpdir } from 'node:os';

const eslint = new ESLint({ cwd: resolve(import.meta.dirname, '../..') });

async function layerErrors(filePath: string, code: string): Promise<string[]> {
  const [result] = await eslint.lintText(code, { filePath });
  return result.messages.filter((m) => m.ruleId === 'layers/imports' || m.ruleId === 'no-restricted-imports' || m.ruleId === 'no-restricted-globals').map((m) => m.message);
}

describe('ESLint: imports run only downwards, structure views are siblings', () => {
  it('core never imports the views, the app, src/scenes or three.js', async () => {
    expect(await layerErrors('src/core/bvh/sample.ts', "import { x } from '../../views/base/dom';\nexport const y = x;\n")).toHaveLength(1);
    expect(await layerErrors('src/core/sample.ts', "import { x } from '../app/main';\nexport const y = x;\n")).toHaveLength(1);
    expect((await layerErrors('src/core/bvh/sample.ts', "import { teapot } from '../../scenes/meshes';\nexport const y = teapot;\n"))[0]).toMatch(/src\/scenes/);
    expect(await layerErrors('src/core/sample.ts', "import * as THREE from 'three';\nexport const y = THREE;\n")).toHaveLength(1);
    // src/core/scenes is the core's own room: allowed.
    expect(await layerErrors('src/core/bvh/sample.ts', "import { randomSoup } from '../scenes/soup';\nexport const y = randomSoup;\n")).toEqual([]);
  });

  it('core uses no DOM global, requestAnimationFrame included', async () => {
    expect(await layerErrors('src/core/sample.ts', 'export const y = requestAnimationFrame;\n')).toHaveLength(1);
    expect(await layerErrors('src/core/sample.ts', 'export const y = document.title;\n')).toHaveLength(1);
  });

  it('views never import the app', async () => {
    expect(await layerErrors('src/views/grid/sample.ts', "import { x } from '../../app/router';\nexport const y = x;\n")).toHaveLength(1);
  });

  it("one structure's views never import another's; the shared kit is open to all", async () => {
    const errors = await layerErrors('src/views/octree/sample.ts', "import { x } from '../grid/scenes';\nexport const y = x;\n");
    expect(errors[0]).toMatch(/src\/views\/octree imports src\/views\/grid/);
    expect(await layerErrors('src/views/octree/sample.ts', "import { x } from '../base/draw2d';\nimport { y } from '../panels/stepper';\nexport const z = [x, y];\n")).toEqual([]);
    expect(await layerErrors('src/views/octree/sample.ts', "import { x } from './traversal';\nexport const y = x;\n")).toEqual([]);
  });
});

describe('the compiler: src/core is built without the DOM library', () => {
  it('a DOM global in core code is a type error under src/core/tsconfig.json', () => {
    const root = resolve(import.meta.dirname, '../..');
    const config = ts.getParsedCommandLineOfConfigFile(join(root, 'src/core/tsconfig.json'), {}, { ...ts.sys, onUnRecoverableConfigFileDiagnostic: () => {} })!;
    const dir = mkdtempSync(join(tmpdir(), 'core-probe-'));
    try {
      const probe = join(dir, 'probe.ts');
      writeFileSync(probe, 'export const title: string = document.title;\nexport const now: number = performance.now();\n');
      const program = ts.createProgram([probe, join(root, 'src/core/env.d.ts')], { ...config.options, noEmit: true });
      const messages = ts.getPreEmitDiagnostics(program).map((d) => ts.flattenDiagnosticMessageText(d.messageText, '\n'));
      expect(messages).toEqual([expect.stringMatching(/Cannot find name 'document'/)]);
    } finally {
      rmSync(dir, { recursive: true, force: true });
    }
  });
});
