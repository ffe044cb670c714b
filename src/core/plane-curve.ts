/**
 * A plane curve typed as text (the parametric widget): x(t), y(t) and the ends of the interval, each in the
 * small language of expression.ts, checked together (the interval's order depends on both ends).
 */
import { expressionToTex, parseExpression, type ExpressionError } from './expression';

export type PlaneCurveField = 'x' | 'y' | 'from' | 'to';
export type PlaneCurveTexts = Readonly<Record<PlaneCurveField, string>>;

/** Why a field does not read: a parse error, an end beyond ±maxEnd, ends out of order, an interval over maxSpan. */
export type PlaneCurveProblem = { readonly code: 'expression'; readonly error: ExpressionError } | { readonly code: 'range' | 'order' | 'span' };

export interface PlaneCurve {
  readonly fx: (t: number) => number;
  readonly fy: (t: number) => number;
  readonly from: number;
  readonly to: number;
  readonly texX: string;
  readonly texY: string;
}

export interface PlaneCurveLimits {
  /** The ends must lie within ±maxEnd … */
  readonly maxEnd: number;
  /** … and at most maxSpan apart. */
  readonly maxSpan: number;
}

export type PlaneCurveReading = { readonly curve: PlaneCurve; readonly problems?: undefined } | { readonly curve?: undefined; readonly problems: Partial<Record<PlaneCurveField, PlaneCurveProblem>> };

/** An end of the interval: a constant expression's value, or why it is not one. */
function readEnd(text: string, maxEnd: number): number | PlaneCurveProblem {
  const r = parseExpression(text, { variable: null });
  if (!r.ok) return { code: 'expression', error: r.error };
  const v = r.evaluate(0);
  return Number.isFinite(v) && Math.abs(v) <= maxEnd ? v : { code: 'range' };
}

/** The curve of the four texts, or a problem per field that does not read. */
export function readPlaneCurve(texts: PlaneCurveTexts, limits: PlaneCurveLimits): PlaneCurveReading {
  const problems: Partial<Record<PlaneCurveField, PlaneCurveProblem>> = {};
  const px = parseExpression(texts.x);
  const py = parseExpression(texts.y);
  if (!px.ok) problems.x = { code: 'expression', error: px.error };
  if (!py.ok) problems.y = { code: 'expression', error: py.error };
  const from = readEnd(texts.from, limits.maxEnd);
  const to = readEnd(texts.to, limits.maxEnd);
  if (typeof from !== 'number') problems.from = from;
  if (typeof to !== 'number') problems.to = to;
  else if (typeof from === 'number') {
    if (!(to > from)) problems.to = { code: 'order' };
    else if (to - from > limits.maxSpan) problems.to = { code: 'span' };
  }
  if (!px.ok || !py.ok || typeof from !== 'number' || typeof to !== 'number' || problems.to) return { problems };
  return { curve: { fx: px.evaluate, fy: py.evaluate, from, to, texX: expressionToTex(px.ast), texY: expressionToTex(py.ast) } };
}

/** How a sampled plane curve lies on an axis-aligned ellipse (x/a)² + (y/b)² = 1 centred at the origin. */
export interface EllipseTrace {
  /** max over the samples of |(x/a)² + (y/b)² − 1| (Infinity if a sample is not finite). */
  readonly residual: number;
  /** The signed number of turns about the centre, from the angle of (x/a, y/b): +1 once anticlockwise, −1 once clockwise. */
  readonly turns: number;
}

/**
 * Samples x(t), y(t) at `samples` ≥ 2 evenly spaced t over [from, to] and measures them against the ellipse
 * with semi-axes a (along x) and b (along y): "type x(t), y(t) of this ellipse", checked by sampling. The turn
 * count sums each step's angle change (each below π for a fine enough sampling), so a curve that goes round
 * twice counts 2 and one that goes back and forth counts 0.
 */
export function ellipseTrace(fx: (t: number) => number, fy: (t: number) => number, from: number, to: number, a: number, b: number, samples = 721): EllipseTrace {
  if (!(a > 0) || !(b > 0)) throw new RangeError(`a and b must be > 0, got ${a}, ${b}`);
  if (!Number.isInteger(samples) || samples < 2) throw new RangeError(`samples must be an integer ≥ 2, got ${samples}`);
  let residual = 0;
  let angle = 0;
  let prev = NaN;
  for (let k = 0; k < samples; k++) {
    const t = from + ((to - from) * k) / (samples - 1);
    const x = fx(t) / a, y = fy(t) / b;
    if (!Number.isFinite(x) || !Number.isFinite(y)) return { residual: Infinity, turns: 0 };
    residual = Math.max(residual, Math.abs(x * x + y * y - 1));
    const phi = Math.atan2(y, x);
    if (k > 0) {
      let d = phi - prev;
      if (d > Math.PI) d -= 2 * Math.PI;
      else if (d < -Math.PI) d += 2 * Math.PI;
      angle += d;
    }
    prev = phi;
  }
  return { residual, turns: angle / (2 * Math.PI) };
}
