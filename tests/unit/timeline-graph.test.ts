import { describe, expect, it } from 'vitest';
import { GRAPH_REACH, LaneScale, laneRange, pickNearest } from '../../src/ui/graph-editor';
import { niceRange, trackEdit, type HandleType, type Keyframe, type Track } from '../../src/core';
import { History } from '../../src/ui/history';
import { Store } from '../../src/ui/store';
import { adjacentKeyFrame, advancePlayhead, frameStatus, frameSummary } from '../../src/ui/timeline';
import { prop, uniform } from './core/helpers';
import fc from 'fast-check';

describe('timeline (src/ui/timeline.ts)', () => {
  it('says the slide’s numbers: 1800 frames, 6 keys, 1794 generated, in both languages', () => {
    expect(frameSummary('en', 1800, 6)).toBe('1800 frames, 6 keys, 1794 generated');
    expect(frameSummary('pl', 1800, 6)).toBe('1800 klatek, 6 kluczowych, 1794 wygenerowanych');
  });
  it('the counter names an inbetween frame and a key frame by its number among the keys', () => {
    const keys = [0, 360, 720, 1080, 1440, 1799];
    expect(frameStatus('en', 437, 1800, keys)).toBe('frame 437 / 1800 — inbetween');
    expect(frameStatus('en', 720, 1800, keys)).toBe('frame 720 / 1800 — key 3');
    expect(frameStatus('pl', 0, 1800, keys)).toBe('klatka 0 / 1800 — kluczowa 1');
  });
  it('playback moves fps × speed frames per second; the last frame lasts a frame; looping wraps, else it ends', () => {
    expect(advancePlayhead(100, 1 / 60, 30, 1, 1800, true)).toEqual({ position: 100.5, ended: false });
    expect(advancePlayhead(100, 1, 30, 4, 1800, true).position).toBeVec(220);
    expect(advancePlayhead(1799.2, 1 / 60, 30, 1, 1800, false)).toEqual({ position: 1799.7, ended: false });
    expect(advancePlayhead(1799.7, 1 / 60, 30, 1, 1800, false)).toEqual({ position: 1799, ended: true });
    expect(advancePlayhead(1799.7, 1 / 60, 30, 1, 1800, true).position).toBeVec(0.2);
    // Exactly at the end of the last frame: frame 1800 does not exist.
    expect(advancePlayhead(1799.5, 1 / 60, 30, 1, 1800, false)).toEqual({ position: 1799, ended: true });
    expect(advancePlayhead(1799.5, 1 / 60, 30, 1, 1800, true)).toEqual({ position: 0, ended: false });
  });
  prop([uniform(0, 1799.99), uniform(0, 0.1), fc.constantFrom(0.25, 0.5, 1, 2, 4), fc.boolean()])('the playhead always stays on the animation’s frames', (p, dt, speed, loop) => {
    const r = advancePlayhead(p, dt, 30, speed, 1800, loop);
    expect(r.position).toBeGreaterThanOrEqual(0);
    expect(r.position).toBeLessThan(1800);
  });
  it('the deck’s next and previous go from key frame to key frame', () => {
    const keys = [0, 360, 720];
    expect(adjacentKeyFrame(keys, 437, 1)).toBe(720);
    expect(adjacentKeyFrame(keys, 437, -1)).toBe(360);
    expect(adjacentKeyFrame(keys, 360, -1)).toBe(0);
    expect(adjacentKeyFrame(keys, 720, 1)).toBeNull();
  });
});

describe('graph editor (src/ui/graph-editor.ts)', () => {
  prop([uniform(-200, 200), uniform(0, 300), uniform(0.5, 40)])('a lane’s range holds the data, is at least minSpan wide and is the plots’ rule (niceRange)', (lo, span, minSpan) => {
    const [a, b] = laneRange(lo, lo + span, minSpan);
    expect(a).toBeLessThanOrEqual(lo);
    expect(b).toBeGreaterThanOrEqual(lo + span);
    expect(b - a).toBeGreaterThanOrEqual(minSpan - 1e-9);
    if (span >= minSpan) expect([a, b]).toEqual(niceRange(lo, lo + span));
  });
  it('a flat or empty channel still gets a readable range', () => {
    const [c, d] = laneRange(NaN, NaN, 30);
    expect(c).toBeLessThanOrEqual(-15);
    expect(d).toBeGreaterThanOrEqual(15);
    const [a, b] = laneRange(5, 5, 1);
    expect(b - a).toBeGreaterThanOrEqual(1);
  });
  it('a coarse pointer reaches 44 × 44 px around a target, a mouse 28 px across; the nearer target wins, a key on a tie', () => {
    expect(2 * GRAPH_REACH.coarse).toBeGreaterThanOrEqual(44);
    // A key at (100, 50) and a tangent handle at (130, 50), 30 px apart: their 44 px squares overlap.
    const xs = [100, 130];
    const ys = [50, 50];
    const isKey = [1, 0];
    expect(pickNearest(xs, ys, 2, 121, 71, GRAPH_REACH.coarse, true, isKey)).toBe(1); // the corner of the handle's square
    expect(pickNearest(xs, ys, 2, 112, 50, GRAPH_REACH.coarse, true, isKey)).toBe(0);
    expect(pickNearest(xs, ys, 2, 118, 50, GRAPH_REACH.coarse, true, isKey)).toBe(1);
    expect(pickNearest(xs, ys, 2, 115, 50, GRAPH_REACH.coarse, true, isKey)).toBe(0); // a tie: the key
    expect(pickNearest(xs, ys, 2, 100, 73, GRAPH_REACH.coarse, true, isKey)).toBe(-1);
    // A mouse: within 14 px only.
    expect(pickNearest(xs, ys, 2, 121, 71, GRAPH_REACH.fine, false, isKey)).toBe(-1);
    expect(pickNearest(xs, ys, 2, 100, 63, GRAPH_REACH.fine, false, isKey)).toBe(0);
  });
  prop([uniform(0, 1799), uniform(-50, 50)])('pixels and (frame, value) map back and forth', (frame, value) => {
    const s = new LaneScale();
    s.width = 420;
    s.height = 96;
    s.frames = 1800;
    s.lo = -60;
    s.hi = 60;
    expect(s.frameAt(s.x(frame))).toBeVec(frame, 1e-9);
    expect(s.valueAt(s.y(value))).toBeVec(value, 1e-9);
    // Later frames further right, larger values higher up.
    expect(s.x(frame + 1)).toBeGreaterThan(s.x(frame));
    expect(s.y(value + 1)).toBeLessThan(s.y(value));
    // Zoomed to frames 300 … 420: the same mapping over the window.
    s.t0 = 300;
    s.t1 = 420;
    expect(s.x(300)).toBeVec(44);
    expect(s.x(420)).toBeVec(420 - 12);
    expect(s.frameAt(s.x(frame))).toBeVec(frame, 1e-9);
  });
});

describe('graph editor edits and the undo history', () => {
  type S = { sx: Track<number>; alpha: Track<number> };
  const start = (): S => ({
    sx: { keys: [0, 360, 720, 1080].map((frame, i) => ({ frame, value: [-3.5, -3.8, -3.1, -3.8][i], interpolation: 'bezier' as const })) },
    alpha: { keys: [0, 360, 720, 1080].map((frame, i) => ({ frame, value: [40, 110, 5, 115][i], interpolation: 'catmull-rom' as const })), period: 360 },
  });
  const TYPES: HandleType[] = ['free', 'aligned', 'vector', 'auto', 'auto-clamped'];
  const edit = fc.record({ op: fc.constantFrom('move', 'moveMany', 'type', 'tangent', 'delete', 'paste', 'ease'), ch: fc.constantFrom<'sx' | 'alpha'>('sx', 'alpha'), i: fc.nat(), j: fc.nat(), x: fc.integer({ min: -400, max: 400 }), y: fc.integer({ min: -100, max: 100 }) });
  prop([fc.array(edit, { minLength: 1, maxLength: 25 })])('N random edits (moves, type changes, deletions, pastes), then N undos give back the start state exactly', (edits) => {
    const store = new Store<S>(start());
    const history = new History();
    history.attach(store as never);
    const initial = JSON.stringify(store.state);
    let made = 0;
    for (const e of edits) {
      const t = store.state[e.ch];
      const n = t.keys.length;
      const i = e.i % n;
      const [min, max] = e.ch === 'sx' ? [-20, 20] : [-180, 180];
      let next: Track<number> | null = null;
      if (e.op === 'move') next = trackEdit.moveKey(t, i, t.keys[i].frame + e.x, t.keys[i].value + e.y / 10, 1800, min, max);
      else if (e.op === 'moveMany') next = trackEdit.moveKeys(t, [i, (i + 1) % n].sort((a, b) => a - b), e.x, e.y / 10, 1800, min, max);
      else if (e.op === 'type') next = trackEdit.setHandleType(t, i, TYPES[e.j % TYPES.length]);
      else if (e.op === 'tangent') next = trackEdit.moveTangent(t, i, e.j % 2 ? 'in' : 'out', e.x / 4, e.y / 10);
      else if (e.op === 'delete') next = trackEdit.deleteKeys(t, [i]);
      else if (e.op === 'paste') next = trackEdit.pasteKeys(t, trackEdit.copyKeys(t, [i], t.keys[i].frame) as Keyframe<number>[], Math.abs(e.x) + 1, 1800, 40);
      else next = trackEdit.applyEase(t, i, (['linear', 'ease-in', 'ease-out', 'ease-in-out'] as const)[e.j % 4]);
      if (!next) continue;
      const before = store.state[e.ch];
      store.set({ [e.ch]: next } as Partial<S>);
      if (store.state[e.ch] !== before) made++;
    }
    expect(history.depth).toBe(made);
    for (let k = 0; k < made; k++) expect(history.undo()).toBe(true);
    expect(JSON.stringify(store.state)).toBe(initial);
    expect(store.state).toEqual(start());
  });
});
