/**
 * The address bar as the app's state store: global parameters (embed, theme, test) and, per widget,
 * its fields — unprefixed in embed mode, `<id>.<field>` on the lecture page.
 */
/** Parameters of the page itself, never a widget's (embed mode keeps them when it rewrites the address). */
export const PAGE_PARAMS: ReadonlySet<string> = new Set(['embed', 'theme', 'test', 'lang', 'present', 'origin', 'sync', 'print', 'scheme', 'autoplay', 'inject', 'task', 'check', 'tasks']);

/**
 * A `sync` name (src/app/sync.ts): letters, digits, `-`, `_`, `.`; at most 40 characters (it names a
 * BroadcastChannel). Here rather than in sync.ts, which loads only when a page asks for it.
 */
export function isSyncName(name: string | null): boolean {
  return name !== null && /^[A-Za-z0-9._-]{1,40}$/.test(name);
}

export function readParam(key: string): string | null {
  return new URLSearchParams(window.location.search).get(key);
}

/** Replace the parameters of one widget (those starting with prefix) without adding history entries. */
export function writeWidgetParams(prefix: string, pairs: ReadonlyArray<readonly [string, string]>): void {
  const url = new URL(window.location.href);
  const params = url.searchParams;
  for (const key of [...params.keys()]) {
    if (prefix ? key.startsWith(prefix) : !PAGE_PARAMS.has(key)) params.delete(key);
  }
  for (const [k, v] of pairs) params.set(prefix + k, v);
  const next = `${url.pathname}?${params.toString().replace(/%2C/g, ',').replace(/%3B/g, ';')}${url.hash}`;
  if (next !== `${window.location.pathname}${window.location.search}${window.location.hash}`) {
    window.history.replaceState(window.history.state, '', next);
  }
}

/** The names of the address's parameters. */
export function paramNames(): string[] {
  return [...new URLSearchParams(window.location.search).keys()];
}

/** The standalone (iframe) link of a widget configuration, keeping the theme. */
export function embedUrl(id: string, pairs: ReadonlyArray<readonly [string, string]>): string {
  const url = new URL(window.location.href);
  const theme = url.searchParams.get('theme');
  const params = new URLSearchParams();
  params.set('embed', id);
  if (theme) params.set('theme', theme);
  const scheme = url.searchParams.get('scheme');
  if (scheme) params.set('scheme', scheme);
  // Windows in sync stay in sync through a copied link (a malformed name is dropped, as it is ignored).
  const sync = url.searchParams.get('sync');
  if (sync !== null && isSyncName(sync)) params.set('sync', sync);
  // Task mode's link is an answer handed in: it opens the same task again (src/app/task-mode.ts).
  for (const key of ['task', 'check']) {
    const value = url.searchParams.get(key);
    if (value !== null && url.searchParams.get('embed') === id) params.set(key, value);
  }
  for (const [k, v] of pairs) params.set(k, v);
  url.search = params.toString().replace(/%2C/g, ',').replace(/%3B/g, ';');
  url.hash = '';
  return url.toString();
}
