/**
 * The page's Content-Security-Policy, one source for the meta tag (written
 * into index.html by the Vite plugin in vite.config.ts) and the dev and
 * preview servers' headers: no inline or eval'd script, workers from this
 * origin only. Styles may be inline: KaTeX sets style attributes on the
 * formulas it renders (style-src cannot run code).
 */
export const CSP_DIRECTIVES: Record<string, string> = {
  'default-src': "'self'",
  'script-src': "'self'",
  'worker-src': "'self'",
  'style-src': "'self' 'unsafe-inline'",
  'img-src': "'self' data: blob:",
  'font-src': "'self' data:",
  'connect-src': "'self'",
  'object-src': "'none'",
  'base-uri': "'none'",
  'form-action': "'none'",
};

/** The policy as a header value; `frameAncestors` adds what only a header can carry. */
export function cspHeader(frameAncestors = false): string {
  const entries = Object.entries(CSP_DIRECTIVES).map(([k, v]) => `${k} ${v}`);
  if (frameAncestors) entries.push("frame-ancestors 'self'");
  return entries.join('; ');
}

/**
 * The two headers that make a page cross-origin isolated (crossOriginIsolated
 * is then true and SharedArrayBuffer may be posted to workers). They have no
 * meta-tag form: a static host must send them itself, or the page runs
 * without shared memory (and says so where it matters).
 */
export const ISOLATION_HEADERS = {
  'Cross-Origin-Opener-Policy': 'same-origin',
  'Cross-Origin-Embedder-Policy': 'require-corp',
} as const;
