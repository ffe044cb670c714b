import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { bezierHandlesInto, formatTrack, parseTrack, sampleTrack, segmentSlopesInto, snapAngleInto, snapToStep, trackEdit, type HandleType, type Interpolation, type Keyframe, type Track } from '../../../src/core';
import { prop, uniform } from './helpers';

const { applyEase, copyKeys, deleteKeys, moveKeys, moveTangent, pasteKeys, setHandleType } = trackEdit;

/** Keys on increasing frames (gaps 3…200), values in [−50, 50]. */
const keysArb = (min: number, max: number) =>
  fc.array(fc.tuple(fc.integer({ min: 3, max: 200 }), uniform(-50, 50)), { minLength: min, maxLength: max }).map((list) => {
    let f = 0;
    return list.map(([gap, v], i) => {
      if (i > 0) f += gap;
      return { frame: f, value: Math.round(v * 1e4) / 1e4 };
    });
  });

const track = (keys: readonly { frame: number; value: number }[], mode: Interpolation, extra: Partial<Keyframe<number>> = {}): Track<number> => ({
  keys: keys.map((k) => ({ ...k, interpolation: mode, ...extra })),
});

const slopes = new Float64Array(2);
const handles = new Float64Array(4);

describe('handle types (src/core/key-handles.ts)', () => {
  prop([keysArb(2, 9)])('Auto Clamped never overshoots: every sampled frame lies between the values of the two keys around it', (keys) => {
    const t = track(keys, 'bezier', { handleType: 'auto-clamped' });
    for (let i = 0; i + 1 < keys.length; i++) {
      const lo = Math.min(keys[i].value, keys[i + 1].value);
      const hi = Math.max(keys[i].value, keys[i + 1].value);
      const span = keys[i + 1].frame - keys[i].frame;
      for (let f = keys[i].frame; f <= keys[i + 1].frame; f += span / 24) {
        const v = sampleTrack(t, f);
        expect(v).toBeGreaterThanOrEqual(lo - 1e-9);
        expect(v).toBeLessThanOrEqual(hi + 1e-9);
      }
    }
  });

  it('Auto does overshoot where Auto Clamped does not (a key close after a big rise)', () => {
    const keys = [
      { frame: 0, value: 0 },
      { frame: 100, value: 100 },
      { frame: 110, value: 101 },
      { frame: 200, value: 101 },
    ];
    const auto = track(keys, 'bezier', { handleType: 'auto' });
    const clamped = track(keys, 'bezier', { handleType: 'auto-clamped' });
    let autoMax = -Infinity;
    let clampedMax = -Infinity;
    for (let f = 100; f <= 110; f += 0.25) {
      autoMax = Math.max(autoMax, sampleTrack(auto, f));
      clampedMax = Math.max(clampedMax, sampleTrack(clamped, f));
    }
    expect(autoMax).toBeGreaterThan(101.5);
    expect(clampedMax).toBeLessThanOrEqual(101 + 1e-9);
    // A local extremum gets flat handles: the key at frame 110 (101, then 101) and the ends.
    bezierHandlesInto(handles, clamped, 0);
    expect(handles[1]).toBe(0);
  });

  prop([keysArb(3, 8)])('Vector handles point at the neighbouring keys, a third of the way; two vector keys make a straight segment', (keys) => {
    const t = track(keys, 'bezier', { handleType: 'vector' });
    for (let i = 0; i + 1 < keys.length; i++) {
      bezierHandlesInto(handles, t, i);
      const span = keys[i + 1].frame - keys[i].frame;
      const dv = keys[i + 1].value - keys[i].value;
      expect([handles[0], handles[1]]).toBeVec([span / 3, dv / 3], 1e-9);
      expect([handles[2], handles[3]]).toBeVec([-span / 3, -dv / 3], 1e-9);
      const mid = keys[i].frame + span / 2;
      expect(sampleTrack(t, mid)).toBeVec(keys[i].value + dv / 2, 1e-7);
    }
  });

  it('Auto is the lecture’s Catmull-Rom slope, each handle a third of its segment (what a Bezier key without handles has)', () => {
    const keys = [
      { frame: 0, value: 0 },
      { frame: 30, value: 6 },
      { frame: 90, value: 0 },
    ];
    const auto = track(keys, 'bezier', { handleType: 'auto' });
    bezierHandlesInto(handles, auto, 1);
    // Leaving key 1 (frame 30): slope (0 − 0)/(90 − 0) = 0; arriving at key 2, the end: (0 − 6)/(2·60).
    expect(handles[0]).toBeVec(20);
    expect(handles[1]).toBeVec(0);
    expect([handles[2], handles[3]]).toBeVec([-20, (-(-6 / 120)) * 20]);
    const none = track(keys, 'bezier');
    for (let f = 0; f <= 90; f += 7) expect(sampleTrack(none, f)).toBe(sampleTrack(auto, f));
  });

  // A drag of any handle of an Aligned (or Auto, which becomes Aligned) key leaves the two handles on one line through the key.
  prop([keysArb(3, 6), fc.constantFrom<HandleType>('aligned', 'auto', 'auto-clamped'), fc.array(fc.tuple(fc.nat(), fc.boolean(), uniform(-300, 300), uniform(-80, 80)), { minLength: 1, maxLength: 8 })])(
    'Aligned keeps the two handles collinear (on opposite sides of the key) after any drag',
    (keys, type, drags) => {
      let t: Track<number> = track(keys, 'bezier', { handleType: type });
      for (const [which, out, df, dv] of drags) {
        const i = 1 + (which % (keys.length - 2));
        t = moveTangent(t, i, out ? 'out' : 'in', df, dv) ?? t;
        const k = t.keys[i];
        expect(k.handleType).toBe('aligned');
        const a = k.handleIn!;
        const b = k.handleOut!;
        const scale = Math.max(1, Math.abs(a.frames), Math.abs(b.frames), Math.abs(a.value), Math.abs(b.value));
        expect(Math.abs(a.frames * b.value - a.value * b.frames) / scale).toBeLessThan(0.02);
        expect(a.frames).toBeLessThan(0);
        expect(b.frames).toBeGreaterThan(0);
        expect(Math.sign(a.value) === -Math.sign(b.value) || a.value === 0 || b.value === 0).toBe(true);
      }
    },
  );

  it('dragging a handle of an Auto key makes it Aligned; of a Vector key, Free (the other handle stays where it was)', () => {
    const keys = [
      { frame: 0, value: 0 },
      { frame: 60, value: 10 },
      { frame: 120, value: 0 },
    ];
    const t = moveTangent(track(keys, 'bezier'), 1, 'out', 20, 5)!;
    expect(t.keys[1]).toMatchObject({ handleType: 'aligned', handleOut: { frames: 20, value: 5 }, handleIn: { frames: -20, value: -5 } });
    const v = track(keys, 'bezier', { handleType: 'vector' });
    const moved = moveTangent(v, 1, 'out', 20, 5)!;
    expect(moved.keys[1]).toMatchObject({ handleType: 'free', handleOut: { frames: 20, value: 5 }, handleIn: { frames: -20, value: -3.3333 } });
  });

  it('changing the handle type recomputes the handles at once; a non-Bezier key becomes Bezier', () => {
    const keys = [
      { frame: 0, value: 0 },
      { frame: 60, value: 10 },
      { frame: 120, value: 0 },
    ];
    const lin = track(keys, 'linear');
    const v = setHandleType(lin, 1, 'vector')!;
    expect(v.keys[1]).toEqual({ frame: 60, value: 10, interpolation: 'bezier', handleType: 'vector' });
    const free = setHandleType(v, 1, 'free')!;
    // Free keeps the handles where they were drawn: Vector's, stored.
    expect(free.keys[1].handleIn).toEqual({ frames: -20, value: -3.3333 });
    expect(free.keys[1].handleOut).toEqual({ frames: 20, value: -3.3333 });
    // Aligned turns the in handle onto the out handle's line.
    const aligned = setHandleType(free, 1, 'aligned')!;
    expect(aligned.keys[1].handleIn).toEqual({ frames: -20, value: 3.3333 });
    expect(setHandleType(aligned, 1, 'aligned')).toBeNull();
  });
});

describe('Kochanek–Bartels tangents (closed forms, independent of the code)', () => {
  // Keys at uneven spacing: 0, 40, 100, 130.
  const P = [
    { frame: 0, value: 2 },
    { frame: 40, value: 10 },
    { frame: 100, value: -4 },
    { frame: 130, value: 5 },
  ];
  const tcb = (T: number, C: number, B: number) => track(P, 'tcb', { tension: T, continuity: C, bias: B });
  const chordSlope = (a: number, b: number) => (P[b].value - P[a].value) / (P[b].frame - P[a].frame);

  it('T = C = B = 0 is Catmull-Rom: the slope at key k is (pₖ₊₁ − pₖ₋₁)/(tₖ₊₁ − tₖ₋₁), and the curves agree', () => {
    segmentSlopesInto(slopes, tcb(0, 0, 0), 1);
    expect(slopes[0]).toBeVec(chordSlope(0, 2));
    expect(slopes[1]).toBeVec(chordSlope(1, 3));
    const cr = track(P, 'catmull-rom');
    for (let f = 0; f <= 130; f += 3) expect(sampleTrack(tcb(0, 0, 0), f)).toBeVec(sampleTrack(cr, f), 1e-9);
  });

  it('tension 1 gives zero tangents', () => {
    segmentSlopesInto(slopes, tcb(1, 0.3, -0.4), 1);
    expect([...slopes]).toEqual([0, 0]);
  });

  it('continuity −1 is the textbook corner: each segment takes its own chord at both ends (a straight line at even spacing)', () => {
    // At key 1 (between Δt₋ = 40 and Δt₊ = 60), leaving: 2·(p₂ − p₁)/(Δt₋ + Δt₊); arriving at key 2: 2·(p₂ − p₁)/(60 + 30).
    segmentSlopesInto(slopes, tcb(0, -1, 0), 1);
    expect(slopes[0]).toBeVec((2 * (P[2].value - P[1].value)) / 100);
    expect(slopes[1]).toBeVec((2 * (P[2].value - P[1].value)) / 90);
    const even = track(
      [0, 50, 100, 150].map((frame, i) => ({ frame, value: [2, 10, -4, 5][i] })),
      'tcb',
      { tension: 0, continuity: -1, bias: 0 },
    );
    for (let f = 50; f <= 100; f += 5) expect(sampleTrack(even, f)).toBeVec(10 + ((-14 * (f - 50)) / 50), 1e-9);
  });

  it('bias +1 takes the previous chord on both sides, bias −1 the next one', () => {
    segmentSlopesInto(slopes, tcb(0, 0, 1), 1);
    // Leaving key 1: (1)(2)(1)/2 · (p₁ − p₀) rescaled: 2(p₁ − p₀)/(40 + 60); arriving at key 2: 2(p₂ − p₁)/(60 + 30).
    expect(slopes[0]).toBeVec((2 * (P[1].value - P[0].value)) / 100);
    expect(slopes[1]).toBeVec((2 * (P[2].value - P[1].value)) / 90);
    segmentSlopesInto(slopes, tcb(0, 0, -1), 1);
    expect(slopes[0]).toBeVec((2 * (P[2].value - P[1].value)) / 100);
    expect(slopes[1]).toBeVec((2 * (P[3].value - P[2].value)) / 90);
  });
});

describe('snapping', () => {
  prop([uniform(-100, 100), uniform(-100, 100)])('a handle turned to 15° keeps its length and lands on a multiple of 15°', (dx, dy) => {
    const out = snapAngleInto([0, 0], dx, dy, 15);
    expect(Math.hypot(out[0], out[1])).toBeVec(Math.hypot(dx, dy), 1e-9);
    const deg = (Math.atan2(out[1], out[0]) * 180) / Math.PI;
    if (Math.hypot(dx, dy) > 1e-6) expect(Math.abs(deg / 15 - Math.round(deg / 15))).toBeLessThan(1e-9);
    // The nearest multiple: at most 7.5° away.
    const d0 = (Math.atan2(dy, dx) * 180) / Math.PI;
    expect(Math.abs(((deg - d0 + 540) % 360) - 180)).toBeLessThanOrEqual(7.5 + 1e-9);
  });
  it('values snap to the step with the step’s digits', () => {
    expect(snapToStep(0.34, 0.1)).toBe(0.3);
    expect(snapToStep(117.6, 5)).toBe(120);
    expect(snapToStep(-2.26, 0.25)).toBe(-2.25);
    expect(snapToStep(3.3, 0)).toBe(3.3);
  });
});

/** CSS cubic-bezier(x1, y1, x2, y2) at x, by bisection (a reference of its own). */
function cssBezier(x1: number, y1: number, x2: number, y2: number, x: number): number {
  const b = (p1: number, p2: number, s: number) => 3 * (1 - s) * (1 - s) * s * p1 + 3 * (1 - s) * s * s * p2 + s * s * s;
  let lo = 0;
  let hi = 1;
  for (let k = 0; k < 200; k++) {
    const m = (lo + hi) / 2;
    if (b(x1, x2, m) < x) lo = m;
    else hi = m;
  }
  return b(y1, y2, (lo + hi) / 2);
}

describe('easing presets', () => {
  const keys = [
    { frame: 0, value: 10 },
    { frame: 100, value: 30 },
    { frame: 200, value: 0 },
  ];
  const base = track(keys, 'catmull-rom');
  it('ease in, ease out and ease in-out are Bezier handles: the segment follows CSS’s cubic-bezier curves', () => {
    const cases = [
      ['ease-in', 0.42, 0, 1, 1],
      ['ease-out', 0, 0, 0.58, 1],
      ['ease-in-out', 0.42, 0, 0.58, 1],
    ] as const;
    for (const [preset, x1, y1, x2, y2] of cases) {
      const t = applyEase(base, 0, preset)!;
      expect(t.keys[0].interpolation).toBe('bezier');
      for (const u of [0.1, 0.25, 0.5, 0.8]) expect(sampleTrack(t, 100 * u)).toBeVec(10 + 20 * cssBezier(x1, y1, x2, y2, u), 1e-6);
      // The next segment is as it was.
      for (const f of [120, 150, 190]) expect(sampleTrack(t, f)).toBeVec(sampleTrack(base, f), 1e-3);
    }
  });
  it('linear is the linear interpolation, exactly', () => {
    const t = applyEase(base, 0, 'linear')!;
    expect(t.keys[0].interpolation).toBe('linear');
    for (let f = 0; f <= 100; f += 1) expect(sampleTrack(t, f)).toBe((1 - f / 100) * 10 + (f / 100) * 30);
  });
});

describe('selection edits', () => {
  const keys = [0, 10, 20, 30, 40].map((frame) => ({ frame, value: frame / 10 }));
  const t = track(keys, 'linear');
  it('a selection moves together and stops before a key that stays', () => {
    const m = moveKeys(t, [1, 2], 5, 0.5, 100, -10, 10)!;
    expect(m.keys.map((k) => [k.frame, k.value])).toEqual([
      [0, 0],
      [15, 1.5],
      [25, 2.5],
      [30, 3],
      [40, 4],
    ]);
    // 20 frames on would pass the key at 30: the offset shrinks to 9 (key 2 on frame 29).
    expect(moveKeys(t, [1, 2], 20, 0, 100, -10, 10)!.keys.map((k) => k.frame)).toEqual([0, 19, 29, 30, 40]);
    expect(moveKeys(t, [0], -5, 0, 100, -10, 10)).toBeNull();
  });
  it('deleting keeps at least one key; copy and paste place the keys at the current frame, replacing keys on their frames', () => {
    expect(deleteKeys(t, [0, 1, 2, 3, 4])).toBeNull();
    expect(deleteKeys(t, [1, 3])!.keys.map((k) => k.frame)).toEqual([0, 20, 40]);
    const clip = copyKeys(t, [1, 2], 10);
    expect(clip.map((k) => k.frame)).toEqual([0, 10]);
    const p = pasteKeys(t, clip, 35, 100, 40)!;
    expect(p.keys.map((k) => [k.frame, k.value])).toEqual([
      [0, 0],
      [10, 1],
      [20, 2],
      [30, 3],
      [35, 1],
      [40, 4],
      [45, 2],
    ]);
    expect(pasteKeys(t, clip, 99, 100, 40)!.keys.length).toBe(6); // the second one would fall past the end
    expect(pasteKeys(t, clip, 35, 100, 6)).toBeNull();
  });
});

describe('the track text keeps every key property', () => {
  it('old links parse as before', () => {
    const r = parseTrack('0,25,c;360,-40,h,0.1,0.2;720,60,b,-60,0,100,3', { maxKeys: 40, maxFrame: 7199, min: -180, max: 180 });
    expect('track' in r && r.track.keys).toEqual([
      { frame: 0, value: 25, interpolation: 'catmull-rom' },
      { frame: 360, value: -40, interpolation: 'hermite', tangentIn: 0.1, tangentOut: 0.2 },
      { frame: 720, value: 60, interpolation: 'bezier', handleIn: { frames: -60, value: 0 }, handleOut: { frames: 100, value: 3 } },
    ]);
  });
  const keyArb = fc.record({
    value: fc.integer({ min: -1700, max: 1700 }).map((v) => v / 10),
    interpolation: fc.constantFrom<Interpolation>('step', 'linear', 'catmull-rom', 'tcb', 'hermite', 'bezier'),
    handleType: fc.option(fc.constantFrom<HandleType>('free', 'aligned', 'vector', 'auto', 'auto-clamped'), { nil: undefined }),
    handleIn: fc.option(fc.record({ frames: fc.integer({ min: -500, max: 0 }).map((x) => x / 4), value: fc.integer({ min: -99, max: 99 }) }), { nil: undefined }),
    tcb: fc.tuple(fc.integer({ min: -10, max: 10 }), fc.integer({ min: -10, max: 10 }), fc.integer({ min: -10, max: 10 })),
  });
  prop([fc.array(keyArb, { minLength: 1, maxLength: 10 }), fc.boolean()])('format then parse gives the same track (handle types, handles of non-Bezier keys, TCB)', (list, angle) => {
    const keys: Keyframe<number>[] = list.map((k, i) => {
      let key: Keyframe<number> = { frame: i * 37, value: k.value, interpolation: k.interpolation };
      if (k.interpolation === 'tcb') key = { ...key, tension: k.tcb[0] / 10, continuity: k.tcb[1] / 10, bias: k.tcb[2] / 10 };
      if (k.handleType) key = { ...key, handleType: k.handleType };
      if (k.handleIn) key = { ...key, handleIn: k.handleIn };
      return key;
    });
    const t: Track<number> = angle ? { keys, period: 360 } : { keys };
    const r = parseTrack(formatTrack(t), { maxKeys: 40, maxFrame: 7199, min: -180, max: 180, ...(angle ? { period: 360 } : {}) });
    expect('track' in r && r.track).toEqual(t);
  });
  it('a refusal gives its reason and numbers (for the page’s language)', () => {
    const limits = { maxKeys: 40, maxFrame: 7199, min: -180, max: 180 };
    const r = parseTrack('0,10,l;30,20,l;30,5,c', limits);
    expect('why' in r && r.why).toEqual({ reason: 'same', key: 3, frame: 30 });
    expect('problem' in r && r.problem).toContain('two keys on frame 30');
    const tag = parseTrack('0,10,b,Hq', limits);
    expect('why' in tag && tag.why).toEqual({ reason: 'tag', key: 1, field: 4 });
    const unit = parseTrack('0,10,k,2', limits);
    expect('why' in unit && unit.why).toEqual({ reason: 'unit', key: 1, field: 4 });
  });
});
