import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { HELLO, STATE, WidgetSync, channelName, isSyncName, newSenderId, parseSyncMessage, type SyncChannel, type SyncScheduler, type SyncTarget } from '../../src/app/sync';
import { int, num, parsePatch, serializeState, vec2, type StateOf } from '../../src/widgets/schema';
import { seededRandom } from '../../src/core/random';
import { prop } from './property';

/**
 * The window sync (src/app/sync.ts) between fake windows: a fake BroadcastChannel bus that delivers, like
 * the real one, to every other channel of the same name (not to the sender) once the test drains it, and a
 * fake animation-frame scheduler. Each window's widget is a small state with the real schema codec.
 */
const schema = {
  p0: vec2(-4, -1.5, { min: -50, max: 50 }),
  t: num(0.35, { min: 0, max: 1 }),
  step: int(0, 0, 6),
};
type State = StateOf<typeof schema>;

class Bus {
  readonly log: Array<{ from: FakeChannel; data: unknown }> = [];
  private readonly channels = new Set<FakeChannel>();
  private queue: Array<{ from: FakeChannel; data: unknown }> = [];
  open(name: string): FakeChannel {
    const ch = new FakeChannel(this, name);
    this.channels.add(ch);
    return ch;
  }
  post(from: FakeChannel, data: unknown): void {
    // The real channel delivers a structured clone.
    const entry = { from, data: structuredClone(data) };
    this.log.push(entry);
    this.queue.push(entry);
  }
  remove(ch: FakeChannel): void {
    this.channels.delete(ch);
  }
  /** Deliver every queued message (and what they cause) until the bus is quiet; returns how many. */
  drain(limit = 1000): number {
    let n = 0;
    while (this.queue.length) {
      if (++n > limit) throw new Error('the bus never goes quiet (an echo loop)');
      const { from, data } = this.queue.shift()!;
      for (const ch of this.channels) if (ch !== from && ch.name === from.name) ch.deliver(data);
    }
    return n;
  }
}

class FakeChannel implements SyncChannel {
  private readonly listeners = new Set<(e: { data: unknown }) => void>();
  closed = false;
  constructor(
    private readonly bus: Bus,
    readonly name: string,
  ) {}
  postMessage(message: unknown): void {
    if (this.closed) throw new Error('InvalidStateError: posting on a closed channel');
    this.bus.post(this, message);
  }
  addEventListener(_: 'message', fn: (e: { data: unknown }) => void): void {
    this.listeners.add(fn);
  }
  removeEventListener(_: 'message', fn: (e: { data: unknown }) => void): void {
    this.listeners.delete(fn);
  }
  close(): void {
    this.closed = true;
    this.bus.remove(this);
  }
  deliver(data: unknown): void {
    for (const fn of this.listeners) fn({ data });
  }
}

/** Animation frames on demand. */
class Frames implements SyncScheduler {
  pending: Array<() => void> = [];
  schedule(fn: () => void): void {
    this.pending.push(fn);
  }
  run(): void {
    const due = this.pending;
    this.pending = [];
    for (const fn of due) fn();
  }
}

/** A widget like the real ones: a store whose changes are reported synchronously, the real schema codec. */
class FakeWidget implements SyncTarget {
  state: State;
  changes = 0;
  private readonly listeners = new Set<(e: 'mounted' | 'changed') => void>();
  constructor(
    readonly id: string,
    initial: Partial<State> = {},
  ) {
    this.state = { p0: [-4, -1.5], t: 0.35, step: 0, ...initial };
  }
  syncParams() {
    return serializeState(schema, this.state);
  }
  applySyncParams(params: ReadonlyMap<string, string>): void {
    this.set(parsePatch(schema, params).patch);
  }
  observe(fn: (e: 'mounted' | 'changed') => void) {
    this.listeners.add(fn);
    return () => this.listeners.delete(fn);
  }
  /** A drag, a step, a frame: the widget's own change. */
  set(patch: Partial<State>): void {
    this.state = { ...this.state, ...patch };
    this.changes++;
    for (const fn of this.listeners) fn('changed');
  }
}

const random = seededRandom(7);
function windowWith(bus: Bus, frames: Frames, widget: FakeWidget, name = 'lecture') {
  const sync = new WidgetSync(widget, bus.open(channelName(name)), frames, newSenderId(random));
  return { widget, sync };
}

/** Let the windows talk until they are quiet: deliver messages, run the frames they schedule. */
function settle(bus: Bus, frames: Frames): void {
  for (let i = 0; i < 20; i++) {
    bus.drain();
    if (frames.pending.length === 0) return;
    frames.run();
  }
  throw new Error('the windows never go quiet');
}

const stateMessages = (bus: Bus) => bus.log.filter((e) => (e.data as { type: string }).type === STATE);

describe('window sync: messages', () => {
  it('accepts the two known shapes', () => {
    expect(parseSyncMessage({ type: HELLO, from: 'abcdefgh12345678', id: 'hermite' })).toEqual({ type: HELLO, from: 'abcdefgh12345678', id: 'hermite' });
    expect(parseSyncMessage({ type: STATE, from: 'abcdefgh12345678', id: 'arm', fields: [['step', '3', 4, 'abcdefgh12345678'], ['S', '1,2', 0, '']] })).toEqual({
      type: STATE,
      from: 'abcdefgh12345678',
      id: 'arm',
      fields: [['step', '3', 4, 'abcdefgh12345678'], ['S', '1,2', 0, '']],
      to: null,
    });
    expect(parseSyncMessage({ type: STATE, from: 'abcdefgh12345678', id: 'arm', fields: [], to: '12345678abcdefgh' })?.type).toBe(STATE);
  });

  it('ignores anything else without throwing', () => {
    const from = 'abcdefgh12345678';
    const junk: unknown[] = [
      null, undefined, 0, 'inbetween:sync-hello', [], [{ type: HELLO, from, id: 'x' }], new Map(), new Date(),
      { type: HELLO, id: 'hermite' }, { type: HELLO, from, id: '' }, { type: HELLO, from: 'short', id: 'hermite' },
      { type: HELLO, from: 'ABCDEFGH12345678', id: 'hermite' }, { type: HELLO, from, id: 7 }, { type: HELLO, from, id: 'x'.repeat(65) },
      { type: 'inbetween:sync-bye', from, id: 'hermite' }, { type: STATE, from, id: 'hermite' },
      { type: STATE, from, id: 'hermite', fields: { t: '0.5' } }, { type: STATE, from, id: 'hermite', fields: [['t', '0.5']] },
      { type: STATE, from, id: 'hermite', fields: [['t', 0.5, 1, from]] }, { type: STATE, from, id: 'hermite', fields: [['', '1', 1, from]] },
      { type: STATE, from, id: 'hermite', fields: [['t', '0.5', -1, from]] }, { type: STATE, from, id: 'hermite', fields: [['t', '0.5', 1.5, from]] },
      { type: STATE, from, id: 'hermite', fields: [['t', '0.5', 2 ** 60, from]] }, { type: STATE, from, id: 'hermite', fields: [['t', '0.5', NaN, from]] },
      { type: STATE, from, id: 'hermite', fields: [['t', '0.5', 1, 'Nobody!']] }, { type: STATE, from, id: 'hermite', fields: [['t', '0.5', 1, from, 'x']] },
      { type: STATE, from, id: 'hermite', fields: [['t', 'x'.repeat(100_001), 1, from]] },
      { type: STATE, from, id: 'hermite', fields: Array.from({ length: 65 }, (_, i) => [`f${i}`, '1', 1, from]) },
      { type: STATE, from, id: 'hermite', fields: [], to: 42 }, { type: STATE, from, id: 'hermite', fields: [], to: 'nobody' },
      Object.create({ type: HELLO, from, id: 'hermite' }),
    ];
    for (const j of junk) expect(parseSyncMessage(j), JSON.stringify(j)?.slice(0, 80)).toBeNull();
  });

  prop([fc.anything()])('parsing arbitrary values never throws, and what it accepts has the known shape', (x) => {
    const m = parseSyncMessage(x);
    if (m === null) return;
    expect([HELLO, STATE]).toContain(m.type);
    if (m.type === STATE) for (const f of m.fields) expect(f.map((v) => typeof v)).toEqual(['string', 'string', 'number', 'string']);
  });
  prop([fc.string(), fc.string(), fc.nat(), fc.constantFrom('', 'abcdefgh12345678')])('every well-formed field is accepted as it was sent', (k, v, clock, origin) => {
    const m = parseSyncMessage({ type: STATE, from: 'abcdefgh12345678', id: 'w', fields: [[k, v, clock, origin]] });
    if (k.length === 0 || k.length > 64) expect(m).toBeNull();
    else expect(m).toEqual({ type: STATE, from: 'abcdefgh12345678', id: 'w', fields: [[k, v, clock, origin]], to: null });
  });

  it('validates sync names like other parameters', () => {
    for (const ok of ['lecture', 'deck', 'room-101', 'a.b_c', 'x'.repeat(40)]) expect(isSyncName(ok), ok).toBe(true);
    for (const bad of [null, '', 'x'.repeat(41), 'two words', '<script>', 'ł', 'a/b', 'a:b']) expect(isSyncName(bad), String(bad)).toBe(false);
    expect(channelName('deck')).toBe('inbetween-sync:deck');
  });

  it('gives every window its own sender id', () => {
    const ids = new Set(Array.from({ length: 200 }, () => newSenderId()));
    expect(ids.size).toBe(200);
    for (const id of ids) expect(parseSyncMessage({ type: HELLO, from: id, id: 'w' })).not.toBeNull();
  });
});

describe('window sync: windows', () => {
  it('a change in one window shows in the other after one frame, and is not sent back', () => {
    const bus = new Bus();
    const frames = new Frames();
    const a = windowWith(bus, frames, new FakeWidget('hermite'));
    const b = windowWith(bus, frames, new FakeWidget('hermite'));
    settle(bus, frames); // the hellos, each answered
    const before = bus.log.length;

    a.widget.set({ p0: [-2, 1.25] });
    expect(b.widget.state.p0).toEqual([-4, -1.5]); // not before the frame
    frames.run();
    bus.drain();
    expect(b.widget.state.p0).toEqual([-2, 1.25]);
    // B applied it without scheduling a message of its own: nothing goes back to A.
    expect(frames.pending).toEqual([]);
    settle(bus, frames);
    expect(bus.log.length - before).toBe(1);
    expect(a.sync.stats).toMatchObject({ sent: 1, applied: 0 });
    expect(b.sync.stats).toMatchObject({ sent: 0, applied: 1 });
  });

  it('a later change in the receiving window sends only what changed there, never the field it was shown', () => {
    const bus = new Bus();
    const frames = new Frames();
    const a = windowWith(bus, frames, new FakeWidget('hermite'));
    const b = windowWith(bus, frames, new FakeWidget('hermite'));
    settle(bus, frames);
    a.widget.set({ p0: [1, 2] });
    settle(bus, frames);
    b.widget.set({ t: 0.8 });
    settle(bus, frames);
    const last = stateMessages(bus).at(-1)!.data as { fields: unknown[][] };
    expect(last.fields.map((f) => f.slice(0, 2))).toEqual([['t', '0.8']]);
    expect(a.widget.state).toEqual({ p0: [1, 2], t: 0.8, step: 0 });
    expect(b.widget.state).toEqual(a.widget.state);
    expect(a.sync.stats.applied).toBe(1);
  });

  it('coalesces a drag to one message per frame, with the latest position', () => {
    const bus = new Bus();
    const frames = new Frames();
    const a = windowWith(bus, frames, new FakeWidget('hermite'));
    const b = windowWith(bus, frames, new FakeWidget('hermite'));
    settle(bus, frames);
    const before = stateMessages(bus).length;
    for (let frame = 1; frame <= 3; frame++) {
      for (let move = 1; move <= 5; move++) a.widget.set({ p0: [frame, move] });
      frames.run();
      bus.drain();
      expect(b.widget.state.p0).toEqual([frame, 5]);
    }
    expect(stateMessages(bus).length - before).toBe(3);
    expect(frames.pending).toEqual([]);
  });

  it('steps and playback frames follow; two windows changing different fields at once keep both', () => {
    const bus = new Bus();
    const frames = new Frames();
    const a = windowWith(bus, frames, new FakeWidget('arm'));
    const b = windowWith(bus, frames, new FakeWidget('arm'));
    settle(bus, frames);
    a.widget.set({ step: 3 });
    b.widget.set({ t: 0.5 });
    settle(bus, frames);
    expect(a.widget.state).toEqual({ p0: [-4, -1.5], t: 0.5, step: 3 });
    expect(b.widget.state).toEqual(a.widget.state);
    // Playback: t every frame in A, B follows frame by frame.
    for (let i = 1; i <= 10; i++) {
      a.widget.set({ t: i / 10 });
      frames.run();
      bus.drain();
      expect(b.widget.state.t).toBe(i / 10);
    }
    expect(b.sync.stats.sent).toBe(1); // its own t change only
  });

  it('a window that opens later receives the current state; the others are not disturbed', () => {
    const bus = new Bus();
    const frames = new Frames();
    const a = windowWith(bus, frames, new FakeWidget('hermite'));
    const b = windowWith(bus, frames, new FakeWidget('hermite'));
    settle(bus, frames);
    a.widget.set({ p0: [3, 3], step: 2 });
    settle(bus, frames);
    const changesA = a.widget.changes;
    const changesB = b.widget.changes;
    // Opens with other values in its link: the running lecture wins.
    const c = windowWith(bus, frames, new FakeWidget('hermite', { t: 0.9 }));
    settle(bus, frames);
    expect(c.widget.state).toEqual({ p0: [3, 3], t: 0.35, step: 2 });
    expect(a.widget.changes).toBe(changesA);
    expect(b.widget.changes).toBe(changesB);
    expect(c.sync.stats.sent).toBe(0);
    // Replies are addressed to C: A and B ignore each other's.
    expect(a.sync.stats.applied + b.sync.stats.applied).toBe(1);
  });

  it('ignores its own messages, other widgets and other sync names', () => {
    const bus = new Bus();
    const frames = new Frames();
    const a = windowWith(bus, frames, new FakeWidget('hermite'));
    const other = windowWith(bus, frames, new FakeWidget('bezier'));
    const elsewhere = windowWith(bus, frames, new FakeWidget('hermite'), 'room-2');
    settle(bus, frames);
    a.widget.set({ t: 0.7 });
    settle(bus, frames);
    expect(other.widget.state.t).toBe(0.35);
    expect(elsewhere.widget.state.t).toBe(0.35);
    // A message carrying A's own sender id (a second channel in A's window) changes nothing in A.
    const spoof = bus.open(channelName('lecture'));
    spoof.postMessage({ type: STATE, from: a.sync.sender, id: 'hermite', fields: [['t', '0.1', 99, 'spoof000spoof000']] });
    bus.drain();
    expect(a.widget.state.t).toBe(0.7);
    // A reply addressed to another window is not for A, however new.
    spoof.postMessage({ type: STATE, from: 'spoof000spoof000', id: 'hermite', fields: [['t', '0.1', 99, 'spoof000spoof000']], to: other.sync.sender });
    bus.drain();
    expect(a.widget.state.t).toBe(0.7);
    spoof.postMessage({ type: STATE, from: 'spoof000spoof000', id: 'hermite', fields: [['t', '0.1', 99, 'spoof000spoof000']], to: a.sync.sender });
    bus.drain();
    expect(a.widget.state.t).toBe(0.1);
  });

  it('a message is checked by the schema: refused values are dropped, the rest applied, nothing echoed', () => {
    const bus = new Bus();
    const frames = new Frames();
    const a = windowWith(bus, frames, new FakeWidget('hermite'));
    settle(bus, frames);
    const peer = bus.open(channelName('lecture'));
    const v = (k: string, text: string) => [k, text, 5, 'peer0000peer0000'];
    peer.postMessage({ type: STATE, from: 'peer0000peer0000', id: 'hermite', fields: [v('p0', 'NaN,1'), v('t', '7'), v('step', '4'), v('__proto__', '1'), v('zoom', '2')] });
    settle(bus, frames);
    expect(a.widget.state).toEqual({ p0: [-4, -1.5], t: 0.35, step: 4 });
    expect(({} as Record<string, unknown>).polluted).toBeUndefined();
    expect(a.sync.stats.sent).toBe(0);
  });

  it('closing one window leaves the others in sync', () => {
    const bus = new Bus();
    const frames = new Frames();
    const a = windowWith(bus, frames, new FakeWidget('hermite'));
    const b = windowWith(bus, frames, new FakeWidget('hermite'));
    const c = windowWith(bus, frames, new FakeWidget('hermite'));
    settle(bus, frames);
    b.sync.close();
    a.widget.set({ t: 0.2 });
    settle(bus, frames);
    expect(c.widget.state.t).toBe(0.2);
    expect(b.widget.state.t).toBe(0.35);
    c.widget.set({ step: 5 });
    settle(bus, frames);
    expect(a.widget.state.step).toBe(5);
    // The closed one neither sends nor schedules.
    b.widget.set({ t: 0.4 });
    expect(frames.pending).toEqual([]);
    settle(bus, frames);
    expect(a.widget.state.t).toBe(0.2);
  });

  prop([fc.array(fc.tuple(fc.integer({ min: 0, max: 2 }), fc.integer({ min: 0, max: 2 }), fc.integer({ min: 0, max: 100 }), fc.boolean()), { minLength: 1, maxLength: 30 })])(
    'random changes in random windows, also to one field at once: every window ends identical and the bus goes quiet',
    (changes) => {
      const bus = new Bus();
      const frames = new Frames();
      const ws = [0, 1, 2].map(() => windowWith(bus, frames, new FakeWidget('hermite')));
      settle(bus, frames);
      for (const [who, field, value, frameAfter] of changes) {
        const w = ws[who].widget;
        if (field === 0) w.set({ p0: [value / 10, (50 - value) / 10] });
        else if (field === 1) w.set({ t: value / 100 });
        else w.set({ step: value % 7 });
        if (frameAfter) {
          frames.run();
          bus.drain();
        }
      }
      settle(bus, frames);
      expect(ws[1].widget.state).toEqual(ws[0].widget.state);
      expect(ws[2].widget.state).toEqual(ws[0].widget.state);
      // Quiet: nothing more happens however long one waits.
      const n = bus.log.length;
      frames.run();
      bus.drain();
      expect(bus.log.length).toBe(n);
    },
  );
});
