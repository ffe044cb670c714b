/**
 * Windows in sync (`?sync=<name>`): the same widget opened in several windows of one origin — a projector
 * window and the lecturer's laptop, reveal.js's speaker view next to the deck — shares its state over a
 * `BroadcastChannel` named after `<name>`. A drag, a step or a frame of playback in one window shows in the
 * others within a frame; a window that opens later asks for the current state and a peer answers.
 *
 * Messages (plain objects on the channel `inbetween-sync:<name>`):
 *   { type: 'inbetween:sync-hello', from, id }              a window mounted widget `id`: who has its state?
 *   { type: 'inbetween:sync-state', from, id, fields, to? }  fields: [[field, text, clock, origin], …]
 * `from` is the sending window's random id (its own messages are ignored); `to` addresses a hello's reply.
 * The text is URL parameter text and goes through the widget's schema codec exactly like a link or a deck's
 * setState: a message is never trusted. A change carries only the fields that changed since the sender's
 * last message (a reply: all of them), so two people changing different fields at once keep both.
 *
 * Every field has a version (a Lamport clock and the window that made it): a field is applied only when
 * its version is newer than the one shown, so windows that change the same field at the same moment still
 * end identical (the higher version wins everywhere). A window's fields from its own link are weaker than
 * any running window's: a late joiner takes the lecture's state.
 *
 * No echo: a window remembers the text of every field as last sent or applied, and applying a remote state
 * updates that memory (changes reported while applying are not even scheduled), so what arrives is never
 * sent back. Pure logic with injected channel and scheduler (unit-tested in tests/unit/sync.test.ts).
 */

import { isSyncName } from './url';

export { isSyncName };

/** A window's sender id (from `newSenderId`). */
const SENDER_ID = /^[a-z0-9]{8,32}$/;
/** Bounds on a message, far above any widget's state (a keyframe track is a few hundred characters). */
const MAX_FIELDS = 64;
const MAX_KEY = 64;
const MAX_TEXT = 100_000;
const MAX_WIDGET_ID = 64;

export const HELLO = 'inbetween:sync-hello';
export const STATE = 'inbetween:sync-state';

/** One field in a state message: its parameter text and its version (clock, origin window; origin '' = a link's). */
export type SyncField = readonly [key: string, text: string, clock: number, origin: string];

export type SyncMessage =
  | { readonly type: typeof HELLO; readonly from: string; readonly id: string }
  | { readonly type: typeof STATE; readonly from: string; readonly id: string; readonly fields: readonly SyncField[]; readonly to: string | null };

/** The BroadcastChannel's name for a sync name. */
export function channelName(name: string): string {
  return `inbetween-sync:${name}`;
}

/**
 * A random id for one window's sync. Math.random, never the widgets' seeded random: in test mode every
 * window would draw the same id and ignore the others as its own.
 */
export function newSenderId(random: () => number = Math.random): string {
  let id = '';
  while (id.length < 16) id += Math.floor(random() * 36).toString(36);
  return id;
}

function isPlainObject(x: unknown): x is Record<string, unknown> {
  if (x === null || typeof x !== 'object' || Array.isArray(x)) return false;
  const proto = Object.getPrototypeOf(x);
  return proto === Object.prototype || proto === null;
}

const own = (o: object, k: string) => Object.prototype.hasOwnProperty.call(o, k);

function parseField(entry: unknown): SyncField | null {
  if (!Array.isArray(entry) || entry.length !== 4) return null;
  const [k, v, clock, origin] = entry as unknown[];
  if (typeof k !== 'string' || k.length === 0 || k.length > MAX_KEY || typeof v !== 'string' || v.length > MAX_TEXT) return null;
  if (typeof clock !== 'number' || !Number.isSafeInteger(clock) || clock < 0) return null;
  if (typeof origin !== 'string' || (origin !== '' && !SENDER_ID.test(origin))) return null;
  return [k, v, clock, origin];
}

/** A message of one of the two known shapes, or null for anything else (never throws). */
export function parseSyncMessage(data: unknown): SyncMessage | null {
  if (!isPlainObject(data) || !own(data, 'type') || !own(data, 'from') || !own(data, 'id')) return null;
  const { type, from, id } = data;
  if (typeof from !== 'string' || !SENDER_ID.test(from)) return null;
  if (typeof id !== 'string' || id.length === 0 || id.length > MAX_WIDGET_ID) return null;
  if (type === HELLO) return { type: HELLO, from, id };
  if (type !== STATE) return null;
  const to = own(data, 'to') ? data.to : null;
  if (to !== null && (typeof to !== 'string' || !SENDER_ID.test(to))) return null;
  const raw = own(data, 'fields') ? data.fields : undefined;
  if (!Array.isArray(raw) || raw.length > MAX_FIELDS) return null;
  const fields: SyncField[] = [];
  for (const entry of raw) {
    const f = parseField(entry);
    if (!f) return null;
    fields.push(f);
  }
  return { type: STATE, from, id, fields, to };
}

/** A field's version: the Lamport clock of the change and the window that made it. */
interface Version {
  readonly clock: number;
  readonly origin: string;
}
/** What a window's own link gave it: weaker than anything a running window sends. */
const FROM_LINK: Version = { clock: -1, origin: '' };
/** A link's value a running window has shown (answering a hello): still weaker than any change. */
const SHOWN: Version = { clock: 0, origin: '' };
const newer = (a: Version, b: Version) => a.clock > b.clock || (a.clock === b.clock && a.origin > b.origin);

/** What the sync needs of a widget's host (WidgetHost implements it). */
export interface SyncTarget {
  readonly id: string;
  /** The widget's state as URL parameter text, or null while it is not mounted. */
  syncParams(): ReadonlyArray<readonly [string, string]> | null;
  /** Apply fields given as parameter text, validated by the widget's schema; refused ones are dropped. */
  applySyncParams(params: ReadonlyMap<string, string>): void;
  /** Called after every mount and whenever the widget reports a change; returns the unsubscribe. */
  observe(listener: (event: 'mounted' | 'changed') => void): () => void;
}

/** The part of BroadcastChannel the sync uses (a fake in the unit tests). */
export interface SyncChannel {
  postMessage(message: unknown): void;
  addEventListener(type: 'message', listener: (e: { readonly data: unknown }) => void): void;
  removeEventListener(type: 'message', listener: (e: { readonly data: unknown }) => void): void;
  close(): void;
}

export interface SyncScheduler {
  /** Run `fn` once soon: on the next animation frame (requestAnimationFrame) or a fallback timer. */
  schedule(fn: () => void): void;
}

/** Counts for the tests (the echo check: a window that was only shown a change sends nothing). */
export interface SyncStats {
  /** State messages sent because of a change here. */
  sent: number;
  /** Replies to a hello. */
  replies: number;
  /** State messages that changed something here. */
  applied: number;
  /** Messages received (own widget id, not own). */
  received: number;
}

/**
 * One widget's sync in one window: broadcasts its changes (at most one message per scheduled flush, i.e. per
 * animation frame while dragging or playing), applies its peers' newer fields, answers hellos.
 */
export class WidgetSync {
  readonly sender: string;
  readonly stats: SyncStats = { sent: 0, replies: 0, applied: 0, received: 0 };
  /** Every field's text as last sent or applied here: what the peers are known to show. */
  private readonly shared = new Map<string, string>();
  private readonly versions = new Map<string, Version>();
  private clock = 0;
  private applying = false;
  private flushPending = false;
  private closed = false;
  private readonly unobserve: () => void;
  private readonly onMessage = (e: { readonly data: unknown }) => this.receive(e.data);

  constructor(
    private readonly target: SyncTarget,
    private readonly channel: SyncChannel,
    private readonly scheduler: SyncScheduler,
    sender: string = newSenderId(),
  ) {
    this.sender = sender;
    channel.addEventListener('message', this.onMessage);
    this.unobserve = target.observe((event) => (event === 'mounted' ? this.mounted() : this.changed()));
    if (target.syncParams()) this.mounted();
  }

  /** The widget (re)mounted: what it shows now is the baseline; ask the peers for the current state. */
  private mounted(): void {
    if (this.closed) return;
    this.shared.clear();
    for (const [k, v] of this.target.syncParams() ?? []) {
      this.shared.set(k, v);
      if (!this.versions.has(k)) this.versions.set(k, FROM_LINK);
    }
    this.channel.postMessage({ type: HELLO, from: this.sender, id: this.target.id });
  }

  private changed(): void {
    // A change the widget reports while a remote state is applied is that state: it is not sent back.
    if (this.applying || this.flushPending || this.closed) return;
    this.flushPending = true;
    this.scheduler.schedule(() => this.flush());
  }

  /** Send the fields whose text differs from what the peers were last told, as one new version. */
  flush(): void {
    this.flushPending = false;
    if (this.closed) return;
    const now = this.target.syncParams();
    if (!now) return;
    const fields: SyncField[] = [];
    for (const [k, v] of now) {
      if (this.shared.get(k) === v) continue;
      if (fields.length === 0) this.clock++;
      fields.push([k, v, this.clock, this.sender]);
      this.shared.set(k, v);
      this.versions.set(k, { clock: this.clock, origin: this.sender });
    }
    if (fields.length === 0) return;
    this.stats.sent++;
    this.channel.postMessage({ type: STATE, from: this.sender, id: this.target.id, fields });
  }

  private receive(data: unknown): void {
    if (this.closed) return;
    const m = parseSyncMessage(data);
    if (!m || m.id !== this.target.id || m.from === this.sender) return;
    this.stats.received++;
    const now = this.target.syncParams();
    if (!now) return;
    if (m.type === HELLO) this.reply(m.from, now);
    else if (m.to === null || m.to === this.sender) this.apply(m.fields, now);
  }

  /** Answer a hello with every field and its version (a link's values, now shown to a peer, outrank the joiner's). */
  private reply(to: string, now: ReadonlyArray<readonly [string, string]>): void {
    this.stats.replies++;
    const fields: SyncField[] = now.map(([k, v]) => {
      let version = this.versions.get(k) ?? FROM_LINK;
      if (!newer(version, FROM_LINK)) this.versions.set(k, (version = SHOWN));
      return [k, v, version.clock, version.origin];
    });
    this.channel.postMessage({ type: STATE, from: this.sender, id: this.target.id, fields, to });
  }

  private apply(fields: readonly SyncField[], now: ReadonlyArray<readonly [string, string]>): void {
    const current = new Map(now);
    const patch = new Map<string, string>();
    for (const [k, v, clock, origin] of fields) {
      if (!current.has(k)) continue;
      this.clock = Math.max(this.clock, clock);
      const version = { clock, origin };
      if (!newer(version, this.versions.get(k) ?? FROM_LINK)) continue;
      this.versions.set(k, version);
      if (current.get(k) !== v) patch.set(k, v);
    }
    if (patch.size === 0) return;
    this.applying = true;
    try {
      this.target.applySyncParams(patch);
    } finally {
      this.applying = false;
    }
    this.stats.applied++;
    // The applied fields as this window now shows them (the schema may have refused one): known to the
    // peers, so not sent back. Other fields keep their memory: a local change not yet sent still goes out.
    const after = new Map(this.target.syncParams() ?? []);
    for (const k of patch.keys()) {
      const v = after.get(k);
      if (v !== undefined) this.shared.set(k, v);
    }
  }

  close(): void {
    if (this.closed) return;
    this.closed = true;
    this.unobserve();
    this.channel.removeEventListener('message', this.onMessage);
    this.channel.close();
  }
}

/**
 * The browser's scheduler: the next animation frame, or a timer when frames do not come (a window in the
 * background, an iframe the browser throttles), whichever is first.
 */
export function frameScheduler(win: Window = window, fallbackMs = 100): SyncScheduler {
  return {
    schedule(fn) {
      let done = false;
      const run = () => {
        if (done) return;
        done = true;
        win.cancelAnimationFrame(frame);
        win.clearTimeout(timer);
        fn();
      };
      const frame = win.requestAnimationFrame(run);
      const timer = win.setTimeout(run, fallbackMs);
    },
  };
}

/**
 * Sync a widget host with its peers named by `?sync=` (null when the name is missing or malformed — the
 * host's notice reports the latter — or the browser has no BroadcastChannel).
 */
export function startSync(target: SyncTarget, name: string | null, win: Window & typeof globalThis = window): WidgetSync | null {
  if (name === null || !isSyncName(name) || typeof win.BroadcastChannel !== 'function') return null;
  // The channel closes with its document: a window that closes simply stops answering.
  return new WidgetSync(target, new win.BroadcastChannel(channelName(name)), frameScheduler(win));
}
