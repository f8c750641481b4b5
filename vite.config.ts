import { defineConfig, type Plugin } from 'vite';
import { cspHeader, ISOLATION_HEADERS } from './src/csp';

// The app is a static single-page site: `npm run dev` serves it, `npm run build`
// writes dist/, which the e2e tests serve with `vite preview`.
// The Content-Security-Policy (src/csp.ts) is sent as a header by both servers
// and written into index.html as a meta tag, so a page served by any static
// host keeps it. Vite's dev client needs no inline script, so dev runs under
// the same policy as the build.
// COOP + COEP make the page cross-origin isolated: only then may it share
// memory (SharedArrayBuffer) with its workers, which the frame tracer in tiles
// uses (src/views/kit/tile-pool.ts). Everything the app loads is its own
// (scripts, workers, fonts, styles), so require-corp blocks nothing. A host
// that does not send them gets the same app, posting copies to its workers.
const headers = { 'Content-Security-Policy': cspHeader(true), ...ISOLATION_HEADERS };

function cspMeta(): Plugin {
  return {
    name: 'csp-meta',
    transformIndexHtml: () => [{ tag: 'meta', attrs: { 'http-equiv': 'Content-Security-Policy', content: cspHeader(false) }, injectTo: 'head-prepend' }],
  };
}

export default defineConfig({
  base: './',
  plugins: [cspMeta()],
  build: {
    target: 'es2022',
    chunkSizeWarningLimit: 2000,
    // three.js is one chunk of its own, holding nothing else: only a 3D view imports it
    // (import() in kit/stepped-widget.ts and views/widget.ts), so a 2D page never
    // downloads it. Left to itself the bundler put some of our small shared modules in
    // three.js's chunk, which every page needing them then loaded.
    rolldownOptions: { output: { codeSplitting: { groups: [{ name: 'three', test: /[\\/]node_modules[\\/]three[\\/]/ }] } } },
  },
  server: { host: '127.0.0.1', port: 5173, headers },
  preview: { host: '127.0.0.1', port: 4173, headers },
});
