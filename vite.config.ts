import { defineConfig, type Plugin } from 'vite';
import { cspHeader } from './src/csp';

// The app is a static single-page site: `npm run dev` serves it, `npm run build`
// writes dist/, which the e2e tests serve with `vite preview`.
// The Content-Security-Policy (src/csp.ts) is sent as a header by both servers
// and written into index.html as a meta tag, so a page served by any static
// host keeps it. Vite's dev client needs no inline script, so dev runs under
// the same policy as the build.
const headers = { 'Content-Security-Policy': cspHeader(true) };

function cspMeta(): Plugin {
  return {
    name: 'csp-meta',
    transformIndexHtml: () => [{ tag: 'meta', attrs: { 'http-equiv': 'Content-Security-Policy', content: cspHeader(false) }, injectTo: 'head-prepend' }],
  };
}

export default defineConfig({
  base: './',
  plugins: [cspMeta()],
  build: { target: 'es2022', chunkSizeWarningLimit: 2000 },
  server: { host: '127.0.0.1', port: 5173, headers },
  preview: { host: '127.0.0.1', port: 4173, headers },
});
