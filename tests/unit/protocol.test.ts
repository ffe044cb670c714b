import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { hitScaleFor, MAX_DECK_SCALE, MIN_DECK_SCALE, originAllowed, parseMessage, readyMessage, revealCommand, stateToParams } from '../../src/app/protocol';
import { scoreMessage, tasksMessage } from '../../src/app/task-protocol';
import { HIT_RADIUS_PX } from '../../src/render/theme';
import { prop } from './property';
import { parsePatch, num, points2, vec2 } from '../../src/widgets/schema';

describe('deck message protocol', () => {
  it('understands its messages', () => {
    expect(parseMessage({ type: 'inbetween:next' })).toEqual({ kind: 'next' });
    expect(parseMessage({ type: 'inbetween:prev' })).toEqual({ kind: 'prev' });
    expect(parseMessage({ type: 'inbetween:reset' })).toEqual({ kind: 'reset' });
    expect(parseMessage({ type: 'inbetween:goto', step: 3 })).toEqual({ kind: 'goto', target: 3 });
    expect(parseMessage({ type: 'inbetween:goto', frame: 437 })).toEqual({ kind: 'goto', target: 437 });
    expect(parseMessage({ type: 'inbetween:goto', value: 0.25 })).toEqual({ kind: 'goto', target: 0.25 });
    expect(parseMessage({ type: 'inbetween:getState', requestId: 'a1' })).toEqual({ kind: 'getState', requestId: 'a1' });
    expect(parseMessage({ type: 'inbetween:getState' })).toEqual({ kind: 'getState', requestId: null });
    expect(parseMessage('slide:start')).toEqual({ kind: 'slideStart' });
    expect(parseMessage('slide:stop')).toEqual({ kind: 'slideStop' });
    const set = parseMessage({ type: 'inbetween:setState', state: { t: 0.5 } });
    expect(set?.kind).toBe('setState');
  });
  it('ignores anything else without throwing', () => {
    const junk: unknown[] = [
      null, undefined, 0, 'inbetween:next', '{"type":"inbetween:next"}', [], [{ type: 'inbetween:next' }],
      { type: 'inbetween:jump' }, { type: 7 }, { kind: 'next' }, { type: 'inbetween:goto' },
      { type: 'inbetween:goto', step: '3' }, { type: 'inbetween:goto', step: NaN }, { type: 'inbetween:goto', step: Infinity },
      { type: 'inbetween:setState' }, { type: 'inbetween:setState', state: [1, 2] }, { type: 'inbetween:setState', state: 'x' },
      Object.create({ type: 'inbetween:next' }), new Date(), { type: 'inbetween:getState', requestId: { x: 1 } },
    ];
    for (const j of junk) {
      const m = parseMessage(j);
      if (m?.kind === 'getState') expect(m.requestId).toBeNull();
      else expect(m, JSON.stringify(j) ?? String(j)).toBeNull();
    }
    fc.assert(fc.property(fc.anything(), (x) => {
      parseMessage(x);
    }));
  });
  it('understands the task messages (issue 30) and builds their replies', () => {
    expect(parseMessage({ type: 'inbetween:getTasks', requestId: 7 })).toEqual({ kind: 'getTasks', requestId: 7 });
    expect(parseMessage({ type: 'inbetween:getTasks' })).toEqual({ kind: 'getTasks', requestId: null });
    expect(parseMessage({ type: 'inbetween:check', requestId: 'q' })).toEqual({ kind: 'check', requestId: 'q', task: null });
    expect(parseMessage({ type: 'inbetween:check', task: 'c1' })).toEqual({ kind: 'check', requestId: null, task: 'c1' });
    // A task that is not a string names none; an overlong one is cut (it is only ever compared).
    expect(parseMessage({ type: 'inbetween:check', task: 3, requestId: { x: 1 } })).toEqual({ kind: 'check', requestId: null, task: null });
    expect((parseMessage({ type: 'inbetween:check', task: 'x'.repeat(500) }) as { task: string }).task).toHaveLength(60);
    expect(tasksMessage('hermite', 'r1', [{ id: 'a', title: 'A', extra: 1 } as never])).toEqual({ type: 'inbetween:tasks', id: 'hermite', requestId: 'r1', tasks: [{ id: 'a', title: 'A' }] });
    const score = { task: 'c1', score: 0.6, solved: false, hint: 'G¹, not C¹', shown: false };
    expect(scoreMessage('continuity', score, 'r2')).toEqual({ type: 'inbetween:score', id: 'continuity', requestId: 'r2', ...score });
    // Posted after a check the student made: no requestId at all (not even undefined).
    expect(Object.keys(scoreMessage('continuity', score))).not.toContain('requestId');
    // The replies are not messages a widget acts on (no echo between nested frames).
    expect(parseMessage(scoreMessage('continuity', score))).toBeNull();
    expect(parseMessage(tasksMessage('hermite', null, []))).toBeNull();
  });
  it('keeps "__proto__" a plain key and never pollutes prototypes', () => {
    const m = parseMessage(JSON.parse('{"type":"inbetween:setState","state":{"__proto__":{"polluted":1},"t":"0.5"}}'));
    expect(m?.kind).toBe('setState');
    expect(({} as Record<string, unknown>).polluted).toBeUndefined();
    const params = stateToParams((m as { state: Record<string, unknown> }).state);
    const schema = { t: num(0, { min: 0, max: 1 }) };
    const { patch, problems } = parsePatch(schema, params);
    expect(patch).toEqual({ t: 0.5 });
    expect(problems.join(' ')).toContain('__proto__');
    expect(({} as Record<string, unknown>).polluted).toBeUndefined();
  });
  it('turns state values into the text the schema codec validates', () => {
    const schema = { p: vec2(0, 0), P: points2([[0, 0], [1, 1]], { minCount: 2, maxCount: 5 }), t: num(0, { min: 0, max: 1 }) };
    const ok = parsePatch(schema, stateToParams({ p: [1, 2], P: [[0, 1], [2, 3], [4, 5]], t: 1 }));
    expect(ok.patch).toEqual({ p: [1, 2], P: [[0, 1], [2, 3], [4, 5]], t: 1 });
    const bad = parsePatch(schema, stateToParams({ p: { x: 1 }, t: 7, nope: 1 }));
    expect(bad.patch).toEqual({});
    expect(bad.problems).toHaveLength(3);
  });
  it('restricts origins only when asked, and speaks reveal.js to the deck', () => {
    expect(originAllowed(null, 'https://evil.example')).toBe(true);
    expect(originAllowed('https://deck.example', 'https://deck.example')).toBe(true);
    expect(originAllowed('https://deck.example', 'https://evil.example')).toBe(false);
    expect(JSON.parse(revealCommand('next'))).toEqual({ method: 'next', args: [] });
  });
  it('announces a mounted widget with a plain object that widgets themselves ignore (no echo between nested frames)', () => {
    expect(readyMessage('arm')).toEqual({ type: 'inbetween:ready', id: 'arm' });
    expect(parseMessage(readyMessage('arm'))).toBeNull();
    expect(Object.getPrototypeOf(readyMessage('arm'))).toBe(Object.prototype);
  });
  describe('inbetween:scale (a deck that scales its slides)', () => {
    it('accepts the finite scales a deck can have, as given', () => {
      // reveal.js's default range [0.2, 2], its scale at 800×500 for a 1280×760 deck (0.61), and the limits.
      for (const scale of [MIN_DECK_SCALE, 0.2, 0.61, 1, 1.5, 2, MAX_DECK_SCALE]) {
        expect(parseMessage({ type: 'inbetween:scale', scale })).toEqual({ kind: 'scale', scale });
      }
      expect([MIN_DECK_SCALE, MAX_DECK_SCALE]).toEqual([0.1, 10]);
    });
    it('ignores a scale that is missing, not a number, not finite or out of range', () => {
      const junk: unknown[] = [
        { type: 'inbetween:scale' }, { type: 'inbetween:scale', scale: null }, { type: 'inbetween:scale', scale: '0.6' },
        { type: 'inbetween:scale', scale: [0.6] }, { type: 'inbetween:scale', scale: { value: 0.6 } }, { type: 'inbetween:scale', scale: true },
        { type: 'inbetween:scale', scale: new Number(0.6) }, { type: 'inbetween:scale', scale: 6n },
        { type: 'inbetween:scale', scale: NaN }, { type: 'inbetween:scale', scale: Infinity }, { type: 'inbetween:scale', scale: -Infinity },
        { type: 'inbetween:scale', scale: 0 }, { type: 'inbetween:scale', scale: -0.6 }, { type: 'inbetween:scale', scale: 0.099 },
        { type: 'inbetween:scale', scale: 10.01 }, { type: 'inbetween:scale', scale: Number.MIN_VALUE }, { type: 'inbetween:scale', scale: Number.MAX_VALUE },
        Object.assign(Object.create({ scale: 0.6 }), { type: 'inbetween:scale' }), // inherited, not own
        Object.create({ type: 'inbetween:scale', scale: 0.6 }), [{ type: 'inbetween:scale', scale: 0.6 }], 'inbetween:scale',
        JSON.stringify({ type: 'inbetween:scale', scale: 0.6 }),
      ];
      for (const j of junk) expect(parseMessage(j), String(j)).toBeNull();
    });
    prop([fc.oneof(fc.double(), fc.double({ min: 0.05, max: 11 }))])('takes a double exactly when it is a finite number in range', (scale) => {
      const inRange = Number.isFinite(scale) && scale >= 0.1 && scale <= 10;
      expect(parseMessage({ type: 'inbetween:scale', scale })).toEqual(inRange ? { kind: 'scale', scale } : null);
    });
    it('grows hit targets by the inverse of a downscale, so they keep their radius on screen, and never shrinks them', () => {
      // The on-screen radius is the widget's radius times the deck's scale.
      expect(HIT_RADIUS_PX * hitScaleFor(0.61) * 0.61).toBeVec(HIT_RADIUS_PX);
      expect(hitScaleFor(0.5)).toBe(2);
      expect(hitScaleFor(0.25)).toBe(4);
      expect(hitScaleFor(1)).toBe(1);
      expect(hitScaleFor(2)).toBe(1);
    });
    prop([fc.double({ min: MIN_DECK_SCALE, max: MAX_DECK_SCALE, noNaN: true })])('keeps at least the usual hit radius on screen at every accepted scale', (scale) => {
      const onScreen = HIT_RADIUS_PX * hitScaleFor(scale) * scale;
      if (scale < 1) expect(onScreen).toBeVec(HIT_RADIUS_PX);
      else expect(hitScaleFor(scale)).toBe(1);
    });
  });
});
