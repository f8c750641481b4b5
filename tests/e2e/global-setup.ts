/**
 * Builds the app and serves it with `vite preview` on a free port for the
 * e2e tests; the URL reaches the tests through `inject('baseUrl')`.
 * E2E_OUT_DIR builds somewhere other than dist/, so that two runs side by side
 * do not overwrite each other's build.
 */
import { build, preview } from 'vite';
import type { TestProject } from 'vitest/node';

declare module 'vitest' {
  export interface ProvidedContext { baseUrl: string }
}

export default async function setup(project: TestProject) {
  const outDir = process.env.E2E_OUT_DIR ?? 'dist';
  await build({ logLevel: 'warn', build: { outDir, emptyOutDir: true } });
  const server = await preview({ build: { outDir }, preview: { port: 0, host: '127.0.0.1', strictPort: false }, logLevel: 'warn' });
  const address = server.httpServer.address();
  if (!address || typeof address === 'string') throw new Error('vite preview did not start');
  project.provide('baseUrl', `http://127.0.0.1:${address.port}/`);
  return async () => {
    await new Promise<void>((resolve) => server.httpServer.close(() => resolve()));
  };
}
